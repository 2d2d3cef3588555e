#include "io/openfast_text.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/bounded_input.hpp"
#include "io/input_files.hpp"

namespace fowt::io::openfast_text {

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream is(line);
  std::vector<std::string> t;
  for (std::string s; is >> s;) t.push_back(s);
  return t;
}

bool parse_double(const std::string& s, double& v) {
  try {
    std::size_t pos = 0;
    v = std::stod(s, &pos);
    return pos == s.size() && std::isfinite(v);
  } catch (...) {
    return false;
  }
}

bool parse_integer(const std::string& s, long lo, long hi, long& v) {
  double d = 0.0;
  if (!parse_double(s, d) || d != std::floor(d) || d < static_cast<double>(lo) || d > static_cast<double>(hi)) return false;
  v = static_cast<long>(d);
  return true;
}

std::vector<std::string> read_lines(const std::string& path, const std::string& what) {
  note_input_file(path);
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot open the " + what);
  std::vector<std::string> lines;
  for (std::string l; bounded_getline(f, l, path);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

}  // namespace fowt::io::openfast_text
