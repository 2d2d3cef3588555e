// fowtsim import: the .fst, the module files it names, and the case's YAML put together
// (docs/openfast_import.md). The per-module mappings are io/deck_<module>.cpp.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "io/case_sections.hpp"
#include "io/deck_mapping.hpp"

namespace fowt::io {

namespace fs = std::filesystem;

namespace deck {

std::string num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string numc(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15g", x);
  return buf;
}

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

double row_number(const DeckFile& f, const std::pair<int, std::vector<std::string>>& row, std::size_t col, const char* what) {
  double v = 0;
  if (col >= row.second.size() || !openfast_text::parse_double(row.second[col], v))
    f.fail(row.first, what, "expected a finite number" + (col < row.second.size() ? ", got '" + row.second[col] + "'" : std::string(", the row is short")));
  return v;
}

std::string src(const DeckValue& v) { return "  # " + v.where(); }
std::string src(const DeckFile& f, int line, const std::string& what) {
  return "  # " + f.name() + ":" + std::to_string(line) + " " + what;
}

std::string Context::rel(const fs::path& file) const {
  std::error_code ec;
  const fs::path r = fs::relative(fs::absolute(file), fs::absolute(case_dir), ec);
  return (ec || r.empty() ? fs::absolute(file) : r).generic_string();
}

fs::path Context::resolve(const DeckFile& from, const std::string& name) const {
  const fs::path p(name);
  return p.is_absolute() ? p : (fs::path(from.path()).parent_path() / p).lexically_normal();
}

DeckFile Context::open(const DeckFile& from, const std::string& key, const std::string& what) {
  const DeckValue v = from.get(key);
  const fs::path p = resolve(from, v.values.front());
  if (!fs::is_regular_file(p))
    from.fail(v.line, key, "the " + what + " '" + v.values.front() + "' does not exist (looked for " + p.string() + ")");
  files.push_back(p.string());
  return DeckFile::read(p.string(), what);
}

fs::path Context::data_file(const DeckFile& from, const std::string& key, int index) {
  const DeckValue v = from.get(key);
  const fs::path p = resolve(from, v.values.at(static_cast<std::size_t>(index)));
  if (!fs::is_regular_file(p))
    from.fail(v.line, key, "the file '" + v.values.at(static_cast<std::size_t>(index)) + "' does not exist (looked for " +
                               p.string() + ")");
  files.push_back(p.string());
  return p;
}

void Context::refuse(const DeckValue& v, const std::string& why) { refused.push_back(v.where() + " = " + (v.values.empty() ? "" : v.values.front()) + ": " + why); }

void Context::approximate(const std::string& name, const DeckValue& v, const std::string& what) {
  if (opt.allow.count(name)) {
    approximations.push_back(name + ": " + v.where() + " = " + (v.values.empty() ? "" : v.values.front()) + ": " + what);
    return;
  }
  refuse(v, what + "; fowtsim can approximate it: run with --allow " + name + " to accept");
}

void Context::throw_if_refused() const {
  if (refused.empty()) return;
  std::string m = "the deck has " + std::to_string(refused.size()) + " setting" + (refused.size() > 1 ? "s" : "") +
                  " fowtsim cannot honour:";
  for (const std::string& r : refused) m += "\n  " + r;
  throw InputError(m);
}

std::string fowtsim_channel(const std::string& name) {
  static const char* const known[] = {
      "Wave1Elev", "Wind1VelX", "PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw", "PtfmTVxi",
      "PtfmTVyi", "PtfmTVzi", "PtfmRVxi", "PtfmRVyi", "PtfmRVzi", "HydroFxi", "HydroFyi", "HydroFzi", "HydroMxi",
      "HydroMyi", "HydroMzi", "RotSpeed", "GenSpeed", "BldPitch1", "GenTq", "GenPwr", "RotThrust", "RotTorq", "RtAeroCp",
      "TTDspFA", "TTDspSS", "TwrBsFxt", "TwrBsFyt", "TwrBsFzt", "TwrBsMxt", "TwrBsMyt", "TwrBsMzt", "YawBrTAxp",
      "FAIRTEN1", "FAIRTEN2", "FAIRTEN3", "ANCHTEN1", "ANCHTEN2", "ANCHTEN3",
      // potential flow only (io/deck_import.cpp drops them from a strip hull)
      "B1WvsFxi", "B1WvsFyi", "B1WvsFzi", "B1WvsMxi", "B1WvsMyi", "B1WvsMzi", "B1HdSFxi", "B1HdSFyi", "B1HdSFzi",
      "B1HdSMxi", "B1HdSMyi", "B1HdSMzi", "B1RdtFxi", "B1RdtFyi", "B1RdtFzi", "B1RdtMxi", "B1RdtMyi", "B1RdtMzi"};
  auto up = [](std::string s) {
    for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return s;
  };
  for (const char* k : known)
    if (up(k) == up(name)) return k;
  return "";
}

}  // namespace deck

DeckImport import_deck(const std::string& fst_path, const std::string& case_dir, const DeckImportOptions& opt) {
  deck::Context c;
  c.opt = opt;
  c.case_dir = case_dir.empty() ? fs::path(".") : fs::path(case_dir);
  const DeckFile fst = DeckFile::read(fst_path, "OpenFAST glue-code file (.fst)");
  c.files.push_back(fst_path);

  // Module switches: what fowtsim has an equivalent of.
  auto switch_value = [&](const char* key, std::initializer_list<long> ok, const char* what) {
    const long v = fst.integer(key);
    if (std::find(ok.begin(), ok.end(), v) == ok.end()) c.refuse(fst.get(key), what);
    return v;
  };
  const long comp_elast = switch_value("CompElast", {1}, "only ElastoDyn (1) is supported: no BeamDyn (2) or SimplifiedElastoDyn (3)");
  const long comp_inflow = switch_value("CompInflow", {0, 1}, "only still air (0) or InflowWind (1)");
  const long comp_aero = switch_value("CompAero", {0, 2}, "only no aerodynamics (0) or AeroDyn v15 (2)");
  const long comp_servo = switch_value("CompServo", {0, 1}, "only no control (0) or ServoDyn (1)");
  const long comp_seast = fst.has("CompSeaSt") ? switch_value("CompSeaSt", {0, 1}, "only none (0) or SeaState (1)") : 0;
  const long comp_hydro = switch_value("CompHydro", {0, 1}, "only none (0) or HydroDyn (1)");
  switch_value("CompSub", {0}, "SubDyn / an external platform is not supported (CompSub must be 0)");
  const long comp_moor = switch_value("CompMooring", {0, 1, 3}, "only none (0), MAP++ (1) or MoorDyn (3)");
  switch_value("CompIce", {0}, "ice loads are not supported");
  if (fst.has("MHK")) switch_value("MHK", {0}, "MHK turbines are not supported");
  if (fst.has("Linearize") && fst.flag("Linearize"))
    c.notes.push_back(fst.get("Linearize").where() + " = True: ignored by `run` (use `fowtsim linear` on the case)");

  // The run.
  const double tmax = fst.number("TMax"), dt = fst.number("DT");
  if (!(tmax > 0)) fst.fail(fst.get("TMax").line, "TMax", "expected > 0");
  if (!(dt > 0)) fst.fail(fst.get("DT").line, "DT", "expected > 0");
  c.out.add("simulation", "  dt: " + fst.text("DT") + deck::src(fst.get("DT")));
  c.out.add("simulation", "  t_end: " + fst.text("TMax") + deck::src(fst.get("TMax")));
  c.out.add("environment", "  water_depth: " + deck::num(fst.number("WtrDpth")) + deck::src(fst.get("WtrDpth")));
  c.out.add("environment", "  water_density: " + deck::num(fst.number("WtrDens")) + deck::src(fst.get("WtrDens")));
  c.out.add("environment", "  gravity: " + deck::num(fst.number("Gravity")) + deck::src(fst.get("Gravity")));
  if (fst.has("MSL2SWL") && fst.number("MSL2SWL") != 0.0) c.refuse(fst.get("MSL2SWL"), "a still-water level off the mean sea level is not mapped yet");

  c.t_end_s = tmax;
  c.rotor = comp_aero == 2;
  if (comp_elast != 1) c.throw_if_refused();
  const DeckFile ed = c.open(fst, "EDFile", "ElastoDyn file");
  deck::map_elastodyn(fst, ed, c);
  if (comp_inflow == 1) deck::map_inflowwind(c.open(fst, "InflowFile", "InflowWind file"), c);
  if (comp_aero == 2) deck::map_aerodyn(fst, c.open(fst, "AeroFile", "AeroDyn file"), ed, c);
  if (comp_servo == 1) deck::map_servodyn(c.open(fst, "ServoFile", "ServoDyn file"), ed, c);
  if (comp_seast == 1) deck::map_seastate(c.open(fst, "SeaStFile", "SeaState file"), c);
  if (comp_hydro == 1) deck::map_hydrodyn(fst, c.open(fst, "HydroFile", "HydroDyn file"), c);
  if (comp_moor == 3) deck::map_moordyn(fst, c.open(fst, "MooringFile", "MoorDyn file"), c);
  if (comp_moor == 1) deck::map_map(fst, c.open(fst, "MooringFile", "MAP++ file"), c);
  if (comp_aero == 2 && comp_servo == 0) c.out.add("rotor", "  controller: {type: parked, pitch_deg: 0}  # CompServo 0: fixed demands");
  if (comp_aero == 0 && (ed.number("RotSpeed") != 0.0 || !c.generator_without_rotor.empty()))
    c.approximate("rotor_as_mass", fst.get("CompAero"),
                  "fowtsim's rotor needs aerodynamics: the rotor is a rigid part of the RNA's mass, without its spin (" +
                      ed.get("RotSpeed").where() + " = " + ed.text("RotSpeed") + " rpm: the gyroscopic moment on the nacelle)" +
                      (c.generator_without_rotor.empty() ? std::string() : " and without " + c.generator_without_rotor));
  c.throw_if_refused();

  // The case, section by section.
  std::ostringstream y;
  y << "fowtsim: 1\n"
    << "title: imported from " << fst.name() << " - " << (fst.lines().size() > 1 ? fst.lines()[1] : std::string()) << "\n"
    << "# Written by `fowtsim import` (docs/openfast_import.md): each value's comment names the OpenFAST\n"
    << "# file and line it came from.\n";
  for (const std::string& a : c.approximations) y << "# approximated: " << a << "\n";
  auto& sec = c.out.sections;
  auto put = [&](const char* name) {
    for (const std::string& l : sec[name]) y << l << "\n";
  };
  // Nested parts: platform = masses + hull + additional; rotor = ... + drivetrain + initial;
  // simulation = ... + initial; outputs = the deck's OutLists, as far as fowtsim computes them.
  if (!sec["hull"].empty() || !sec["platform_masses"].empty()) {
    sec["platform"].push_back("  masses:");
    for (const std::string& l : sec["platform_masses"]) sec["platform"].push_back(l);
    if (!sec["hull"].empty()) sec["platform"].push_back("  hull:");
    for (const std::string& l : sec["hull"]) sec["platform"].push_back(l);
    for (const std::string& l : sec["platform_additional"]) sec["platform"].push_back(l);
  }
  if (!sec["rotor"].empty()) {
    if (!sec["rotor_blades"].empty()) sec["rotor"].push_back("  blades:  # the blade file: tower.rna.elastodyn.blade_file");
    for (const std::string& l : sec["rotor_blades"]) sec["rotor"].push_back(l);
    sec["rotor"].push_back("  drivetrain:");
    for (const std::string& l : sec["drivetrain"]) sec["rotor"].push_back(l);
    sec["rotor"].push_back("  initial:");
    for (const std::string& l : sec["rotor_initial"]) sec["rotor"].push_back(l);
  }
  if (!sec["simulation_initial"].empty()) {
    sec["simulation"].push_back("  initial:  # absolute, as ElastoDyn reads them");
    for (const std::string& l : sec["simulation_initial"]) sec["simulation"].push_back(l);
  }
  {
    std::vector<std::string> chans = {"Time"}, dropped;
    for (const std::string& e : sec["channels"]) {
      const std::string n = e.substr(0, e.find('|'));
      const std::string f = deck::fowtsim_channel(n);
      const bool pf = std::find(sec["hull"].begin(), sec["hull"].end(), std::string()) == sec["hull"].end() &&
                      !sec["hull"].empty() && sec["hull"].front().find("model: potential_flow") != std::string::npos;
      if (f.empty() || (f.rfind("B1", 0) == 0 && !pf)) dropped.push_back(n + " (" + e.substr(e.find('|') + 1) + ")");
      else if (std::find(chans.begin(), chans.end(), f) == chans.end()) chans.push_back(f);
    }
    if (sec["rotor"].empty()) chans.erase(std::remove_if(chans.begin(), chans.end(), [](const std::string& n) {
      // without a rotor: its channels, and the hub-height wind (fowtsim samples it for the rotor)
      return n == "RotSpeed" || n == "GenSpeed" || n == "BldPitch1" || n == "GenTq" || n == "GenPwr" || n == "RotThrust" || n == "RotTorq" ||
             n.rfind("Wind1Vel", 0) == 0;
    }), chans.end());
    std::string l = "  channels: [";
    for (std::size_t i = 0; i < chans.size(); ++i) l += (i ? ", " : "") + chans[i];
    sec["outputs"].push_back(l + "]  # the OutLists of the module files, as far as fowtsim computes them");
    if (!dropped.empty()) {
      std::string m = "output channels of the deck fowtsim does not compute (left out):";
      for (const std::string& d : dropped) m += " " + d;
      c.notes.push_back(m);
    }
  }
  for (const char* s : {"environment", "wind", "platform", "tower", "rotor", "mooring", "simulation", "outputs"}) {
    auto it = sec.find(s);
    if (it == sec.end() || it->second.empty()) continue;
    y << s << ":\n";
    put(s);
  }
  DeckImport r;
  r.yaml = y.str();
  r.approximations = c.approximations;
  r.notes = c.notes;
  r.files = c.files;
  return r;
}

LoadedCase read_any_case(const std::string& path, const std::vector<std::string>& overrides, const DeckImportOptions& opt) {
  if (!is_openfast_deck(path)) return read_case(path, overrides);
  const std::string dir = fs::path(path).parent_path().string();
  const DeckImport d = import_deck(path, dir.empty() ? "." : dir, opt);
  // The case's name stands beside the deck, so that its relative paths resolve there.
  LoadedCase c = read_case_text(d.yaml, path + " (imported)", overrides);
  c.path = path;
  // The model's identity (checkpoints, sweep keys): the imported case without its whole-line
  // comments, which name files as the deck's path was spelled (a relative and an absolute path to
  // one deck are one model; its files' bytes are in input_files, hashed by their canonical names).
  std::string kept;
  std::istringstream lines(d.yaml);
  for (std::string l; std::getline(lines, l);)
    if (l.find_first_not_of(' ') == std::string::npos || l[l.find_first_not_of(' ')] != '#') kept += l + "\n";
  c.content_hash = fnv1a_hex("imported deck\n" + kept);
  for (const std::string& r : overrides) c.content_hash = fnv1a_hex(c.content_hash + "\n--set " + r);
  for (const std::string& f : d.files) c.input_files.push_back(f);
  std::sort(c.input_files.begin(), c.input_files.end());
  c.input_files.erase(std::unique(c.input_files.begin(), c.input_files.end()), c.input_files.end());
  for (const std::string& n : d.notes) c.warnings.push_back(n);
  for (const std::string& a : d.approximations) c.warnings.push_back("approximated: " + a);
  c.approximations = d.approximations;
  return c;
}

LoadedCase load_any_case(const std::string& path, const std::vector<std::string>& overrides, const DeckImportOptions& opt) {
  LoadedCase c = read_any_case(path, overrides, opt);
  validate_models(c);
  return c;
}

}  // namespace fowt::io
