#include "io/case_file.hpp"
#include "io/case_unbuilt.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <cstdlib>

#include "io/bounded_input.hpp"
#include "io/yaml_node.hpp"
#include "io/case_sections.hpp"
#include "io/case_overrides.hpp"
#include "io/case_wind.hpp"
#include "io/input_files.hpp"

namespace fowt::io {

namespace fs = std::filesystem;

std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {
LoadedCase load_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                     bool generate_wind, bool* wind_pending = nullptr);

std::string read_case_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the case file");
  return read_bounded(in, path, "case file");
}
}  // namespace

LoadedCase read_case(const std::string& path, const std::vector<std::string>& overrides) {
  return load_text(read_case_file(path), path, overrides, true);
}

LoadedCase read_case_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  return load_text(text, name, overrides, true);
}

LoadedCase load_case(const std::string& path, const std::vector<std::string>& overrides) {
  LoadedCase c = read_case(path, overrides);
  validate_models(c);
  return c;
}

UnbuiltCase read_case_unbuilt(const std::string& path, const std::vector<std::string>& overrides) {
  UnbuiltCase u;
  u.loaded = load_text(read_case_file(path), path, overrides, false, &u.wind_pending);
  return u;
}

LoadedCase load_case_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  LoadedCase c = read_case_text(text, name, overrides);
  validate_models(c);
  return c;
}

namespace {
YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + yaml_message(e));
  }
}

/// Messages about what an override set blame the --set argument, not a line of the file.
void record_overrides(const std::vector<Override>& ovr, Resolution& resolved) {
  for (const Override& o : ovr) {
    std::string kp;
    for (const std::string& k : o.keys) {
      const bool index = !k.empty() && k.find_first_not_of("0123456789") == std::string::npos && !kp.empty();
      kp += index ? "[" + k + "]" : (kp.empty() ? "" : ".") + k;
    }
    resolved.add_override(kp, o.text);
  }
}

void check_format_version(const Node& top) {
  if (!top.has("fowtsim")) {
    top.error_at("fowtsim", "missing format version; add `fowtsim: " + std::to_string(kCaseFormatVersion) +
                                "` as the first line (docs/case_format.md)");
    return;
  }
  const long v = top.integer("fowtsim", 0);
  if (v != kCaseFormatVersion)
    top.error_at("fowtsim", "format version " + std::to_string(v) + " is not supported by this build (reads " +
                                std::to_string(kCaseFormatVersion) + "); see docs/case_format.md for the changes");
}

/// The case's sections: each a mapping or the name of a YAML file holding it (relative to the case),
/// so that several cases share one platform or mooring description; `{file: X.yaml, key: ...}` is the
/// section from a file with keys added or replaced here. Overrides reaching into a section file are
/// applied to it as it is read; its bytes join the case's content hash.
class SectionReader {
 public:
  SectionReader(const YAML::Node& root, const Node& top, std::shared_ptr<const std::string> file, const std::vector<Override>& ovr,
                ErrorList& errs, LoadedCase& out)
      : root_(root), top_(top), name_(*file), ovr_(ovr), errs_(errs), out_(out), file_(std::move(file)) {}

  std::optional<Node> operator()(const std::string& key, bool required) {
    if (!top_.has(key)) {
      if (required) top_.error_at(key, "missing (required section)");
      return std::nullopt;
    }
    const YAML::Node raw = root_[key];
    const bool file_plus = raw.IsMap() && raw["file"] && raw["file"].IsScalar();
    if (!raw.IsScalar() && !file_plus) return top_.child(key);
    const fs::path sub = fs::path(name_).parent_path() / (file_plus ? raw["file"].Scalar() : raw.Scalar());
    std::error_code ec;
    if (fs::is_directory(sub, ec)) {  // an ifstream opens a folder and reads it as empty
      top_.error_at(key, "'" + sub.string() + "' is a folder; expected a YAML file holding the " + key +
                             " section (or the section itself as a mapping)");
      return std::nullopt;
    }
    std::ifstream in(sub, std::ios::binary);
    if (!in) {
      top_.error_at(key, "cannot open section file '" + sub.string() + "'");
      return std::nullopt;
    }
    const std::string bytes = read_bounded(in, sub.string(), "YAML section file");
    YAML::Node doc;
    try {
      doc = YAML::Load(bytes);
    } catch (const YAML::Exception& e) {
      errs_.add(sub.string() + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + yaml_message(e));
      return std::nullopt;
    }
    Node::KeyFiles here;
    if (file_plus) {
      if (!doc.IsMap()) {
        top_.error_at(key, "section file '" + sub.string() + "' is not a mapping of keys");
        return std::nullopt;
      }
      for (const auto& kv : raw) {
        const std::string k = kv.first.Scalar();
        if (k == "file") continue;
        doc[k] = kv.second;  // replaces the file's own `k`
        here[k] = file_;
      }
    }
    for (const Override& o : ovr_)
      if (o.keys[0] == key && o.keys.size() > 1) apply_override(doc, o, 1);
    keep_.push_back(std::make_shared<const std::string>(sub.string()));
    out_.content_hash = fnv1a_hex(out_.content_hash + bytes);
    Node n(doc, key, keep_.back(), &errs_, &out_.resolved);
    if (!here.empty()) n.set_key_files(std::move(here));
    return n;
  }

 private:
  const YAML::Node& root_;
  const Node& top_;
  const std::string& name_;  ///< the case's, *file_
  const std::vector<Override>& ovr_;
  ErrorList& errs_;
  LoadedCase& out_;
  std::shared_ptr<const std::string> file_;
  std::vector<std::shared_ptr<const std::string>> keep_;  ///< the section files' names, which their Nodes point to
};

/// The simulation section, and what it says about the sea: the waves' periods and band against the
/// step, the step's accuracy, a t_end between two steps.
void read_simulation_section(const Node& s, const std::optional<Node>& env, LoadedCase& out) {
  coupling::SystemDefinition& sys = out.system;
  read_simulation(s, sys);
  if (env) check_wave_periods(*env, sys);
  if (env) check_wave_band(*env, sys);
  for (std::string& w : dt_accuracy_warnings(s, sys)) out.warnings.push_back(std::move(w));
  if (env)
    for (std::string& w : wave_record_warnings(*env, sys)) out.warnings.push_back(std::move(w));
  // The run takes whole steps: a t_end between two of them ends at the nearer (as it always did;
  // now said).
  const double dt = sys.sim.dt_s, t_end = sys.sim.t_end_s;
  if (dt > 0.0 && t_end >= dt && std::isfinite(t_end)) {
    const double n = t_end / dt, whole = std::round(n);
    if (std::abs(n - whole) > 1e-9 * std::max(1.0, n)) {
      std::ostringstream w;
      w << s.location("t_end") << ": simulation.t_end: " << t_end << " s is not a whole number of steps of dt = " << dt
        << " s; the run ends at the nearest step, " << whole * dt << " s (" << static_cast<long long>(whole)
        << " steps)";
      out.warnings.push_back(w.str());
    }
  }
}

LoadedCase load_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                     bool generate_wind, bool* wind_pending) {
  const InputFileRecorder files;  // what the readers open below
  YAML::Node root = parse_yaml(text, name);
  const std::vector<Override> ovr = parse_overrides(overrides);
  // Overrides of a section kept in its own file are applied when that file is read (SectionReader).
  auto in_file_section = [&](const Override& o) {
    if (!root.IsMap() || !root[o.keys[0]] || o.keys.size() < 2) return false;
    const YAML::Node sec = root[o.keys[0]];
    return sec.IsScalar() || (sec.IsMap() && sec["file"] && sec["file"].IsScalar());
  };
  if (root.IsMap())
    for (const Override& o : ovr)
      if (!in_file_section(o)) apply_override(root, o, 0);
  ErrorList errs;
  LoadedCase out;
  record_overrides(ovr, out.resolved);
  const auto file = std::make_shared<const std::string>(name);
  Node top(root, "", file, &errs, &out.resolved);
  if (!root.IsMap()) throw InputError(name + ": a case file is a YAML mapping with sections environment, platform, ...");
  top.allow_only({"fowtsim", "title", "environment", "wind", "platform", "tower", "rotor", "mooring", "flooding", "simulation", "outputs", "linear", "stability"});
  check_format_version(top);
  out.path = name;
  out.content_hash = fnv1a_hex(text);
  for (const std::string& r : overrides) out.content_hash = fnv1a_hex(out.content_hash + "\n--set " + r);
  coupling::SystemDefinition& sys = out.system;
  sys.title = top.text("title", "");
  SectionReader section(root, top, file, ovr, errs, out);
  const std::optional<Node> env = section("environment", true);
  if (env) {
    read_environment(*env, sys);
    check_wave_breaking(*env, sys);
  }
  if (auto s = section("simulation", true)) read_simulation_section(*s, env, out);
  // Without a platform the tower stands on a fixed base (a land-based turbine): no hull, no
  // platform DOFs.
  const bool has_platform = top.has("platform") || !top.has("tower");
  CaseContext ctx;
  if (auto p = section("platform", has_platform)) read_platform(*p, sys, ctx);
  if (!has_platform) {
    if (top.has("simulation") && root["simulation"].IsMap() && root["simulation"]["dofs"])
      errs.add(name + ": simulation.dofs: a case without a platform has no platform degrees of freedom (fixed tower base)");
    sys.sim.free_dofs = {false, false, false, false, false, false};
  }
  std::optional<structure::RnaInput> rna;
  if (auto t = section("tower", false)) rna = read_tower(*t, sys);
  const std::optional<Node> wind = section("wind", false);
  if (wind) sys.wind = parse_wind(*wind, name);
  if (auto r = section("rotor", false)) read_rotor(*r, sys, rna);
  if (auto m = section("mooring", false)) read_mooring(*m, sys, ctx);
  if (auto f = section("flooding", false)) {
    if (!has_platform) f->error("compartments need a floating platform (this case has a fixed tower base)");
    else read_flooding(*f, sys);
  }
  if (auto o = section("outputs", false)) read_outputs(*o, sys);
  if (auto l = section("linear", false)) read_linear(*l, sys);
  if (auto st = section("stability", false)) read_stability(*st, sys);
  sys.linear.fill_defaults();
  const bool turbulent = wind && wind->is_map() && wind->has("type") && wind->raw()["type"].IsScalar() &&
                         wind->raw()["type"].Scalar() == "turbulent";
  if (wind_pending) *wind_pending = turbulent && !generate_wind;
  if (wind && generate_wind) complete_wind(*wind, sys);  // type: turbulent: generated with the rotor's defaults
  errs.throw_if_any();
  out.input_files = files.files();
  return out;
}
}  // namespace

}  // namespace fowt::io
