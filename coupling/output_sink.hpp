#pragma once
/// \file Where a simulation sends its time series (io/ implements it: OpenFAST-style .out files).
#include <string>
#include <vector>

namespace fowt::coupling {

struct ChannelInfo {
  std::string name;  ///< OpenFAST name where one exists (docs/conventions.md)
  std::string unit;  ///< as written in the units row, without parentheses
};

class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual void begin(const std::vector<ChannelInfo>& channels) = 0;
  virtual void row(const std::vector<double>& values) = 0;
  /// Called at the end and before a numerical failure is reported: everything so far on disk.
  virtual void flush() = 0;
};

}  // namespace fowt::coupling
