#include "io/bounded_input.hpp"

#include "core/error.hpp"

namespace fowt::io {

namespace {
std::string mib(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }
}  // namespace

std::string read_bounded(std::istream& in, const std::string& path, const std::string& what, std::size_t limit) {
  std::string out;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    out.append(buf, static_cast<std::size_t>(in.gcount()));
    if (out.size() > limit)
      throw InputError(path + ": more than " + mib(limit) + " (a device or another kind of file?): not a " + what);
  }
  return out;
}

bool bounded_getline(std::istream& in, std::string& line, const std::string& path, std::size_t limit) {
  line.clear();
  std::streambuf* sb = in.rdbuf();
  if (!sb || !in.good()) {
    in.setstate(std::ios::failbit);
    return false;
  }
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(line.empty() ? std::ios::eofbit | std::ios::failbit : std::ios::eofbit);
      return !line.empty();
    }
    if (c == '\n') return true;
    if (line.size() >= limit)
      throw InputError(path + ": a line longer than " + mib(limit) + " (a device or a binary file?): not a text file");
    line.push_back(static_cast<char>(c));
  }
}

}  // namespace fowt::io
