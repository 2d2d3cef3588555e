#pragma once
/// \file The wave-elevation record of an `elevation_series` sea read from a file: a two-column
/// text file (time [s], elevation [m]; HydroDyn's WaveMod 5 `.Elev` is one) or one channel of an
/// OpenFAST text `.out` (e.g. Wave1Elev).
#include <string>
#include <vector>

namespace fowt::io {

/// Times and elevations as read, one per data row, with the row's line in the file (0: unknown).
struct ElevationSamples {
  std::vector<double> time_s, elevation_m;
  std::vector<long> line;
};

/// Text columns separated by white space and/or commas. Lines starting with `#` and blank lines
/// are skipped anywhere; lines before the first data row whose first field is not a number are a
/// header (HydroDyn's `.Elev` may have any number of them). Columns are 1-based. Throws InputError
/// "PATH:LINE: ..." for a missing file, a row with too few fields, a field that is not a number or
/// not finite.
ElevationSamples read_elevation_columns(const std::string& path, int time_column, int elevation_column);

/// The Time column and channel `channel` of an OpenFAST text `.out` or binary `.outb` (io/output_table.hpp). Throws
/// InputError naming the file for a missing file, a channel not in it (with the closest name), a
/// non-finite value (its row).
ElevationSamples read_elevation_channel(const std::string& path, const std::string& channel);

}  // namespace fowt::io
