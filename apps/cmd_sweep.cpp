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

StageResult time_domain_stage(coupling::SystemDefinition sys, const StudyDefinition& st, const std::string& keep_out) {
  StageResult r;
  if (st.td_t_end_s > 0.0) sys.sim.t_end_s = st.td_t_end_s;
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

int env_int(const char* a, const char* b, int fallback) {
  for (const char* k : {a, b})
    if (const char* v = std::getenv(k)) return std::atoi(v);
  return fallback;
}

struct SweepArgs {
  std::string study_path;
  std::string out_override;  ///< -o: instead of the study's `output:`
  int threads = 0;           ///< --threads per process; 0: the study's `threads:`, else OpenMP's default
  bool plot = false, hdf5 = false, list = false;
};

/// What the stages of every design share.
struct SweepContext {
  const StudyDefinition& st;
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
    finish_stage(p, key, lin, id + " linear", t1, n);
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
    finish_stage(p, key, td, id + " time domain", t1, n);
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
bool collect_summary(const StudyDefinition& st, const fs::path& dir, int rank, SweepSummary& summary) {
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
        std::printf("designs of other ranks are still running: rank %d leaves the summary to the last one\n", rank);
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

int run_sweep(const SweepArgs& a) {
  const StudyDefinition st = read_study(a.study_path);  // `output: {hdf5: true}` checks that HDF5 is built in
  if (a.list) {
    list_designs(st);
    return 0;
  }
  const bool hdf5 = a.hdf5 || st.hdf5;
  const fs::path out = a.out_override.empty() ? fs::path(st.output_dir) : fs::path(a.out_override);
  const SweepContext c{st, out / "designs",
                       "td t_end=" + num(st.td_t_end_s) + " start=" + num(st.td_start_s) + " ch=" +
                           [&] { std::string s; for (const auto& ch : st.td_channels) s += ch + ";"; return s; }() +
                           fatigue_key(st),
                       [&] { std::string s; for (const auto& f : st.filters) s += f.text + ";"; return s; }()};
  io::require_output_dir(out.string(), "sweep");
  io::require_output_dir(c.dir.string(), "sweep");
  const std::size_t nd = st.design_values.size();
  // Ranks work on their own files; the last to finish writes the summary.
  const RankShare share = rank_share(nd);
  const int used_threads = use_threads(a.threads, st);
  std::printf("fowtsim sweep: %s: %zu designs (%s%s), rank %d of %d: %zu of them, %d thread(s)\n", a.study_path.c_str(),
              nd, st.linear ? "linear" : "", st.time_domain ? (st.linear ? " + time domain" : "time domain") : "",
              share.rank, share.size, share.designs.size(), used_threads);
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
  std::printf("rank %d: %d stage(s) computed, %d reused, in %.2f s wall\n", share.rank, computed, reused, wall);
  SweepSummary summary;
  if (!collect_summary(st, c.dir, share.rank, summary)) return 0;
  const fs::path sum = out / "summary.csv";
  const int n_failed = write_summary_csv(sum, a.study_path, st, summary);
  std::printf("-> %s (%zu designs x %zu stage(s))\n", sum.string().c_str(), nd, summary.stages.size());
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
  return [a] {
    if (a->hdf5 && !io::hdf5_available())
      throw InputError("sweep: --hdf5: this fowtsim was built without HDF5 (install libhdf5-dev, re-run cmake and rebuild)");
    return run_sweep(*a);
  };
}

}  // namespace fowt::apps
