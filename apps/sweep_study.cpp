#include "apps/sweep_study.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/bounded_input.hpp"
#include "io/case_file.hpp"
#include "io/hdf5_table.hpp"
#include "io/yaml_node.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

bool StudyFilter::passes(double x) const {
  if (op == "<") return x < value;
  if (op == "<=") return x <= value;
  if (op == ">") return x > value;
  return x >= value;
}

namespace {
std::string scalar_text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}
/// `fatigue: {m: [3, 4, 10], channels: [...], f_eq_hz: 1, sn: [{channel, m, s_ref, n_ref}]}` and
/// `extremes: {channels: [...], gumbel: true, quantile: 0.5}`.
void read_fatigue_and_extremes(const io::Node& top, StudyDefinition& s) {
  if (auto f = top.optional_child("fatigue")) {
    f->allow_only({"m", "channels", "f_eq_hz", "sn"});
    s.fatigue.enabled = true;
    s.fatigue.m = f->has("m") ? f->numbers("m") : std::vector<double>{3.0, 4.0, 10.0};
    if (s.fatigue.m.empty()) f->error_at("m", "expected at least one Wöhler exponent");
    for (double m : s.fatigue.m)
      if (!(m > 0.0)) f->error_at("m", "every Wöhler exponent must be > 0");
    s.fatigue.channels = f->texts("channels");
    s.fatigue.f_eq_hz = f->positive("f_eq_hz", 1.0);
    if (f->has("sn")) {
      for (const io::Node& c : f->child("sn").sequence()) {
        c.allow_only({"channel", "m", "s_ref", "n_ref"});
        StudySnCurve sn{c.text("channel"), c.positive("m"), c.positive("s_ref"), c.positive("n_ref")};
        if (std::find(s.fatigue.m.begin(), s.fatigue.m.end(), sn.m) == s.fatigue.m.end())
          c.error_at("m", "must be one of fatigue.m (the DELs computed)");
        s.fatigue.sn.push_back(sn);
      }
    }
  }
  if (auto e = top.optional_child("extremes")) {
    e->allow_only({"channels", "gumbel", "quantile"});
    if (!s.has_load_cases) e->error("extremes per DLC need `load_cases`");
    s.extremes.channels = e->texts("channels");
    s.extremes.gumbel = e->boolean("gumbel", false);
    s.extremes.quantile = e->number("quantile", 0.5);
    if (!(s.extremes.quantile > 0.0 && s.extremes.quantile < 1.0)) e->error_at("quantile", "expected a probability in (0, 1)");
  }
}

/// `parameters`: name, the case key(s) it sets, its values (their YAML text).
void read_parameters(const io::Node& top, StudyDefinition& s) {
  for (const io::Node& p : top.has("load_cases") ? std::vector<io::Node>{} : top.child("parameters").sequence()) {
    p.allow_only({"name", "set", "values"});
    StudyParameter sp;
    sp.name = p.text("name");
    if (p.has("set")) {
      if (p.raw()["set"].IsSequence()) sp.keys = p.texts("set");
      else sp.keys.push_back(p.text("set"));
    } else {
      p.error_at("set", "missing: the case key(s) this parameter sets, e.g. platform.hull.members.3.diameter");
    }
    if (p.has("values") && p.raw()["values"].IsSequence()) {
      for (const auto& v : p.raw()["values"]) sp.values.push_back(scalar_text(v));
      if (sp.values.empty()) p.error_at("values", "needs at least one value");
    } else if (top.text("designs", "grid") == "grid") {
      p.error_at("values", "missing: a list of values");
    }
    for (const auto& q : s.parameters)
      if (q.name == sp.name) p.error_at("name", "parameter '" + sp.name + "' is defined twice");
    for (const char* fixed : {"design", "stage", "status", "key"})
      if (sp.name == fixed) p.error_at("name", "'" + sp.name + "' is a column of the summary already; choose another name");
    if (sp.name == "table")  // refused here, not after the designs have run (summary.h5's pandas dataset)
      p.error_at("name", "'table' is the name of summary.h5's pandas dataset (apps/sweep_summary.cpp); choose another name");
    s.parameters.push_back(sp);
  }
}

/// The designs: a DLC table (`load_cases`), the grid of the parameters' values, or a `table`.
void read_designs(const io::Node& top, const YAML::Node& root, const ErrorList& errs, StudyDefinition& s) {
  const std::string mode = top.choice("designs", {"grid", "table"}, "grid");
  if (auto lc = top.optional_child("load_cases")) {
    // A DLC table: its designs and label columns instead of parameters (docs/load_cases.md).
    for (const char* k : {"parameters", "designs", "table"})
      if (top.has(k)) top.error_at(k, "not with `load_cases` (its table gives the designs)");
    s.has_load_cases = true;
    if (!lc->is_map()) lc->error("expected a mapping: turbine_class, turbulence_class, metocean, dlcs, ...");
    else s.load_cases = expand_load_cases(*lc);
    for (const auto& c : s.load_cases.columns) s.parameters.push_back(StudyParameter{c, {}, {}});
    s.design_values = s.load_cases.rows;
  } else if (mode == "grid") {
    if (top.has("table")) top.error_at("table", "only with `designs: table`");
    std::size_t n = 1;
    for (const auto& p : s.parameters) n *= std::max<std::size_t>(1, p.values.size());
    if (n > 1000000) top.error_at("parameters", "the grid has more than 1e6 designs");
    else if (!s.parameters.empty() && errs.empty())
      for (std::size_t i = 0; i < n; ++i) {
        // The first parameter varies slowest (row-major, as nested loops in the order given).
        std::vector<std::string> row(s.parameters.size());
        std::size_t k = i;
        for (std::size_t j = s.parameters.size(); j-- > 0;) {
          const auto& vals = s.parameters[j].values;
          row[j] = vals[k % vals.size()];
          k /= vals.size();
        }
        s.design_values.push_back(row);
      }
  } else {
    if (!top.has("table")) top.error_at("table", "missing: with `designs: table`, one row of values per design");
    else {
      std::size_t r = 0;
      for (const auto& row : root["table"]) {
        if (!row.IsSequence() || row.size() != s.parameters.size())
          top.error_at("table", "row " + std::to_string(r) + ": expected " + std::to_string(s.parameters.size()) +
                                    " values (one per parameter, in their order)");
        else {
          std::vector<std::string> v;
          for (const auto& x : row) v.push_back(scalar_text(x));
          s.design_values.push_back(v);
        }
        ++r;
      }
    }
  }
}

/// `stages`: `linear: {}` and/or `time_domain: {t_end, start, channels, when, keep_outputs}`.
void read_stages(const io::Node& top, StudyDefinition& s) {
  if (auto st = top.optional_child("stages")) {
    st->allow_only({"linear", "time_domain"});
    s.linear = st->has("linear") || (st->raw()["linear"] && st->raw()["linear"].IsNull());
    if (st->raw()["linear"]) s.linear = true;
    if (st->raw()["time_domain"]) {
      s.time_domain = true;
      const io::Node td = st->child("time_domain");
      if (td.is_map()) {
        td.allow_only({"t_end", "start", "channels", "when", "keep_outputs"});
        s.td_keep_outputs = td.boolean("keep_outputs", false);
        s.td_t_end_s = td.has("t_end") ? td.positive("t_end") : 0.0;
        s.td_start_s = td.non_negative("start", 0.0);
        if (s.td_t_end_s > 0.0 && s.td_start_s >= s.td_t_end_s) td.error_at("start", "must be before t_end");
        if (td.has("channels")) s.td_channels = td.texts("channels");
        if (td.has("when")) {
          for (const std::string& w : td.texts("when")) {
            std::istringstream ws(w);
            StudyFilter f;
            f.text = w;
            std::string val;
            ws >> f.metric >> f.op >> val;
            char* end = nullptr;
            f.value = std::strtod(val.c_str(), &end);
            if (f.metric.empty() || (f.op != "<" && f.op != "<=" && f.op != ">" && f.op != ">=") || val.empty() || *end != '\0')
              td.error_at("when", "'" + w + "': expected 'METRIC OP VALUE' with OP one of < <= > >= (e.g. 'period_heave_s >= 20')");
            s.filters.push_back(f);
          }
          if (!s.linear) td.error_at("when", "filters read the linear stage's metrics: add `linear: {}` to the stages");
        }
      }
    }
  }
}

/// What the stages, fatigue and extremes ask of each other.
void check_stage_needs(const io::Node& top, StudyDefinition& s) {
  if (!s.linear && !s.time_domain) top.error_at("stages", "missing: `linear: {}` and/or `time_domain: {...}`");
  if ((s.fatigue.enabled || s.has_load_cases) && !s.time_domain)
    top.error_at("stages", "`fatigue` and `load_cases` need a `time_domain` stage");
  for (const auto* list : {&s.fatigue.channels, &s.extremes.channels})
    for (const auto& c : *list)
      if (!s.td_channels.empty() && std::find(s.td_channels.begin(), s.td_channels.end(), c) == s.td_channels.end())
        top.error_at(list == &s.fatigue.channels ? "fatigue" : "extremes",
                     "channel '" + c + "' is not one of stages.time_domain.channels");
  for (const auto& sn : s.fatigue.sn) {
    const auto& ch = s.fatigue.channels.empty() ? s.td_channels : s.fatigue.channels;
    if (!ch.empty() && std::find(ch.begin(), ch.end(), sn.channel) == ch.end())
      top.error_at("fatigue", "sn: channel '" + sn.channel + "' is not one of the fatigue channels");
  }
}

/// `output`: a folder, or `{dir, hdf5}`.
void read_output(const io::Node& top, const std::string& path, StudyDefinition& s) {
  // Results go to `output` (relative to the study file) or, by default, to <study>_sweep in the
  // current folder (the CLI's -o overrides both); `output: {dir: DIR, hdf5: true}` also asks for
  // summary.h5.
  s.output_dir = fs::path(path).stem().string() + "_sweep";
  if (top.has("output") && top.raw()["output"].IsMap()) {
    const io::Node o = top.child("output");
    o.allow_only({"dir", "hdf5"});
    if (o.has("dir")) s.output_dir = o.relative_to_file(o.text("dir"));
    s.hdf5 = o.boolean("hdf5", false);
    if (s.hdf5 && !io::hdf5_available())
      o.error_at("hdf5", "this fowtsim was built without HDF5 (install libhdf5-dev, re-run cmake and rebuild), or drop the key");
  } else if (top.has("output")) {
    s.output_dir = top.relative_to_file(top.text("output"));
  }
}

/// Every parameter's keys and every DLC's first design load on the base case.
void check_designs_load(const StudyDefinition& s, const std::string& path) {
  // Every design must give a valid case: checked here so that a typo in a key fails before any run.
  // (A value that makes a design invalid, e.g. a negative diameter, is that design's failure instead:
  // the case is read, not built.)
  for (std::size_t j = 0; j < s.parameters.size() && !s.design_values.empty(); ++j)
    for (const auto& k : s.parameters[j].keys) {
      try {
        io::read_case(s.base_case, {k + "=" + s.design_values.front()[j]});
      } catch (const InputError& e) {
        const std::string msg = e.what();
        if (msg.find("unknown key") != std::string::npos || msg.find("--set") != std::string::npos)
          throw InputError(path + ": parameters: '" + s.parameters[j].name + "' sets '" + k +
                           "', which the base case does not take:\n" + msg);
      }
    }
  // The first design of each DLC must load: a base case without the keys a DLC sets (a JONSWAP sea
  // as environment.waves.0, a rotor with a controller, mooring lines) is an error before any run.
  if (s.has_load_cases) {
    std::set<std::string> checked;
    for (std::size_t i = 0; i < s.design_values.size(); ++i)
      if (checked.insert(s.design_values[i][0]).second) {
        try {
          // Keys and values checked; the turbulence (seconds per field) not generated: one second
          // of a 3 x 3 grid instead.
          std::vector<std::string> o = design_overrides(s, i);
          o.push_back("simulation.t_end=1");
          if (o.front().find("type: turbulent") != std::string::npos)
            for (const char* k : {"wind.grid.ny=3", "wind.grid.nz=3", "wind.grid.dt_s=0.5", "wind.grid.duration_s=2"}) o.push_back(k);
          io::load_case(s.base_case, o);
        } catch (const InputError& e) {
          throw InputError(path + ": load_cases: DLC " + s.design_values[i][0] + ": its first design does not load on the base case " +
                           s.base_case + " (the DLC sets wind, environment.waves.0.hs/tp, simulation.seed" +
                           (s.design_values[i][0] == "6.1" ? std::string(", rotor.controller") : s.design_values[i][0] == "2.1" ? ", rotor.shutdown" : s.design_values[i][0] == "line_failure" ? ", mooring.lines.K.break_time" : "") +
                           "):\n" + e.what());
        }
      }
  }
}

}  // namespace

StudyDefinition read_study(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the study file");
  const std::string text = io::read_bounded(in, path, "study file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + io::yaml_message(e));
  }
  if (!root.IsMap()) throw InputError(path + ": a study file is a YAML mapping (docs/sweep.md)");
  ErrorList errs;
  auto file = std::make_shared<const std::string>(path);
  io::Node top(root, "", file, &errs);
  top.allow_only({"fowtsim_sweep", "title", "base", "parameters", "designs", "table", "stages", "output", "threads",
                  "load_cases", "fatigue", "extremes"});
  StudyDefinition s;
  s.path = path;
  s.text_hash = io::fnv1a_hex(text);
  if (top.integer("fowtsim_sweep", 0) != 1) top.error_at("fowtsim_sweep", "missing or unsupported format version; add `fowtsim_sweep: 1`");
  s.title = top.text("title", "");
  s.base_case = top.relative_to_file(top.text("base"));
  if (!s.base_case.empty() && !fs::exists(s.base_case)) top.error_at("base", "no case file '" + s.base_case + "'");
  read_parameters(top, s);
  read_designs(top, root, errs, s);
  if (s.parameters.empty() && !s.has_load_cases) top.error_at("parameters", "needs at least one parameter");
  read_fatigue_and_extremes(top, s);
  read_stages(top, s);
  check_stage_needs(top, s);
  read_output(top, path, s);
  s.threads = static_cast<int>(top.integer("threads", 0));
  if (s.threads < 0) top.error_at("threads", "must be >= 0 (0: all cores)");
  errs.throw_if_any();
  check_designs_load(s, path);
  if (s.design_values.empty()) throw InputError(path + ": the study has no designs");
  return s;
}

std::vector<std::string> design_overrides(const StudyDefinition& s, std::size_t i) {
  std::vector<std::string> o;
  for (std::size_t j = 0; j < s.parameters.size(); ++j)
    for (const auto& k : s.parameters[j].keys) o.push_back(k + "=" + s.design_values[i][j]);
  if (s.has_load_cases && i < s.load_cases.overrides.size())
    o.insert(o.end(), s.load_cases.overrides[i].begin(), s.load_cases.overrides[i].end());
  return o;
}

double design_t_end(const StudyDefinition& s, std::size_t i) {
  if (s.has_load_cases && i < s.load_cases.t_end_s.size() && std::isfinite(s.load_cases.t_end_s[i])) return s.load_cases.t_end_s[i];
  return s.td_t_end_s > 0.0 ? s.td_t_end_s : NAN;
}

}  // namespace fowt::apps
