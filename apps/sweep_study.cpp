#include "apps/sweep_study.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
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
}  // namespace

StudyDefinition read_study(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the study file");
  std::stringstream ss;
  ss << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(ss.str());
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + io::yaml_message(e));
  }
  if (!root.IsMap()) throw InputError(path + ": a study file is a YAML mapping (docs/sweep.md)");
  ErrorList errs;
  auto file = std::make_shared<const std::string>(path);
  io::Node top(root, "", file, &errs);
  top.allow_only({"fowtsim_sweep", "title", "base", "parameters", "designs", "table", "stages", "output", "threads"});
  StudyDefinition s;
  s.path = path;
  s.text_hash = io::fnv1a_hex(ss.str());
  if (top.integer("fowtsim_sweep", 0) != 1) top.error_at("fowtsim_sweep", "missing or unsupported format version; add `fowtsim_sweep: 1`");
  s.title = top.text("title", "");
  s.base_case = top.relative_to_file(top.text("base"));
  if (!s.base_case.empty() && !fs::exists(s.base_case)) top.error_at("base", "no case file '" + s.base_case + "'");
  for (const io::Node& p : top.child("parameters").sequence()) {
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
    s.parameters.push_back(sp);
  }
  const std::string mode = top.choice("designs", {"grid", "table"}, "grid");
  if (mode == "grid") {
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
  if (s.parameters.empty()) top.error_at("parameters", "needs at least one parameter");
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
  if (!s.linear && !s.time_domain) top.error_at("stages", "missing: `linear: {}` and/or `time_domain: {...}`");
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
  s.threads = static_cast<int>(top.integer("threads", 0));
  if (s.threads < 0) top.error_at("threads", "must be >= 0 (0: all cores)");
  errs.throw_if_any();
  // Every design must give a valid case: checked here so that a typo in a key fails before any run.
  // (A value that makes a design invalid, e.g. a negative diameter, is that design's failure instead.)
  for (std::size_t j = 0; j < s.parameters.size() && !s.design_values.empty(); ++j)
    for (const auto& k : s.parameters[j].keys) {
      try {
        io::load_case(s.base_case, {k + "=" + s.design_values.front()[j]});
      } catch (const InputError& e) {
        const std::string msg = e.what();
        if (msg.find("unknown key") != std::string::npos || msg.find("--set") != std::string::npos)
          throw InputError(path + ": parameters: '" + s.parameters[j].name + "' sets '" + k +
                           "', which the base case does not take:\n" + msg);
      }
    }
  if (s.design_values.empty()) throw InputError(path + ": the study has no designs");
  return s;
}

std::vector<std::string> design_overrides(const StudyDefinition& s, std::size_t i) {
  std::vector<std::string> o;
  for (std::size_t j = 0; j < s.parameters.size(); ++j)
    for (const auto& k : s.parameters[j].keys) o.push_back(k + "=" + s.design_values[i][j]);
  return o;
}

}  // namespace fowt::apps
