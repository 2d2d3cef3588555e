// A design of a study and its stage files (apps/sweep_design.hpp), moved from apps/sweep_run.cpp so
// that the CLI's MPI work queue and --isolate's child run the same code.
#include "apps/sweep_design.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "apps/sweep_run.hpp"
#include "apps/sweep_stages.hpp"
#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/case_unbuilt.hpp"
#include "io/csv_row.hpp"
#include "io/input_files.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

std::string result_number(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

void write_result(const fs::path& p, const std::string& key, const StageResult& r) {
  io::write_staged(p.string(), [&](std::ostream& f) {  // atomic: an interrupted sweep leaves whole files only
    f << "# key " << key << "\nstatus";
    for (const auto& m : r.metrics) f << ',' << m.first;
    f << '\n' << io::csv_field(r.status);
    for (const auto& m : r.metrics) f << ',' << result_number(m.second);
    f << '\n';
  }, "sweep");
}

bool read_result(const fs::path& p, const std::string& key, StageResult& r) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;  // a device in its place (/dev/zero) would read without end
  std::ifstream f(p);
  if (!f) return false;
  std::string l1, l2, l3;
  if (!std::getline(f, l1) || l1 != "# key " + key || !std::getline(f, l2) || !std::getline(f, l3)) return false;
  const auto names = io::split_csv_row(l2), vals = io::split_csv_row(l3);
  if (names.empty() || names.size() != vals.size()) return false;
  r.status = vals[0];
  r.key = key;
  r.metrics.clear();
  for (std::size_t i = 1; i < names.size(); ++i)
    r.metrics.push_back({names[i], vals[i].empty() ? NAN : std::strtod(vals[i].c_str(), nullptr)});
  return true;
}

std::string fatigue_key(const StudyDefinition& st) {
  if (!st.fatigue.enabled) return "";
  std::string s = " fatigue m=";
  for (double m : st.fatigue.m) s += result_number(m) + ";";
  s += " ch=";
  for (const auto& c : st.fatigue.channels) s += c + ";";
  return s + " feq=" + result_number(st.fatigue.f_eq_hz);
}

SweepContext make_context(const StudyDefinition& st, const fs::path& dir, std::function<void(const std::string&)> on_line,
                          IsolatedStage isolated) {
  std::string ch, filters;
  for (const auto& c : st.td_channels) ch += c + ";";
  for (const auto& f : st.filters) filters += f.text + ";";
  return SweepContext{st,
                      std::move(on_line),
                      dir,
                      "td t_end=" + result_number(st.td_t_end_s) + " start=" + result_number(st.td_start_s) + " ch=" + ch +
                          fatigue_key(st),
                      filters,
                      std::move(isolated)};
}

std::string design_id(std::size_t i) {
  char id[32];
  std::snprintf(id, sizeof id, "d%04zu", i + 1);
  return id;
}

namespace {

/// A design's case, or why it could not be read (its stages then fail with that message). It is
/// read, not built: its models are built once, by the stage that computes (a reused design builds
/// nothing), and that build's errors are located in the design's case (io::with_located_errors).
struct DesignCase {
  io::LoadedCase lc;
  std::string hash;   ///< of the case content, or of the error
  std::string error;  ///< "" when read
  /// Its turbulent wind is not generated yet (the key needs none of it; a reused design never
  /// pays for it): `system()` reads the case whole the first time a stage is computed.
  bool wind_pending = false;
  const StudyDefinition* st = nullptr;
  std::size_t index = 0;
  const coupling::SystemDefinition& system() {
    if (wind_pending) {
      lc = io::read_case(st->base_case, design_overrides(*st, index));
      wind_pending = false;
    }
    return lc.system;
  }
  /// A stage on this design's system, its build's errors at the design's FILE:LINE.
  template <class F>
  StageResult stage(F&& f) {
    if (!error.empty()) throw InputError(error);
    const coupling::SystemDefinition& sys = system();
    return io::with_located_errors(lc, [&] { return f(sys); });
  }
};

DesignCase load_design(const StudyDefinition& st, std::size_t i) {
  DesignCase d;
  d.st = &st;
  d.index = i;
  try {
    io::UnbuiltCase u = io::read_case_unbuilt(st.base_case, design_overrides(st, i));
    d.lc = std::move(u.loaded);
    d.wind_pending = u.wind_pending;
    // The key of a design's results: its YAML (case and section files, with the study's values),
    // every data file it reads (an edited airfoil or tower file is a new design) and this build.
    d.hash = io::fnv1a_hex(d.lc.content_hash + "|files " + io::hash_files(d.lc.input_files) + "|fowtsim " FOWT_VERSION);
  } catch (const Error& e) {
    d.error = e.what();
    d.hash = "invalid:" + io::fnv1a_hex(d.error);
  }
  return d;
}

/// One stage computed: its file written (with `key`), a line on stdout.
void finish_stage(const SweepContext& c, const fs::path& p, const std::string& key, const StageResult& r,
                  const std::string& what, std::chrono::steady_clock::time_point t1, StageCounts& n) {
  write_result(p, key, r);
  ++n.computed;
  if (!c.on_line) return;
  char b[64];
  std::snprintf(b, sizeof b, " (%.1f s)", std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
  const std::string line = "  " + what + " " + r.status.substr(0, 120) + b;
#pragma omp critical(sweep_print)
  c.on_line(line);
}

/// The linear stage of a design: its file if it has the key, else computed (in a child process
/// with `c.isolated`; a crash or timeout there is written with a key no run reuses).
StageResult design_linear(const SweepContext& c, const std::string& id, DesignCase& d, StageCounts& n) {
  StageResult lin;
  const std::string key = io::fnv1a_hex(d.hash + "|linear");
  const fs::path p = c.dir / (id + "_linear.csv");
  if (read_result(p, key, lin)) {
    ++n.reused;
  } else {
    const auto t1 = std::chrono::steady_clock::now();
    bool transient = false;
    try {
      lin = c.isolated ? c.isolated(c.dir, d.index, "linear", transient)
                       : d.stage([](const coupling::SystemDefinition& sys) { return linear_stage(sys); });
    } catch (const Error& e) {
      lin = StageResult{};
      lin.status = std::string("failed: ") + e.what();
    }
    finish_stage(c, p, transient ? "retry " + key : key, lin, id + " linear", t1, n);
  }
  if (lin.status != "ok") ++n.failed;
  return lin;
}

/// Why the time-domain stage is skipped after the linear one ("" if it runs): the linear stage
/// failed, or a filter has no metric or does not pass.
std::string filter_skip(const StudyDefinition& st, const StageResult& lin) {
  if (st.linear && lin.status != "ok") return "skipped: the linear stage failed";
  for (const auto& f : st.filters) {
    double v = NAN;
    bool found = false;
    for (const auto& m : lin.metrics)
      if (m.first == f.metric) {
        v = m.second;
        found = true;
      }
    if (!found) return "skipped: no linear metric '" + f.metric + "'";
    if (!(std::isfinite(v) && f.passes(v))) return "skipped: not " + f.text + " (" + result_number(v) + ")";
  }
  return "";
}

/// The time-domain stage of a design (after its linear stage `lin`, "ok" without one).
void design_time_domain(const SweepContext& c, const std::string& id, DesignCase& d, const StageResult& lin,
                        StageCounts& n) {
  const std::string key = io::fnv1a_hex(d.hash + "|" + c.stage_td + "|" + c.filter_text + "|" + lin.status);
  const fs::path p = c.dir / (id + "_time_domain.csv");
  StageResult td;
  if (read_result(p, key, td)) {
    ++n.reused;
  } else {
    const auto t1 = std::chrono::steady_clock::now();
    bool transient = false;
    const std::string skip = filter_skip(c.st, lin);
    if (!skip.empty()) {
      td.status = skip;
    } else {
      try {
        const std::string keep = c.st.td_keep_outputs ? (c.dir / (id + ".out")).string() : std::string();
        td = c.isolated ? c.isolated(c.dir, d.index, "time_domain", transient)
                        : d.stage([&](const coupling::SystemDefinition& sys) { return time_domain_stage(sys, c.st, d.index, keep); });
      } catch (const Error& e) {
        td = StageResult{};
        td.status = std::string("failed: ") + e.what();
      }
    }
    finish_stage(c, p, transient ? "retry " + key : key, td, id + " time domain", t1, n);
  }
  if (td.status.rfind("failed", 0) == 0) ++n.failed;
}

/// The study's stages, in the summary's order.
std::vector<std::string> study_stages(const StudyDefinition& st) {
  std::vector<std::string> s;
  if (st.linear) s.push_back("linear");
  if (st.time_domain) s.push_back("time_domain");
  return s;
}

std::string file_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

StageCounts run_design(const SweepContext& c, std::size_t i) {
  StageCounts n;
  const std::string id = design_id(i);
  DesignCase d = load_design(c.st, i);
  StageResult lin;
  if (c.st.linear) lin = design_linear(c, id, d, n);
  if (c.st.time_domain) design_time_domain(c, id, d, lin, n);
  return n;
}

StageResult compute_stage(const StudyDefinition& st, std::size_t i, const std::string& stage, const fs::path& out_dir) {
  DesignCase d = load_design(st, i);
  StageResult r;
  try {
    const std::string keep = st.td_keep_outputs ? (out_dir / "designs" / (design_id(i) + ".out")).string() : "";
    r = d.stage([&](const coupling::SystemDefinition& sys) {
      return stage == "linear" ? linear_stage(sys) : time_domain_stage(sys, st, d.index, keep);
    });
  } catch (const Error& e) {
    r = StageResult{};
    r.status = std::string("failed: ") + e.what();
  }
  return r;
}

bool collect_summary(const StudyDefinition& st, const fs::path& dir, SweepSummary& summary, std::vector<std::string>& missing) {
  const std::size_t nd = st.design_values.size();
  std::vector<std::string>& stages = summary.stages;
  stages = study_stages(st);
  summary.results.assign(nd, std::vector<StageResult>(stages.size()));
  auto& all = summary.results;
  for (std::size_t i = 0; i < nd; ++i)
    for (std::size_t s = 0; s < stages.size(); ++s) {
      const fs::path p = dir / (design_id(i) + "_" + stages[s] + ".csv");
      std::error_code ec;
      std::ifstream f;
      if (fs::is_regular_file(p, ec)) f.open(p);  // not a device in its place (/dev/zero reads without end)
      std::string l1;
      if (!f.is_open() || !std::getline(f, l1) || l1.rfind("# key ", 0) != 0 || !read_result(p, l1.substr(6), all[i][s]))
        missing.push_back(p.filename().string());
    }
  if (!missing.empty()) return false;
  std::set<std::string> seen;
  for (std::size_t s = 0; s < stages.size(); ++s)
    for (std::size_t i = 0; i < nd; ++i)
      for (const auto& m : all[i][s].metrics)
        if (seen.insert(m.first).second) {
          summary.metrics.push_back(m.first);
          summary.metric_stages.push_back(stages[s]);
        }
  return true;
}

DesignFiles design_files(const StudyDefinition& st, const fs::path& dir, std::size_t i) {
  DesignFiles f;
  for (const std::string& s : study_stages(st)) {
    const std::string name = design_id(i) + "_" + s + ".csv";
    std::error_code ec;
    if (fs::is_regular_file(dir / name, ec)) f.push_back({name, file_bytes(dir / name)});
  }
  return f;
}

void put_design_files(const fs::path& dir, const DesignFiles& files) {
  for (const auto& [name, bytes] : files) {
    if (name.find('/') != std::string::npos || name.empty()) throw OutputError("sweep: a design file name '" + name + "' from another rank");
    const fs::path p = dir / name;
    if (fs::exists(p) && file_bytes(p) == bytes) continue;
    io::write_staged(p.string(), [&](std::ostream& f) { f << bytes; }, "sweep");
  }
}

}  // namespace fowt::apps
