// A design's stages in a study (apps/sweep_stages.hpp), moved from apps/cmd_sweep.cpp.
#include "apps/sweep_stages.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/linear_screening.hpp"
#include "analysis/simulation.hpp"
#include "apps/sweep_run.hpp"
#include "core/error.hpp"
#include "io/openfast_out.hpp"
#include "post/fatigue.hpp"
#include "post/harmonic.hpp"
#include "post/peaks.hpp"
#include "post/rainflow.hpp"
#include "post/statistics.hpp"
#include "post/welch.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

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
      r.metrics.push_back({del_metric(ch, m, clean_csv(out.channels[c].unit)), post::damage_equivalent_load(cycles, m, n_eq)});
  }
  r.metrics.push_back({"fatigue_duration_s", duration});
}

}  // namespace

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

StageResult time_domain_stage(coupling::SystemDefinition sys, const StudyDefinition& st, std::size_t design,
                              const std::string& keep_out) {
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
    const std::string name = out.channels[c].name, unit = clean_csv(out.channels[c].unit);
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

}  // namespace fowt::apps
