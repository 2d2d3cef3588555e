/// \file Readers of wave-elevation records (two-column text, an OpenFAST .out channel).
#include "io/wave_elevation_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/suggest.hpp"
#include "io/input_files.hpp"
#include "io/output_table.hpp"
#include "io/line_cursor.hpp"
#include "io/output_table.hpp"

namespace fowt::io {

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::string s = line;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream is(s);
  std::vector<std::string> out;
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

/// True and `v` set if all of `s` is a number (finite or not).
bool to_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

ElevationSamples read_elevation_columns(const std::string& path, int time_column, int elevation_column) {
  std::ifstream in(path);
  if (!in) fail_at(path, 0, "cannot open the wave-elevation file");
  note_input_file(path);
  const std::size_t need = static_cast<std::size_t>(std::max(time_column, elevation_column));
  ElevationSamples out;
  std::string line;
  long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto f = fields(line);
    if (f.empty() || f[0][0] == '#') continue;
    double first = 0.0;
    if (out.time_s.empty() && !to_number(f[0], first)) continue;  // a header line
    if (f.size() < need)
      fail_at(path, lineno, std::to_string(f.size()) + " field(s), expected at least " + std::to_string(need) +
                                " (time in column " + std::to_string(time_column) + ", elevation in column " +
                                std::to_string(elevation_column) + ")");
    double v[2] = {0.0, 0.0};
    const int col[2] = {time_column, elevation_column};
    const char* what[2] = {"time", "elevation"};
    for (int q = 0; q < 2; ++q) {
      const std::string& s = f[static_cast<std::size_t>(col[q] - 1)];
      if (!to_number(s, v[q]))
        fail_at(path, lineno, std::string(what[q]) + " (column " + std::to_string(col[q]) + ") '" + s + "' is not a number");
      if (!std::isfinite(v[q]))
        fail_at(path, lineno, std::string(what[q]) + " (column " + std::to_string(col[q]) + ") '" + s + "' is not finite");
    }
    out.time_s.push_back(v[0]);
    out.elevation_m.push_back(v[1]);
    out.line.push_back(lineno);
  }
  return out;
}

ElevationSamples read_elevation_channel(const std::string& path, const std::string& channel) {
  {
    std::ifstream probe(path);
    if (!probe) fail_at(path, 0, "cannot open the OpenFAST output file");
  }
  note_input_file(path);
  // The one place a record is read from an OpenFAST output: text .out or binary .outb, by content.
  const OutTable t = read_output_table(path);
  const int it = t.index(t.names.empty() ? "Time" : t.names[0]);
  const int ic = t.index(channel);
  if (ic < 0) {
    const std::string near = closest(channel, t.names);
    fail_at(path, 0, "no channel '" + channel + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; it has " + std::to_string(t.names.size()) + " channels");
  }
  ElevationSamples out;
  const auto& tc = t.columns[static_cast<std::size_t>(it)];
  const auto& ec = t.columns[static_cast<std::size_t>(ic)];
  for (std::size_t k = 0; k < tc.size(); ++k) {
    if (!std::isfinite(tc[k]) || !std::isfinite(ec[k])) {
      std::ostringstream os;
      os << "data row " << k + 1 << ": Time or " << channel << " is not finite";
      fail_at(path, 0, os.str());
    }
  }
  out.time_s = tc;
  out.elevation_m = ec;
  out.line.assign(tc.size(), 0);
  return out;
}

}  // namespace fowt::io
