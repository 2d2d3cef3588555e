#include "io/openfast_out.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/bounded_input.hpp"
#include "io/checkpoint_file.hpp"
#include "io/output_file.hpp"

namespace fowt::io {

OpenFastOutWriter::OpenFastOutWriter(const std::string& path, std::vector<std::string> title_lines, std::string shown_path,
                                     std::optional<OutAppend> append)
    : title_(std::move(title_lines)), path_(shown_path.empty() ? path : std::move(shown_path)),
      append_(append.has_value()), bytes_(append ? append->bytes : 0), fnv_(append ? append->fnv1a : kFnv1aOffset) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("cannot write " + path_ + ": it is a folder");
  errno = 0;
  f_ = std::fopen(path.c_str(), append_ ? "a" : "w");
  if (!f_) throw InputError("cannot write " + path_ + ": " + os_error());
  std::setvbuf(f_, nullptr, _IONBF, 0);  // write_pending() hands whole rows to the OS in one write
  pending_.reserve(kChunkBytes + 4096);
  last_write_ = std::chrono::steady_clock::now();
}

OpenFastOutWriter::~OpenFastOutWriter() {
  if (f_) std::fclose(f_);
}

void OpenFastOutWriter::check() {
  // The error flag is sticky: errno is read at the first failing write (row() checks each row).
  if (f_ && std::ferror(f_)) {
    const std::string why = os_error();
    std::fclose(f_);
    f_ = nullptr;
    throw OutputError("cannot write " + path_ + ": " + why);
  }
  if (!f_) throw OutputError("cannot write " + path_ + ": the file is closed after a failed write");
}

void OpenFastOutWriter::close() {
  if (!f_) return;
  write_pending();
  errno = 0;
  if (std::fflush(f_) != 0) check();
  check();
  std::FILE* f = f_;
  f_ = nullptr;
  if (std::fclose(f) != 0) throw OutputError("cannot write " + path_ + ": " + os_error());
}

void OpenFastOutWriter::begin(const std::vector<coupling::ChannelInfo>& channels) {
  if (append_) return;  // the header is in the file already
  pending_ += '\n';
  for (const auto& t : title_) pending_ += t + "\n";
  pending_ += '\n';
  for (std::size_t i = 0; i < channels.size(); ++i) pending_ += (i ? "\t" : "") + channels[i].name;
  pending_ += '\n';
  for (std::size_t i = 0; i < channels.size(); ++i) pending_ += (i ? "\t(" : "(") + channels[i].unit + ")";
  pending_ += '\n';
  write_pending();
}

void OpenFastOutWriter::row(const std::vector<double>& values) {
  if (!f_) check();
  char buf[400];  // %10.4f of any double fits (at most 309 digits before the point)
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int n = i == 0 ? std::snprintf(buf, sizeof buf, "%10.4f", values[i])
                         : std::snprintf(buf, sizeof buf, "\t%14.7E", values[i]);
    pending_.append(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
  }
  pending_ += '\n';
  // Whole rows only reach the file, in one write each time: a run killed at any moment (SIGKILL)
  // leaves rows that are all whole, at most about a second of them missing.
  if (pending_.size() >= kChunkBytes || std::chrono::steady_clock::now() - last_write_ >= kMaxHold) write_pending();
}

void OpenFastOutWriter::write_pending() {
  if (!f_) check();
  errno = 0;
  if (!pending_.empty() && std::fwrite(pending_.data(), 1, pending_.size(), f_) != pending_.size()) check();
  bytes_ += pending_.size();
  fnv_ = fnv1a_continue(fnv_, pending_.data(), pending_.size());
  pending_.clear();
  last_write_ = std::chrono::steady_clock::now();
  check();
}

void OpenFastOutWriter::flush() {
  if (!f_) return;
  write_pending();
}

int OutTable::index(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {
std::vector<std::string> split_ws(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> out;
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}
}  // namespace

OutTable read_openfast_out(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  OutTable t;
  std::string line;
  int lineno = 0;
  bool have_names = false, have_units = false;
  while (bounded_getline(in, line, path)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!have_names) {
      const auto w = split_ws(line);
      std::string first = w.empty() ? "" : w[0];
      std::transform(first.begin(), first.end(), first.begin(), [](unsigned char c) { return std::tolower(c); });
      if (first == "time") {
        t.names = w;
        have_names = true;
        t.columns.assign(w.size(), {});
      } else {
        t.title.push_back(line);
      }
      continue;
    }
    if (!have_units) {
      for (auto u : split_ws(line)) {
        if (u.size() >= 2 && u.front() == '(' && u.back() == ')') u = u.substr(1, u.size() - 2);
        t.units.push_back(u);
      }
      have_units = true;
      if (t.units.size() != t.names.size())
        throw InputError(path + ":" + std::to_string(lineno) + ": " + std::to_string(t.units.size()) +
                         " units for " + std::to_string(t.names.size()) + " channels");
      continue;
    }
    const auto w = split_ws(line);
    if (w.empty()) continue;
    if (w.size() != t.names.size())
      throw InputError(path + ":" + std::to_string(lineno) + ": row has " + std::to_string(w.size()) +
                       " values for " + std::to_string(t.names.size()) + " channels");
    for (std::size_t i = 0; i < w.size(); ++i) {
      try {
        t.columns[i].push_back(std::stod(w[i]));
      } catch (const std::exception&) {
        throw InputError(path + ":" + std::to_string(lineno) + ": '" + w[i] + "' is not a number");
      }
    }
  }
  if (!have_names) throw InputError(path + ": no channel-name row starting with 'Time'");
  return t;
}

}  // namespace fowt::io
