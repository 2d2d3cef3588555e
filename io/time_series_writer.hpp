#pragma once
/// \file What every writer of a run's time series is: an OutputSink that closes with a checked
/// close, and may have something to say about how it wrote the file (a layout it had to fall back
/// to). `fowtsim run` picks one by `outputs.format` (io/output_table.hpp: make_time_series_writer).
#include <string>
#include <vector>

#include "coupling/output_sink.hpp"

namespace fowt::io {

class TimeSeriesWriter : public coupling::OutputSink {
 public:
  /// Writes what is left, flushes and closes the file; OutputError naming the file and the OS
  /// error if that fails. The destructor closes unchecked.
  virtual void close() = 0;
  /// Notes for the user on how the file was written (empty: nothing to say), valid after close().
  virtual std::vector<std::string> notes() const { return {}; }
};

}  // namespace fowt::io
