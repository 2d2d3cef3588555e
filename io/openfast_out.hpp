#pragma once
/// \file OpenFAST-style text time series (.out): free title lines, a row of channel names, a row
/// of units in parentheses, then tab-separated rows, Time first (docs/conventions.md). pyDatView and
/// openfast_toolbox read these files as they read OpenFAST's.
#include <chrono>
#include <cstdint>
#include <optional>
#include <cstdio>
#include <string>
#include <vector>

#include "io/time_series_writer.hpp"

namespace fowt::io {

/// A .out continued by a restart: the file holds `bytes` bytes (header and rows up to the
/// checkpoint) whose FNV-1a 64 is `fnv1a`; the writer appends, writing no header.
struct OutAppend {
  std::uint64_t bytes = 0, fnv1a = 0;
};

class OpenFastOutWriter : public TimeSeriesWriter {
 public:
  /// `title_lines` go first (version, case path and hash ...). Throws InputError naming the path
  /// and the OS error if the file cannot be opened. Every write is checked: one that fails (a full
  /// disk) throws OutputError naming `shown_path` (default: `path`; e.g. the final name of a file
  /// written under a temporary one) and the OS error.
  OpenFastOutWriter(const std::string& path, std::vector<std::string> title_lines, std::string shown_path = "",
                    std::optional<OutAppend> append = std::nullopt);
  ~OpenFastOutWriter() override;
  OpenFastOutWriter(const OpenFastOutWriter&) = delete;
  OpenFastOutWriter& operator=(const OpenFastOutWriter&) = delete;

  void begin(const std::vector<coupling::ChannelInfo>& channels) override;
  /// Formats the row; rows reach the file whole, at least every 64 KiB or second.
  void row(const std::vector<double>& values) override;
  /// Writes the rows so far (checked: OutputError on a failed write).
  void flush() override;
  /// Flushes and closes the file (OutputError if that fails); the destructor closes it unchecked.
  void close() override;
  /// Bytes handed to the file so far (after flush(): all of them) and their FNV-1a 64, from the
  /// start of the file (a continued one's included): where a checkpoint's row ends.
  std::uint64_t bytes_written() const { return bytes_; }
  std::uint64_t fnv1a_written() const { return fnv_; }

 private:
  void check();  ///< OutputError if a write failed
  void write_pending();  ///< the rows formatted so far to the file, in one write

  static constexpr std::size_t kChunkBytes = 64 * 1024;
  static constexpr std::chrono::seconds kMaxHold{1};

  std::FILE* f_ = nullptr;
  std::string pending_;  ///< whole rows not yet written
  std::chrono::steady_clock::time_point last_write_;
  std::vector<std::string> title_;
  std::string path_;
  bool append_ = false;
  std::uint64_t bytes_ = 0, fnv_ = 0;
};

/// A time series read back from an OpenFAST text .out (ours or OpenFAST's).
struct OutTable {
  std::vector<std::string> title;
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<std::vector<double>> columns;  ///< columns[channel][row]
  /// Index of a channel by name, or -1.
  int index(const std::string& name) const;
};

/// Reads a text .out: the channel-name row is the first row starting with "Time" (case-insensitive),
/// the next row holds the units. Throws InputError naming file and line on malformed content.
OutTable read_openfast_out(const std::string& path);

}  // namespace fowt::io
