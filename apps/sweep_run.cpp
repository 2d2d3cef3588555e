// The design study run (apps/sweep_run.hpp): designs in parallel, each stage a file, the merged summary.
// Moved from apps/cmd_sweep.cpp (the CLI keeps its options, --list, the plots and the warning) so that
// Python's fowtsim.sweep runs the same code.
#include "apps/sweep_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "apps/load_case_report.hpp"
#include "apps/sweep_stages.hpp"
#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/case_unbuilt.hpp"
#include "io/input_files.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

std::string clean_csv(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = c == '\n' || c == '\r' ? ' ' : ';';
  return s;
}

namespace {


std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

/// A stage's result file: "# key HASH", "status,<names>", "<status>,<values>".
void write_result(const fs::path& p, const std::string& key, const StageResult& r) {
  const fs::path tmp = p.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f = io::open_output(tmp.string(), "sweep");
    f << "# key " << key << "\nstatus";
    for (const auto& m : r.metrics) f << ',' << m.first;
    f << '\n' << clean_csv(r.status);
    for (const auto& m : r.metrics) f << ',' << num(m.second);
    f << '\n';
    io::close_output(f, p.string());
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);  // atomic: an interrupted sweep leaves whole files only
  if (ec) throw OutputError("cannot write " + p.string() + ": " + ec.message());
}

bool read_result(const fs::path& p, const std::string& key, StageResult& r) {
  std::ifstream f(p);
  if (!f) return false;
  std::string l1, l2, l3;
  if (!std::getline(f, l1) || l1 != "# key " + key || !std::getline(f, l2) || !std::getline(f, l3)) return false;
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');) v.push_back(x);
    if (!s.empty() && s.back() == ',') v.push_back("");
    return v;
  };
  const auto names = split(l2), vals = split(l3);
  if (names.empty() || names.size() != vals.size()) return false;
  r.status = vals[0];
  r.key = key;
  r.metrics.clear();
  for (std::size_t i = 1; i < names.size(); ++i)
    r.metrics.push_back({names[i], vals[i].empty() ? NAN : std::strtod(vals[i].c_str(), nullptr)});
  return true;
}

int env_int(const char* a, const char* b, int fallback) {
  for (const char* k : {a, b})
    if (const char* v = std::getenv(k)) return std::atoi(v);
  return fallback;
}

/// What the stages of every design share.
struct SweepContext {
  const StudyDefinition& st;
  const std::function<void(const std::string&)>& on_line;  ///< the progress lines (may be empty)
  fs::path dir;             ///< OUTPUT/designs: one file per design and stage
  std::string stage_td;     ///< the time-domain settings, part of its stage key
  std::string filter_text;  ///< the filters, part of its stage key
};

/// Stages computed, reused from an earlier run, failed.
struct StageCounts {
  int computed = 0, reused = 0, failed = 0;
};

std::string design_id(std::size_t i) {
  char id[32];
  std::snprintf(id, sizeof id, "d%04zu", i + 1);
  return id;
}

/// A design's case, or why it could not be read (its stages then fail with that message).
struct DesignCase {
  coupling::SystemDefinition sys;
  std::string hash;   ///< of the case content, or of the error
  std::string error;  ///< "" when read
  /// Its turbulent wind is not generated yet (the key needs none of it; a reused design never
  /// pays for it): `system()` loads the case whole the first time a stage is computed.
  bool wind_pending = false;
  const StudyDefinition* st = nullptr;
  std::size_t index = 0;
  const coupling::SystemDefinition& system() {
    if (wind_pending) {
      sys = io::load_case(st->base_case, design_overrides(*st, index)).system;
      wind_pending = false;
    }
    return sys;
  }
};

DesignCase load_design(const StudyDefinition& st, std::size_t i) {
  DesignCase d;
  d.st = &st;
  d.index = i;
  try {
    io::UnbuiltCase u = io::load_case_unbuilt(st.base_case, design_overrides(st, i));
    const io::LoadedCase& lc = u.loaded;
    d.wind_pending = u.wind_pending;
    // The key of a design's results: its YAML (case and section files, with the study's values),
    // every data file it reads (an edited airfoil or tower file is a new design) and this build.
    d.hash = io::fnv1a_hex(lc.content_hash + "|files " + io::hash_files(lc.input_files) + "|fowtsim " FOWT_VERSION);
    d.sys = lc.system;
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

/// The linear stage of a design: its file if it has the key, else computed.
StageResult design_linear(const SweepContext& c, const std::string& id, DesignCase& d, StageCounts& n) {
  StageResult lin;
  const std::string key = io::fnv1a_hex(d.hash + "|linear");
  const fs::path p = c.dir / (id + "_linear.csv");
  if (read_result(p, key, lin)) {
    ++n.reused;
  } else {
    const auto t1 = std::chrono::steady_clock::now();
    try {
      if (!d.error.empty()) throw InputError(d.error);
      lin = linear_stage(d.system());
    } catch (const Error& e) {
      lin = StageResult{};
      lin.status = std::string("failed: ") + e.what();
    }
    finish_stage(c, p, key, lin, id + " linear", t1, n);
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
    if (!(std::isfinite(v) && f.passes(v))) return "skipped: not " + f.text + " (" + num(v) + ")";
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
    const std::string skip = filter_skip(c.st, lin);
    if (!skip.empty()) {
      td.status = skip;
    } else {
      try {
        if (!d.error.empty()) throw InputError(d.error);
        td = time_domain_stage(d.system(), c.st, c.st.td_keep_outputs ? (c.dir / (id + ".out")).string() : std::string());
      } catch (const Error& e) {
        td = StageResult{};
        td.status = std::string("failed: ") + e.what();
      }
    }
    finish_stage(c, p, key, td, id + " time domain", t1, n);
  }
  if (td.status.rfind("failed", 0) == 0) ++n.failed;
}

StageCounts run_design(const SweepContext& c, std::size_t i) {
  StageCounts n;
  const std::string id = design_id(i);
  DesignCase d = load_design(c.st, i);
  StageResult lin;
  if (c.st.linear) lin = design_linear(c, id, d, n);
  if (c.st.time_domain) design_time_domain(c, id, d, lin, n);
  return n;
}

/// Every design's stages from their files into `summary`; false (and a line saying so) while a
/// design's file is still missing: the designs of other ranks are still running.
bool collect_summary(const SweepContext& c, const fs::path& dir, int rank, SweepSummary& summary) {
  const StudyDefinition& st = c.st;
  const std::size_t nd = st.design_values.size();
  std::vector<std::string>& stages = summary.stages;
  if (st.linear) stages.push_back("linear");
  if (st.time_domain) stages.push_back("time_domain");
  summary.results.assign(nd, std::vector<StageResult>(stages.size()));
  auto& all = summary.results;
  for (std::size_t i = 0; i < nd; ++i)
    for (std::size_t s = 0; s < stages.size(); ++s) {
      const fs::path p = dir / (design_id(i) + "_" + stages[s] + ".csv");
      std::ifstream f(p);
      std::string l1;
      if (!f || !std::getline(f, l1)) {
        if (c.on_line)
          c.on_line("designs of other ranks are still running: rank " + std::to_string(rank) + " leaves the summary to the last one");
        return false;
      }
      read_result(p, l1.substr(6), all[i][s]);
    }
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

/// OUTPUT/summary.csv, written whole then renamed; returns the count of failed design stages.
int write_summary_csv(const fs::path& sum, const std::string& study_path, const StudyDefinition& st,
                      const SweepSummary& summary) {
  const fs::path tmp = sum.parent_path() / ("summary.csv.tmp" + std::to_string(::getpid()));
  int n_failed = 0;
  {
    std::ofstream f = io::open_output(tmp.string(), "sweep");
    f << "# fowtsim sweep " << study_path << " (FNV-1a 64 " << st.text_hash << "), base " << st.base_case << "\n";
    f << "# parameters: ";
    for (std::size_t j = 0; j < st.parameters.size(); ++j) f << (j ? "," : "") << clean_csv(st.parameters[j].name);
    f << "\n";
    f << "design,stage,status";
    for (const auto& p : st.parameters) f << ',' << clean_csv(p.name);
    for (const auto& c : summary.metrics) f << ',' << c;
    f << '\n';
    for (std::size_t i = 0; i < summary.results.size(); ++i)
      for (std::size_t s = 0; s < summary.stages.size(); ++s) {
        const StageResult& r = summary.results[i][s];
        if (r.status.rfind("failed", 0) == 0) ++n_failed;
        f << i + 1 << ',' << summary.stages[s] << ',' << clean_csv(r.status);
        for (const auto& v : st.design_values[i]) f << ',' << clean_csv(v);
        std::map<std::string, double> m(r.metrics.begin(), r.metrics.end());
        for (const auto& c : summary.metrics) f << ',' << (m.count(c) ? num(m[c]) : "");
        f << '\n';
      }
    io::close_output(f, sum.string());
  }
  std::error_code ec;
  fs::rename(tmp, sum, ec);
  if (ec) throw OutputError("cannot write " + sum.string() + ": " + ec.message());
  return n_failed;
}

/// This process's share of the designs: design i is rank (i mod size)'s, for processes started by
/// mpirun (OpenMPI, MPICH); all of them without.
struct RankShare {
  int rank = 0, size = 1;
  std::vector<std::size_t> designs;
};

RankShare rank_share(std::size_t n_designs) {
  RankShare r;
  r.size = std::max(1, env_int("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", 1));
  r.rank = std::clamp(env_int("OMPI_COMM_WORLD_RANK", "PMI_RANK", 0), 0, r.size - 1);
  for (std::size_t i = 0; i < n_designs; ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(r.size)) == r.rank) r.designs.push_back(i);
  return r;
}

/// This process's thread budget: --threads, else the study's `threads:`, else OpenMP's default.
int use_threads(int threads, const StudyDefinition& st) {
  if (threads <= 0 && st.threads > 0) threads = st.threads;
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// The fatigue settings in the time-domain stage's key ("" without `fatigue:`, so the keys of
/// other studies are those they had).
std::string fatigue_key(const StudyDefinition& st) {
  if (!st.fatigue.enabled) return "";
  std::string s = " fatigue m=";
  for (double m : st.fatigue.m) s += num(m) + ";";
  s += " ch=";
  for (const auto& c : st.fatigue.channels) s += c + ";";
  return s + " feq=" + num(st.fatigue.f_eq_hz);
}


}  // namespace

SweepRun run_study(const StudyDefinition& st, const SweepRunOptions& o) {
  SweepRun run;
  const bool hdf5 = o.hdf5 || st.hdf5;
  const fs::path out = o.output_dir.empty() ? fs::path(st.output_dir) : fs::path(o.output_dir);
  run.output_dir = out.string();
  const SweepContext c{st, o.on_line, out / "designs",
                       "td t_end=" + num(st.td_t_end_s) + " start=" + num(st.td_start_s) + " ch=" +
                           [&] { std::string s; for (const auto& ch : st.td_channels) s += ch + ";"; return s; }() +
                           fatigue_key(st),
                       [&] { std::string s; for (const auto& f : st.filters) s += f.text + ";"; return s; }()};
  io::require_output_dir(out.string(), "sweep");
  io::require_output_dir(c.dir.string(), "sweep");
  const std::size_t nd = st.design_values.size();
  // Ranks work on their own files; the last to finish writes the summary.
  const RankShare share = rank_share(nd);
  run.rank = share.rank;
  run.size = share.size;
  run.designs_run = share.designs.size();
  run.threads = use_threads(o.threads, st);
  auto say = [&o](const std::string& s) {
    if (o.on_line) o.on_line(s);
  };
  {
    char b[512];
    std::snprintf(b, sizeof b, "%zu designs (%s%s), rank %d of %d: %zu of them, %d thread(s)", nd,
                  st.linear ? "linear" : "", st.time_domain ? (st.linear ? " + time domain" : "time domain") : "",
                  share.rank, share.size, share.designs.size(), run.threads);
    say("fowtsim sweep: " + st.path + ": " + b);
  }
  const auto t0 = std::chrono::steady_clock::now();
  int computed = 0, reused = 0, failed = 0;
  // A design's file not written (a full disk: OutputError) stops the study with it, after the loop:
  // no exception may leave an OpenMP loop.
  std::exception_ptr stop;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : computed, reused, failed)
  for (std::size_t k = 0; k < share.designs.size(); ++k) {
    try {
      const StageCounts n = run_design(c, share.designs[k]);
      computed += n.computed;
      reused += n.reused;
      failed += n.failed;
    } catch (...) {
#pragma omp critical(sweep_stop)
      if (!stop) stop = std::current_exception();
    }
  }
  if (stop) std::rethrow_exception(stop);
  run.computed = computed;
  run.reused = reused;
  run.failed = failed;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    char b[160];
    std::snprintf(b, sizeof b, "rank %d: %d stage(s) computed, %d reused, in %.2f s wall", share.rank, computed, reused,
                  run.wall_s);
    say(b);
  }
  if (!collect_summary(c, c.dir, share.rank, run.summary)) return run;
  run.complete = true;
  const fs::path sum = out / "summary.csv";
  run.failed_rows = write_summary_csv(sum, st.path, st, run.summary);
  run.files.push_back(sum.string());
  say("-> " + sum.string() + " (" + std::to_string(nd) + " designs x " + std::to_string(run.summary.stages.size()) +
      " stage(s))");
  if (hdf5) {  // the same table, typed columns (docs/sweep.md)
    const fs::path h5 = out / "summary.h5";
    write_summary_hdf5(h5.string(), st, run.summary);
    run.files.push_back(h5.string());
    say("-> " + h5.string());
  }
  if (st.has_load_cases) {  // fatigue.csv and extremes.csv, from the summary's rows alone
    for (const std::string& f : write_load_case_report(out, st, run.summary)) {
      run.files.push_back(f);
      say("-> " + f);
    }
  }
  return run;
}

}  // namespace fowt::apps
