#pragma once
/// \file The one entry to read a time series a run wrote, whichever the format: `fowtsim stats`,
/// `psd`, `rao`, Python's `read_out` read through it. And the one place a run's writer is chosen.
#include <memory>
#include <string>
#include <vector>

#include "coupling/system_definition.hpp"
#include "io/openfast_out.hpp"
#include "io/time_series_writer.hpp"

namespace fowt::io {

/// True if the file's first bytes are binary (a byte below 9, as the FileID's are): an OpenFAST
/// .outb. A text .out has none. Decided by content, whatever the extension.
bool is_binary_output(const std::string& path);

/// Reads a text .out (read_openfast_out) or an OpenFAST binary .outb (read_openfast_binary),
/// told apart by is_binary_output.
OutTable read_output_table(const std::string& path);

/// The file extension for a format: ".out" (text), ".outb" (binary, binary_int16).
std::string output_extension(coupling::OutputFormat format);

/// The writer of a run's time series in `format`, writing `path`; messages name `shown_path`.
std::unique_ptr<TimeSeriesWriter> make_time_series_writer(coupling::OutputFormat format, const std::string& path,
                                                          std::vector<std::string> title_lines,
                                                          const std::string& shown_path = "");

}  // namespace fowt::io
