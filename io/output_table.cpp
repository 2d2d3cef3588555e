#include "io/output_table.hpp"

#include <fstream>

#include "io/openfast_binary.hpp"

namespace fowt::io {

bool is_binary_output(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char buf[4096];
  in.read(buf, sizeof buf);
  const std::streamsize n = in.gcount();
  for (std::streamsize i = 0; i < n; ++i)
    if (static_cast<unsigned char>(buf[i]) < 9) return true;  // NUL, FileID 1-4, ...: never in a text .out
  return false;
}

OutTable read_output_table(const std::string& path) {
  return is_binary_output(path) ? read_openfast_binary(path) : read_openfast_out(path);
}

std::string output_extension(coupling::OutputFormat format) {
  return format == coupling::OutputFormat::text ? ".out" : ".outb";
}

std::unique_ptr<TimeSeriesWriter> make_time_series_writer(coupling::OutputFormat format, const std::string& path,
                                                          std::vector<std::string> title_lines,
                                                          const std::string& shown_path) {
  switch (format) {
    case coupling::OutputFormat::binary:
      return std::make_unique<OpenFastBinaryWriter>(path, std::move(title_lines),
                                                    OpenFastBinaryWriter::Compression::lossless, shown_path);
    case coupling::OutputFormat::binary_int16:
      return std::make_unique<OpenFastBinaryWriter>(path, std::move(title_lines),
                                                    OpenFastBinaryWriter::Compression::int16, shown_path);
    case coupling::OutputFormat::text:
      break;
  }
  return std::make_unique<OpenFastOutWriter>(path, std::move(title_lines), shown_path);
}

}  // namespace fowt::io
