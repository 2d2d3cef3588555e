#include "analysis/linear_screening.hpp"

#include <cmath>
#include <utility>

#include "core/rotation.hpp"
#include "analysis/calm_equilibrium.hpp"
#include "analysis/linear_modes.hpp"

namespace fowt::analysis {

LinearSetup linear_setup(SystemDefinition sys) {
  CalmEquilibrium e = calm_equilibrium(std::move(sys));
  LinearSetup s;
  s.sim = std::move(e.sim);
  s.state = e.state;
  s.model = linearise_system(s.sim->platform(), s.state.q, s.state.v);
  return s;
}

LinearScreening screen_linear(const SystemDefinition& sys) {
  const std::vector<hydro::WaveSystem> sea = sys.linear.sea.empty() ? sys.waves : sys.linear.sea;
  LinearSetup s = linear_setup(sys);
  LinearScreening r;
  r.period_s.fill(NAN);
  r.damping_ratio.fill(NAN);
  r.rao_peak.fill(NAN);
  r.rao_peak_period_s.fill(NAN);
  r.significant.fill(NAN);
  const RigidMotion eq = FloatingPlatform::unpack(s.state.q, s.state.v);
  r.equilibrium << eq.position_m, kRadToDeg * euler_from_rotation(eq.orientation);
  FrequencyResponse fr(s.sim->platform(), s.model);
  DragLinearisationOptions dopt;
  dopt.max_iterations = sys.linear.drag_iterations;
  dopt.tolerance = sys.linear.drag_tolerance;
  dopt.n_frequencies = 80;  // a screening grid (`fowtsim linear`: 200); the sea's band
  fr.linearise_drag(sea, dopt);
  const LinearModel& lm = s.model;
  // The first (lowest) mode dominated by each platform DOF.
  for (const LinearMode& m : linear_modes(s.sim->platform(), lm))
    for (int d = 0; d < 6; ++d)
      if (lm.platform_index(d) == m.dominant && std::isnan(r.period_s[static_cast<std::size_t>(d)])) {
        r.period_s[static_cast<std::size_t>(d)] = m.natural_period_s();
        r.damping_ratio[static_cast<std::size_t>(d)] = m.damping_ratio;
      }
  for (double h : sys.linear.headings_rad)
    for (double om : sys.linear.omega_rads) {
      const VecXc X = fr.response(om, h);
      for (int d = 0; d < 6; ++d) {
        const int j = lm.platform_index(d);
        if (j < 0) continue;
        const double a = std::abs(X(j)) * (d >= 3 ? kRadToDeg : 1.0);
        auto& peak = r.rao_peak[static_cast<std::size_t>(d)];
        if (std::isnan(peak) || a > peak) {
          peak = a;
          r.rao_peak_period_s[static_cast<std::size_t>(d)] = 2.0 * kPi / om;
        }
      }
    }
  r.wave_rao.fill(NAN);
  r.wave_rao_phase_deg.fill(NAN);
  if (sea.size() == 1 && sea[0].kind == hydro::WaveKind::regular && sea[0].period_s > 0.0) {
    r.wave_period_s = sea[0].period_s;
    r.wave_heading_deg = kRadToDeg * sea[0].direction_rad;
    const VecXc X = fr.response(2.0 * kPi / sea[0].period_s, sea[0].direction_rad);
    for (int d = 0; d < 6; ++d) {
      const int j = lm.platform_index(d);
      if (j < 0) continue;
      r.wave_rao[static_cast<std::size_t>(d)] = std::abs(X(j)) * (d >= 3 ? kRadToDeg : 1.0);
      r.wave_rao_phase_deg[static_cast<std::size_t>(d)] = kRadToDeg * std::arg(X(j));
    }
  }
  bool spectral = false;
  for (const auto& ws : sea) spectral |= ws.kind != hydro::WaveKind::regular && ws.kind != hydro::WaveKind::still;
  if (spectral) {
    // A screening grid (`fowtsim linear`: 500 points to 4 rad/s): 0.02 to 2.5 rad/s in 0.02 rad/s.
    std::vector<double> ws;
    for (int i = 1; i <= 125; ++i) ws.push_back(0.02 * i);
    const std::vector<VecX> S = fr.response_spectra(sea, ws);
    VecX m0 = VecX::Zero(lm.n());
    for (std::size_t i = 1; i < ws.size(); ++i) m0 += 0.5 * (S[i] + S[i - 1]) * (ws[i] - ws[i - 1]);
    for (int d = 0; d < 6; ++d) {
      const int j = lm.platform_index(d);
      if (j >= 0) r.significant[static_cast<std::size_t>(d)] = 2.0 * std::sqrt(std::max(0.0, m0(j))) * (d >= 3 ? kRadToDeg : 1.0);
    }
  }
  return r;
}

}  // namespace fowt::analysis
