// What only the built models can check (a member below the seabed, a rotor without a tower, a
// mooring the model refuses, an output channel this system does not have), and where to say it:
// the builders' messages carry key paths ("hull.members[3]: ...", relative to `platform` for the
// hull; "outputs.channels[4]: ..."), which the case's record of what it read
// (io/case_resolution.hpp) turns into FILE:LINE. The lines' own reach is checked line by line while
// they are read (case_mooring.cpp).
#include <sstream>

#include "coupling/assembly.hpp"
#include "coupling/channels.hpp"
#include "io/case_file.hpp"
#include "io/case_sections.hpp"

namespace fowt::io {

namespace {

/// Whether a builder's message is the hull's (its key paths are relative to `platform`).
bool from_hull(const std::string& what) { return what.rfind("hull.", 0) == 0 || what.rfind("sea.", 0) == 0; }

/// The key path a message starts with ("platform.hull.members[3]" of "platform.hull.members[3]: ..."
/// and of "platform.hull.members[3] (column): ..."), or "" when it starts with something else
/// ("line1: ...", a sentence).
std::string leading_key_path(const std::string& line) {
  const std::size_t colon = line.find(": ");
  if (colon == std::string::npos || colon == 0) return {};
  std::string head = line.substr(0, colon);
  if (const std::size_t named = head.find(" ("); named != std::string::npos && head.back() == ')') head.resize(named);
  for (char ch : head)
    if (ch == ' ' || ch == '\'' || ch == '(' || ch == '/') return {};
  return head;
}

}  // namespace

std::string located_error(const std::string& what, const LoadedCase& c) {
  std::istringstream in(what);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (from_hull(line)) line = "platform." + line;
    const std::string key = leading_key_path(line);
    std::string where = key.empty() ? std::string() : c.resolved.locate(key);
    // A line that names the case already ("stability: CASE has no hull") is not prefixed again.
    if (where.empty() && !(c.path.empty() || line.find(c.path) == std::string::npos)) {
      out += (out.empty() ? "" : "\n") + line;
      continue;
    }
    if (where.empty()) where = c.path;
    out += (out.empty() ? "" : "\n") + where + ": " + line;
  }
  return out;
}

void validate_models(const LoadedCase& c) {
  const coupling::SystemDefinition& sys = c.system;
  ErrorList errs;
  std::unique_ptr<coupling::FloatingPlatform> platform;
  try {
    platform = coupling::build_system(sys, {.waves = false}).platform;
  } catch (const InputError& e) {
    errs.add(located_error(e.what(), c));
    // The build stops at the hull; the mooring's own complaints are said in the same run.
    if (from_hull(e.what()) && mooring::has_mooring(sys.mooring)) {
      try {
        auto m = coupling::build_mooring(sys);
      } catch (const InputError& m) {
        errs.add(located_error(m.what(), c));
      }
    }
  }
  // Channel names depend on the system (FAIRTEN<k> per line, M<k>... per member).
  if (platform && !sys.out.channels.empty()) {
    try {
      coupling::select_channels(*platform, sys.out.channels, "outputs.channels");
    } catch (const InputError& e) {
      errs.add(located_error(e.what(), c));
    }
  }
  errs.throw_if_any();
}

}  // namespace fowt::io
