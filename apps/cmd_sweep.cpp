// fowtsim sweep STUDY.yaml [-o DIR] [--threads N] [--plot] [--hdf5]: a design study (docs/sweep.md). Each design is the
// base case with the study's parameters set; stages: linear screening (natural periods, RAO peaks,
// significant responses), then, for the designs that pass its filters, a time-domain run
// (statistics and spectral peak of chosen channels). Designs run in parallel (OpenMP); processes
// started by mpirun share them by rank. Every finished design and stage is a file in
// OUTPUT/designs/, so an interrupted sweep resumes where it stopped; OUTPUT/summary.csv has one row
// per design and stage, in design order, whatever the thread or rank count (and with --hdf5 the same
// table as OUTPUT/summary.h5). A failing design is a row with its message; the sweep goes on and
// exits 0 with a warning count.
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

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "apps/plot_runner.hpp"
#include "apps/sweep_isolate.hpp"
#include "apps/sweep_lock.hpp"
#include "apps/sweep_queue.hpp"
#include "apps/sweep_share.hpp"
#include "apps/sweep_study.hpp"
#include "apps/sweep_summary.hpp"
#include "core/error.hpp"
#include "analysis/linear_screening.hpp"
#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "io/case_unbuilt.hpp"
#include "io/hdf5_table.hpp"
#include "io/input_files.hpp"
#include "io/openfast_out.hpp"
#include "io/output_file.hpp"
#include "apps/load_case_report.hpp"
#include "post/fatigue.hpp"
#include "post/harmonic.hpp"
#include "post/rainflow.hpp"
#include "post/peaks.hpp"
#include "post/statistics.hpp"
#include "post/welch.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

std::string clean(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = c == '\n' || c == '\r' ? ' ' : ';';
  return s;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

StageResult linear_stage(const coupling::SystemDefinition& sys) {
  StageResult r;
  const analysis::LinearScreening s = analysis::screen_linear(sys);
  const char* dofs[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int d = 0; d < 6; ++d) r.metrics.push_back({std::string("period_") + dofs[d] + "_s", s.period_s[static_cast<std::size_t>(d)]});
  for (int d = 0; d < 6; ++d) {
    const double z = s.damping_ratio[static_cast<std::size_t>(d)];
    r.metrics.push_back({std::string("damping_") + dofs[d], std::abs(z) < 1e-12 ? 0.0 : z});  // round-off of an undamped mode
  }
  for (int d = 0; d < 6; ++d)
    r.metrics.push_back({std::string("rao_peak_") + dofs[d] + (d < 3 ? "_m/m" : "_deg/m"), s.rao_peak[static_cast<std::size_t>(d)]});
  for (int d = 0; d < 6; ++d)
    r.metrics.push_back({std::string("rao_peak_") + dofs[d] + "_period_s", s.rao_peak_period_s[static_cast<std::size_t>(d)]});
  for (int d = 0; d < 6; ++d)
    r.metrics.push_back({std::string("sig_") + dofs[d] + (d < 3 ? "_m" : "_deg"), s.significant[static_cast<std::size_t>(d)]});
  for (int d = 0; d < 6; ++d)
    r.metrics.push_back({std::string("equilibrium_") + dofs[d] + (d < 3 ? "_m" : "_deg"), s.equilibrium(d)});
  if (std::isfinite(s.wave_period_s)) {  // one regular wave: the RAO there, beside the time domain's first harmonic
    r.metrics.push_back({"wave_period_s", s.wave_period_s});
    r.metrics.push_back({"wave_heading_deg", s.wave_heading_deg});
    for (int d = 0; d < 6; ++d) {
      r.metrics.push_back({std::string("rao_") + dofs[d] + (d < 3 ? "_m/m" : "_deg/m"), s.wave_rao[static_cast<std::size_t>(d)]});
      r.metrics.push_back({std::string("rao_") + dofs[d] + "_phase_deg", s.wave_rao_phase_deg[static_cast<std::size_t>(d)]});
    }
  }
  return r;
}

/// Keeps the rows of a run in memory.
struct MemorySink : coupling::OutputSink {
  std::vector<coupling::ChannelInfo> channels;
  std::vector<std::vector<double>> rows;
  void begin(const std::vector<coupling::ChannelInfo>& c) override { channels = c; }
  void row(const std::vector<double>& v) override { rows.push_back(v); }
  void flush() override {}
};

/// The DEL column of channel `name` for exponent m: `<ch>_del_m<m>_<unit>`.
std::string del_metric(const std::string& name, double m, const std::string& unit) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", m);
  return name + "_del_m" + b + "_" + unit;
}

/// The short-term DELs of the study's fatigue channels (rainflow ASTM E1049 with half cycles,
/// DEL = (sum n S^m / N_eq)^(1/m), N_eq = f_eq T over the window: MLife's, as `fowtsim fatigue`),
/// and T as `fatigue_duration_s`.
void fatigue_metrics(const std::vector<double>& t, const MemorySink& out, const StudyDefinition& st, StageResult& r) {
  post::TimeWindow w;
  w.t_start_s = st.td_start_s;
  const post::IndexRange ir = post::window_indices(t, w);
  if (ir.size() < 2) throw InputError("fatigue: fewer than 2 samples after stages.time_domain.start");
  const double duration = t[ir.last - 1] - t[ir.first];
  const double n_eq = st.fatigue.f_eq_hz * duration;
  std::vector<std::string> want = st.fatigue.channels;
  if (want.empty())
    for (std::size_t c = 1; c < out.channels.size(); ++c) want.push_back(out.channels[c].name);
  std::vector<double> x(ir.size());
  for (const std::string& ch : want) {
    std::size_t c = 1;
    while (c < out.channels.size() && out.channels[c].name != ch) ++c;
    if (c == out.channels.size()) throw InputError("fatigue: channel '" + ch + "' is not an output of the run");
    for (std::size_t i = 0; i < ir.size(); ++i) x[i] = out.rows[ir.first + i][c];
    const std::vector<post::Cycle> cycles = post::rainflow(x);
    for (double m : st.fatigue.m)
      r.metrics.push_back({del_metric(ch, m, clean(out.channels[c].unit)), post::damage_equivalent_load(cycles, m, n_eq)});
  }
  r.metrics.push_back({"fatigue_duration_s", duration});
}

StageResult time_domain_stage(coupling::SystemDefinition sys, const StudyDefinition& st, std::size_t design, const std::string& keep_out) {
  StageResult r;
  if (const double t_end = design_t_end(st, design); std::isfinite(t_end)) sys.sim.t_end_s = t_end;  // the DLC's, else the stage's
  // In one regular wave each channel's first harmonic is fitted too (the regular-wave RAO of the
  // ITTC seakeeping procedure): Wave1Elev is added as the phase reference.
  const bool regular = sys.waves.size() == 1 && sys.waves[0].kind == hydro::WaveKind::regular;
  if (!st.td_channels.empty()) {
    sys.out.channels = {"Time"};
    if (regular) sys.out.channels.push_back("Wave1Elev");
    for (const auto& c : st.td_channels)
      if (c != "Time" && !(regular && c == "Wave1Elev")) sys.out.channels.push_back(c);
  }
  sys.sim.threads = 1;  // the sweep's threads run designs; one design, one thread
  analysis::Simulation sim(sys);
  MemorySink out;
  sim.run(out);
  if (!keep_out.empty()) {  // the run's .out, for `fowtsim stats --exceedance`, psd, plots
    io::OpenFastOutWriter w(keep_out, {"These predictions were generated by fowtsim " + std::string(FOWT_VERSION) + ".",
                                       "Sweep " + st.path + ", design " + fs::path(keep_out).stem().string()});
    w.begin(out.channels);
    for (const auto& row : out.rows) w.row(row);
    w.close();
  }
  const std::size_t n = out.rows.size();
  std::vector<double> t(n), x(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = out.rows[i][0];
  post::TimeWindow w;
  w.t_start_s = st.td_start_s;
  post::Harmonic wave;
  const double omega = regular ? 2.0 * kPi / sys.waves[0].period_s : 0.0;
  if (regular)
    for (std::size_t c = 1; c < out.channels.size(); ++c)
      if (out.channels[c].name == "Wave1Elev") {
        for (std::size_t i = 0; i < n; ++i) x[i] = out.rows[i][c];
        wave = post::first_harmonic(t, x, omega, w);
      }
  for (std::size_t c = 1; c < out.channels.size(); ++c) {
    for (std::size_t i = 0; i < n; ++i) x[i] = out.rows[i][c];
    const std::string name = out.channels[c].name, unit = clean(out.channels[c].unit);
    const post::ChannelStats s = post::statistics(t, x, w);
    r.metrics.push_back({name + "_mean_" + unit, s.mean});
    r.metrics.push_back({name + "_std_" + unit, s.std});
    r.metrics.push_back({name + "_min_" + unit, s.min});
    r.metrics.push_back({name + "_max_" + unit, s.max});
    // Spectral peak (Welch, 8 segments): the frequency carrying the most energy.
    double peak = NAN;
    const post::IndexRange ir = post::window_indices(t, w);
    if (ir.size() >= 72) {
      const std::vector<double> seg(x.begin() + static_cast<long>(ir.first), x.begin() + static_cast<long>(ir.last));
      const post::Spectrum sp = post::welch_psd(seg, post::sample_interval(std::vector<double>(t.begin() + static_cast<long>(ir.first), t.begin() + static_cast<long>(ir.last))));
      double best = -1.0;
      for (std::size_t k = 1; k < sp.density.size(); ++k)
        if (sp.density[k] > best) {
          best = sp.density[k];
          peak = sp.frequency_Hz[k];
        }
    }
    r.metrics.push_back({name + "_peak_Hz", peak});
    if (!regular) {
      // Short-term extreme: the most probable maximum over 3 h about the mean, sigma sqrt(2 ln N),
      // N = 3 h / Tz (Rayleigh peaks; post/peaks.hpp).
      const double tz = post::zero_upcrossing_period(t, x, w);
      r.metrics.push_back({name + "_tz_s", tz});
      r.metrics.push_back({name + "_mpm3h_" + unit,
                           std::isfinite(tz) && tz > 0.0 && 10800.0 / tz > 1.0 ? s.mean + post::most_probable_maximum(s.std, tz, 10800.0) : NAN});
    }
    if (regular) {
      const post::Harmonic h = post::first_harmonic(t, x, omega, w);
      double ph = (h.phase_rad - wave.phase_rad) / kDegToRad;  // lead over the wave at the origin
      ph -= 360.0 * std::round(ph / 360.0);
      r.metrics.push_back({name + "_h1_" + unit, h.amplitude});
      r.metrics.push_back({name + "_h1_phase_deg", ph});
      if (name != "Wave1Elev" && wave.amplitude > 0.0) r.metrics.push_back({name + "_rao_" + unit + "/m", h.amplitude / wave.amplitude});
    }
  }
  if (regular) r.metrics.push_back({"fitted_periods", wave.periods});
  if (st.fatigue.enabled) fatigue_metrics(t, out, st, r);
  return r;
}

/// A stage's result file: "# key HASH", "status,<names>", "<status>,<values>".
void write_result(const fs::path& p, const std::string& key, const StageResult& r) {
  const fs::path tmp = p.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f = io::open_output(tmp.string(), "sweep");
    f << "# key " << key << "\nstatus";
    for (const auto& m : r.metrics) f << ',' << m.first;
    f << '\n' << clean(r.status);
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

struct SweepArgs {
  std::string study_path;
  std::string out_override;  ///< -o: instead of the study's `output:`
  int threads = 0;           ///< --threads per process; 0: the study's `threads:`, else OpenMP's default
  bool plot = false, hdf5 = false, list = false;
  int task = -1, tasks = -1;  ///< --task K --tasks N: a job-array task's share
  bool merge = false;         ///< --merge: the summary from the designs' files, running none
  bool isolate = false;       ///< --isolate: each design stage in a child process
  double max_wall = 0.0;      ///< --max-wall S per design stage (implies --isolate)
  std::string rank_dir;       ///< --rank-dir: a worker rank's own folder (MPI queue), %r the rank
  std::string schedule = "auto";  ///< --schedule auto|dynamic|static under mpirun
  std::string child;          ///< --child N,STAGE,FILE (internal): one design stage, for --isolate
};

/// What the stages of every design share.
struct SweepContext {
  const StudyDefinition& st;
  fs::path dir;             ///< OUTPUT/designs: one file per design and stage
  std::string stage_td;     ///< the time-domain settings, part of its stage key
  std::string filter_text;  ///< the filters, part of its stage key
  bool isolate = false;     ///< stages in child processes (sweep_isolate.hpp)
  double max_wall = 0.0;
  std::string study_path;   ///< for the child's command line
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
void finish_stage(const fs::path& p, const std::string& key, const StageResult& r, const std::string& what,
                  std::chrono::steady_clock::time_point t1, StageCounts& n) {
  write_result(p, key, r);
  ++n.computed;
#pragma omp critical(sweep_print)
  {
    std::printf("  %s %s (%.1f s)\n", what.c_str(), r.status.substr(0, 120).c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
    std::fflush(stdout);
  }
}

/// Design i's stage `stage` ("linear", "time_domain") computed in a child process (--isolate): its
/// result, or "failed: <why>" when the child crashed or ran past --max-wall (`transient`: such a
/// failure is recorded but not reused, a rerun tries the stage again).
StageResult isolated_stage(const SweepContext& c, std::size_t i, const std::string& stage, bool& transient) {
  const fs::path tmp = c.dir / (design_id(i) + "_" + stage + ".csv.child" + std::to_string(::getpid()));
  const std::string why = run_child({self_executable(), "sweep", c.study_path, "-o", c.dir.parent_path().string(), "--child",
                                     std::to_string(i + 1) + "," + stage + "," + tmp.string()},
                                    c.max_wall);
  StageResult r;
  if (why.empty() && read_result(tmp, "child", r)) {
    transient = false;
  } else {
    r = StageResult{};
    r.status = "failed: " + (why.empty() ? std::string("the child process wrote no result") : why) +
               " (the stage ran in a child process: --isolate)";
    transient = true;
  }
  std::error_code ec;
  fs::remove(tmp, ec);
  return r;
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
    bool transient = false;
    try {
      if (!d.error.empty()) throw InputError(d.error);
      lin = c.isolate ? isolated_stage(c, d.index, "linear", transient) : linear_stage(d.system());
    } catch (const Error& e) {
      lin = StageResult{};
      lin.status = std::string("failed: ") + e.what();
    }
    finish_stage(p, transient ? "retry " + key : key, lin, id + " linear", t1, n);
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
    bool transient = false;
    if (!skip.empty()) {
      td.status = skip;
    } else {
      try {
        if (!d.error.empty()) throw InputError(d.error);
        td = c.isolate ? isolated_stage(c, d.index, "time_domain", transient)
                       : time_domain_stage(d.system(), c.st, d.index, c.st.td_keep_outputs ? (c.dir / (id + ".out")).string() : std::string());
      } catch (const Error& e) {
        td = StageResult{};
        td.status = std::string("failed: ") + e.what();
      }
    }
    finish_stage(p, transient ? "retry " + key : key, td, id + " time domain", t1, n);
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

/// Every design's stages from their files into `summary`; false while a design's file is missing
/// (the designs of other tasks or ranks are still running), their names in `missing`.
bool collect_summary(const StudyDefinition& st, const fs::path& dir, SweepSummary& summary, std::vector<std::string>& missing) {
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
      if (!f || !std::getline(f, l1) || l1.rfind("# key ", 0) != 0 || !read_result(p, l1.substr(6), all[i][s]))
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

/// OUTPUT/summary.csv, written whole then renamed; returns the count of failed design stages.
int write_summary_csv(const fs::path& sum, const std::string& study_path, const StudyDefinition& st,
                      const SweepSummary& summary) {
  const fs::path tmp = sum.parent_path() / ("summary.csv.tmp" + std::to_string(::getpid()));
  int n_failed = 0;
  {
    std::ofstream f = io::open_output(tmp.string(), "sweep");
    f << "# fowtsim sweep " << study_path << " (FNV-1a 64 " << st.text_hash << "), base " << st.base_case << "\n";
    f << "# parameters: ";
    for (std::size_t j = 0; j < st.parameters.size(); ++j) f << (j ? "," : "") << clean(st.parameters[j].name);
    f << "\n";
    f << "design,stage,status";
    for (const auto& p : st.parameters) f << ',' << clean(p.name);
    for (const auto& c : summary.metrics) f << ',' << c;
    f << '\n';
    for (std::size_t i = 0; i < summary.results.size(); ++i)
      for (std::size_t s = 0; s < summary.stages.size(); ++s) {
        const StageResult& r = summary.results[i][s];
        if (r.status.rfind("failed", 0) == 0) ++n_failed;
        f << i + 1 << ',' << summary.stages[s] << ',' << clean(r.status);
        for (const auto& v : st.design_values[i]) f << ',' << clean(v);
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

/// `--list`: the designs and their overrides, without running them.
void list_designs(const StudyDefinition& st) {
  std::printf("design");
  for (const auto& p : st.parameters) std::printf(",%s", clean(p.name).c_str());
  std::printf(",overrides\n");
  for (std::size_t i = 0; i < st.design_values.size(); ++i) {
    std::printf("%zu", i + 1);
    for (const auto& v : st.design_values[i]) std::printf(",%s", clean(v).c_str());
    std::string o;
    for (const auto& x : design_overrides(st, i)) o += (o.empty() ? "" : " ") + x;
    std::printf(",\"%s\"\n", o.c_str());
  }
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

/// Design i's stage files present in `dir`: what a worker rank sends back, what rank 0 sends along.
DesignFiles design_files(const StudyDefinition& st, const fs::path& dir, std::size_t i) {
  DesignFiles f;
  for (const std::string& s : study_stages(st)) {
    const std::string name = design_id(i) + "_" + s + ".csv";
    if (fs::exists(dir / name)) f.push_back({name, file_bytes(dir / name)});
  }
  return f;
}

/// `files` into `dir` (whole, by rename), except those whose bytes are there already.
void put_design_files(const fs::path& dir, const DesignFiles& files) {
  for (const auto& [name, bytes] : files) {
    if (name.find('/') != std::string::npos || name.empty()) throw OutputError("sweep: a design file name '" + name + "' from another rank");
    const fs::path p = dir / name;
    if (fs::exists(p) && file_bytes(p) == bytes) continue;
    const fs::path tmp = p.string() + ".tmp" + std::to_string(::getpid());
    {
      std::ofstream f = io::open_output(tmp.string(), "sweep");
      f << bytes;
      io::close_output(f, p.string());
    }
    std::error_code ec;
    fs::rename(tmp, p, ec);
    if (ec) throw OutputError("cannot write " + p.string() + ": " + ec.message());
  }
}

/// `--child N,STAGE,FILE` (--isolate's child): design N's stage computed in this process, its
/// result written to FILE with the key "child"; the parent writes the design's file.
int run_child_stage(const SweepArgs& a, const StudyDefinition& st, const fs::path& out) {
  std::stringstream ss(a.child);
  std::string n, stage, file;
  std::getline(ss, n, ',');
  std::getline(ss, stage, ',');
  std::getline(ss, file);
  const long i = std::strtol(n.c_str(), nullptr, 10) - 1;
  if (i < 0 || static_cast<std::size_t>(i) >= st.design_values.size() || (stage != "linear" && stage != "time_domain") || file.empty())
    throw InputError("sweep: --child '" + a.child + "': expected DESIGN,linear|time_domain,FILE");
  DesignCase d = load_design(st, static_cast<std::size_t>(i));
  StageResult r;
  try {
    if (!d.error.empty()) throw InputError(d.error);
    const std::string keep = st.td_keep_outputs ? (out / "designs" / (design_id(static_cast<std::size_t>(i)) + ".out")).string() : "";
    r = stage == "linear" ? linear_stage(d.system()) : time_domain_stage(d.system(), st, d.index, keep);
  } catch (const Error& e) {
    r = StageResult{};
    r.status = std::string("failed: ") + e.what();
  }
  write_result(file, "child", r);
  return 0;
}

/// The summary (CSV, HDF5) and, with load cases, fatigue.csv and extremes.csv, from the designs'
/// files; plots with --plot.
int write_outputs(const SweepArgs& a, const StudyDefinition& st, const fs::path& out, bool hdf5, const SweepSummary& summary) {
  const fs::path sum = out / "summary.csv";
  const int n_failed = write_summary_csv(sum, a.study_path, st, summary);
  std::printf("-> %s (%zu designs x %zu stage(s))\n", sum.string().c_str(), st.design_values.size(), summary.stages.size());
  if (hdf5) {  // the same table, typed columns (docs/sweep.md)
    const fs::path h5 = out / "summary.h5";
    write_summary_hdf5(h5.string(), st, summary);
    std::printf("-> %s\n", h5.string().c_str());
  }
  if (st.has_load_cases) {  // fatigue.csv and extremes.csv, from the summary's rows alone
    for (const std::string& f : write_load_case_report(out, st, summary)) std::printf("-> %s\n", f.c_str());
  }
  if (n_failed > 0) std::fprintf(stderr, "fowtsim sweep: warning: %d design stage(s) failed (their rows say why)\n", n_failed);
  if (a.plot && st.has_load_cases && fs::exists(out / "fatigue.csv")) {  // DEL against wind speed
    const std::string png = (out / "fatigue.png").string();
    run_plot_script("sweep", {"fatigue", "--out", png, (out / "fatigue.csv").string()}, {out / "fatigue.csv"});
    std::printf("-> %s\n", png.c_str());
  }
  if (a.plot && st.parameters.size() <= 2 && !st.has_load_cases) {
    const std::string png = (out / "summary.png").string();
    run_plot_script("sweep", {"sweep", "--out", png, sum.string()}, {sum});
    std::printf("-> %s\n", png.c_str());
  }
  return 0;
}

DesignOutcome outcome_of(const SweepContext& c, std::size_t i) {
  const auto t0 = std::chrono::steady_clock::now();
  const StageCounts n = run_design(c, i);
  DesignOutcome o;
  o.computed = n.computed;
  o.reused = n.reused;
  o.failed = n.failed;
  o.busy_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

/// Under mpirun, built with MPI: rank 0's work queue (apps/sweep_queue.hpp). Rank 0 writes OUTPUT;
/// a worker keeps its files (and .out files) in its own folder (--rank-dir, else OUTPUT on its
/// node) and sends every design's files to rank 0.
int run_sweep_mpi(const SweepArgs& a, const StudyDefinition& st, const fs::path& out, const SweepContext& c0, bool hdf5,
                  int threads) {
  MpiSession mpi;
  fs::path mine = out;
  if (mpi.rank() > 0 && !a.rank_dir.empty()) {
    std::string d = a.rank_dir;
    for (std::size_t p; (p = d.find("%r")) != std::string::npos;) d.replace(p, 2, std::to_string(mpi.rank()));
    mine = d;
  }
  // Set-up on every rank; if one fails, all stop (rank 0's message is the one printed).
  std::unique_ptr<SweepLock> lock;
  std::exception_ptr setup;
  try {
    io::require_output_dir(mine.string(), "sweep");
    io::require_output_dir((mine / "designs").string(), "sweep");
    if (mpi.rank() == 0) lock = std::make_unique<SweepLock>(out, "");
  } catch (...) {
    setup = std::current_exception();
  }
  if (!mpi.agree(!setup)) {
    if (setup) std::rethrow_exception(setup);
    return 2;  // another rank's set-up failed: it says why
  }
  SweepContext cr = c0;
  cr.dir = mine / "designs";
  const std::size_t nd = st.design_values.size();
  std::vector<std::size_t> all(nd);
  for (std::size_t i = 0; i < nd; ++i) all[i] = i;
  const std::vector<std::size_t> order = cost_order(st, all);
  if (mpi.rank() == 0) {
    std::printf("fowtsim sweep: %s: %zu designs (%s%s), MPI work queue on rank 0 of %d, %d thread(s) a rank\n", a.study_path.c_str(), nd,
                st.linear ? "linear" : "", st.time_domain ? (st.linear ? " + time domain" : "time domain") : "", mpi.size(), threads);
    std::fflush(stdout);
  }
  QueueHooks h;
  h.run_local = [&](std::size_t i) { return outcome_of(c0, i); };
  h.cached = [&](std::size_t i) { return design_files(st, c0.dir, i); };
  h.store = [&](std::size_t i, const DesignOutcome& o) {
    (void)i;
    put_design_files(c0.dir, o.files);
  };
  h.run_remote = [&](std::size_t i, const DesignFiles& have) {
    put_design_files(cr.dir, have);  // rank 0's files of it: reused when their keys match
    DesignOutcome o = outcome_of(cr, i);
    o.files = design_files(st, cr.dir, i);
    return o;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const QueueTotals t = run_work_queue(mpi, order, threads, h);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (mpi.rank() != 0) {
    std::printf("rank %d: %d stage(s) computed, %d reused, in %.2f s wall; its results went to rank 0\n", mpi.rank(), t.computed,
                t.reused, wall);
    return 0;
  }
  double busy = 0.0;
  std::string per;
  for (int r = 0; r < mpi.size(); ++r) {
    busy += t.busy_s[static_cast<std::size_t>(r)];
    char b[96];
    std::snprintf(b, sizeof b, "%s rank %d %d design(s) %.2f s", r ? "," : "", r, t.designs[static_cast<std::size_t>(r)],
                  t.busy_s[static_cast<std::size_t>(r)]);
    per += b;
  }
  std::printf("all ranks: %d stage(s) computed, %d reused, in %.2f s wall; busy:%s; efficiency %.1f %%\n", t.computed, t.reused, wall,
              per.c_str(), wall > 0.0 ? 100.0 * busy / (wall * mpi.size() * threads) : 100.0);
  if (!t.error.empty()) throw OutputError(t.error);
  SweepSummary summary;
  std::vector<std::string> missing;
  if (!collect_summary(st, c0.dir, summary, missing))
    throw Error("sweep: after the MPI queue, " + std::to_string(missing.size()) + " design file(s) missing, e.g. " + missing[0]);
  return write_outputs(a, st, out, hdf5, summary);
}

int run_sweep(const SweepArgs& a) {
  const StudyDefinition st = read_study(a.study_path);  // `output: {hdf5: true}` checks that HDF5 is built in
  if (a.list) {
    list_designs(st);
    return 0;
  }
  const bool hdf5 = a.hdf5 || st.hdf5;
  const fs::path out = a.out_override.empty() ? fs::path(st.output_dir) : fs::path(a.out_override);
  SweepContext c{st, out / "designs",
                 "td t_end=" + num(st.td_t_end_s) + " start=" + num(st.td_start_s) + " ch=" +
                     [&] { std::string s; for (const auto& ch : st.td_channels) s += ch + ";"; return s; }() +
                     fatigue_key(st),
                 [&] { std::string s; for (const auto& f : st.filters) s += f.text + ";"; return s; }(),
                 a.isolate || a.max_wall > 0.0, a.max_wall, a.study_path};
  if (!a.child.empty()) return run_child_stage(a, st, out);
  if (a.schedule != "auto" && a.schedule != "dynamic" && a.schedule != "static")
    throw InputError("sweep: --schedule '" + a.schedule + "': expected auto, dynamic or static");
  const std::size_t nd = st.design_values.size();
  const bool array = a.tasks >= 0 || a.task >= 0 || std::getenv("SLURM_ARRAY_TASK_ID");
  const bool dynamic = !array && !a.merge && a.schedule != "static" && launcher_size() > 1 && mpi_built() && mpi_launched();
  if (a.schedule == "dynamic" && !dynamic)
    throw InputError(std::string("sweep: --schedule dynamic: ") +
                     (!mpi_built() ? "this fowtsim was built without MPI (install an MPI, e.g. libopenmpi-dev, and rebuild: FOWT_MPI)"
                                   : array || a.merge ? "not with --task/--tasks, a Slurm array or --merge"
                                                      : "start it with mpirun -n N (N >= 2)"));
  if (array && !a.merge && launcher_size() > 1)
    throw InputError("sweep: a job-array task (--task/--tasks or SLURM_ARRAY_TASK_ID) started as " + std::to_string(launcher_size()) +
                     " MPI ranks would run its share once per rank: start one process per array task (threads: --threads), "
                     "or the MPI queue without an array");
  const int used_threads = use_threads(a.threads, st);
  if (dynamic) return run_sweep_mpi(a, st, out, c, hdf5, used_threads);
  io::require_output_dir(out.string(), "sweep");
  io::require_output_dir(c.dir.string(), "sweep");
  if (a.merge) {  // the summary of a study whose tasks have all run
    const SweepLock lock(out, "");
    SweepSummary summary;
    std::vector<std::string> missing;
    if (!collect_summary(st, c.dir, summary, missing))
      throw InputError("sweep --merge: " + std::to_string(missing.size()) + " design stage file(s) missing in " + c.dir.string() +
                       " (" + missing[0] + (missing.size() > 1 ? ", ..." : "") +
                       "): the tasks that own them have not finished; run them again (a task resumes) and merge then");
    return write_outputs(a, st, out, hdf5, summary);
  }
  const SweepShare share = sweep_share(nd, a.task, a.tasks, true);
  const std::string lock_name = share.kind == SweepShare::Kind::all ? ""
                                : (share.kind == SweepShare::Kind::task ? "task-" : "rank-") + std::to_string(share.index) + "-of-" +
                                      std::to_string(share.count);
  const SweepLock lock(out, lock_name);
  std::printf("fowtsim sweep: %s: %zu designs (%s%s), %s: %zu of them, %d thread(s)%s\n", a.study_path.c_str(), nd,
              st.linear ? "linear" : "", st.time_domain ? (st.linear ? " + time domain" : "time domain") : "", share.label().c_str(),
              share.designs.size(), used_threads,
              c.isolate ? ", each stage in a child process" : "");
  std::fflush(stdout);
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
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string who = share.kind == SweepShare::Kind::task ? share.label() : "rank " + std::to_string(share.index);
  std::printf("%s: %d stage(s) computed, %d reused, in %.2f s wall\n", who.c_str(), computed, reused, wall);
  SweepSummary summary;
  std::vector<std::string> missing;
  if (!collect_summary(st, c.dir, summary, missing)) {
    std::printf("designs of other %s are still running (%zu stage file(s) missing): the last to finish writes the summary, "
                "or `fowtsim sweep %s -o %s --merge` once all have run\n",
                share.kind == SweepShare::Kind::task ? "tasks" : "ranks", missing.size(), a.study_path.c_str(), out.string().c_str());
    return 0;
  }
  return write_outputs(a, st, out, hdf5, summary);
}

}  // namespace

Action add_sweep(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand(
      "sweep", "design study: linear screening and time-domain stages over designs, in parallel, resumable (docs/sweep.md)");
  auto a = std::make_shared<SweepArgs>();
  add_input_file(*cmd, a->study_path, "STUDY.yaml", "the study file: base case, parameters, stages (docs/sweep.md)");
  cmd->add_option("-o,--output", a->out_override,
                  "output folder for summary.csv and designs/ (a file per design and stage), created if missing; "
                  "instead of the study's `output:` (default: <study>_sweep in the current folder)")
      ->type_name("DIR");
  add_threads(*cmd, a->threads,
              "designs run at once in this process, one thread each (default: the study's `threads:`, else "
              "every core or OMP_NUM_THREADS); processes started by mpirun share the designs by rank");
  add_plot(*cmd, a->plot, "the summary into OUTPUT/summary.png (studies of one or two parameters)");
  cmd->add_flag("--list", a->list, "print the designs (their columns and --set overrides) as CSV and stop, running none");
  cmd->add_flag("--hdf5", a->hdf5, "also OUTPUT/summary.h5, the same table for h5py/pandas (docs/sweep.md)");
  cmd->add_option("--task", a->task,
                  "run only the designs of task K of --tasks N (design i, counted from 0, is task i mod N's), as a job-array task "
                  "does; without it, SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT when set. The last task "
                  "to finish writes the summary (docs/sweep.md, \"Clusters\")")
      ->type_name("K");
  cmd->add_option("--tasks", a->tasks, "the number of tasks the designs are split into (with --task)")->type_name("N");
  cmd->add_flag("--merge", a->merge,
                "write the summary (and fatigue.csv, extremes.csv) from the designs' files in OUTPUT, running none; an error "
                "naming the missing files while some task has not finished");
  cmd->add_flag("--isolate", a->isolate,
                "run each design stage in a child process: a crash (a DISCON library's) fails that design, not the study");
  add_number(*cmd, "--max-wall", a->max_wall, "S",
             "stop a design stage after S seconds of wall time, marking it failed (timeout); implies --isolate");
  cmd->add_option("--rank-dir", a->rank_dir,
                  "under mpirun with the MPI work queue: the folder where a worker rank (1, 2, ...) keeps its own design files "
                  "and .out files, %r standing for the rank (default: OUTPUT, on the worker's node); rank 0 writes OUTPUT")
      ->type_name("DIR");
  cmd->add_option("--schedule", a->schedule,
                  "under mpirun: dynamic (rank 0's work queue, largest expected cost first; needs a fowtsim built with MPI), "
                  "static (design i to rank i mod size, every rank writing OUTPUT), auto (dynamic when built with MPI)")
      ->type_name("auto|dynamic|static");
  cmd->add_option("--child", a->child, "")->group("");  // --isolate's child: DESIGN,STAGE,FILE
  return [a] {
    if (a->max_wall < 0.0 || !std::isfinite(a->max_wall)) throw InputError("sweep: --max-wall must be a number of seconds > 0");
    if (a->hdf5 && !io::hdf5_available())
      throw InputError("sweep: --hdf5: this fowtsim was built without HDF5 (install libhdf5-dev, re-run cmake and rebuild)");
    return run_sweep(*a);
  };
}

}  // namespace fowt::apps
