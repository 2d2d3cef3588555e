// The linear model (coupling/linear_model, frequency_response, linear_modes) on a truncated
// vertical cylinder free in heave only, against the closed-form single-DOF solution of linear
// (Airy) wave theory with Morison end loads; and the same cylinder in the time domain.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "analysis/frequency_response.hpp"
#include "coupling/assembly.hpp"
#include "analysis/linear_model.hpp"
#include "analysis/linear_modes.hpp"
#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "support/capture_sink.hpp"

using namespace fowt;

namespace {

constexpr double kRho = 1025.0, kG = 9.80665, kDepth = 200.0;
constexpr double kD = 10.0, kDraft = 20.0;
const double kMass = kRho * M_PI * kD * kD / 4.0 * kDraft;  // floats at its 20 m draft
const double kArea = M_PI * kD * kD / 4.0;
const double kAddedMass = 1.0 * kRho * (2.0 / 3.0) * M_PI * std::pow(kD / 2.0, 3);  // ca_axial 1 (HydroDyn AxCa volume)

std::string cylinder_case(const std::string& waves, double cd_axial) {
  return "fowtsim: 1\n"
         "environment: {water_depth: 200, water_density: 1025, gravity: 9.80665" + waves + "}\n"
         "platform:\n"
         "  masses: [{name: body, mass: " + std::to_string(kMass) + ", cog: [0, 0, -15], inertia: [1e9, 1e9, 1e9]}]\n"
         "  hull:\n"
         "    members:\n"
         "      - {name: col, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 10, cd: 0.0, ca: 0.0,\n"
         "         axial_a: {ca: 1.0, cd: " + std::to_string(cd_axial) + "}}\n"
         "simulation: {dt: 0.05, t_end: 400, dofs: [heave], ramp: {type: half_cosine, duration: 60}}\n";
}

/// Airy dispersion w^2 = g k tanh(k h) solved by Newton from the deep-water k (independent of hydro/).
double wavenumber_airy(double w) {
  double k = w * w / kG;
  for (int i = 0; i < 50; ++i) {
    const double f = kG * k * std::tanh(k * kDepth) - w * w;
    const double df = kG * std::tanh(k * kDepth) + kG * k * kDepth / std::pow(std::cosh(k * kDepth), 2);
    k -= f / df;
  }
  return k;
}

/// Closed-form heave RAO: F = (rho g A Z_p - m_a w^2 Z_w) a at the bottom (z = -T),
/// Z_p = cosh k(h-T)/cosh kh (dynamic pressure), Z_w = sinh k(h-T)/sinh kh (vertical
/// acceleration -w^2 a Z_w cos(wt)); X = F / (rho g A - w^2 (m + m_a)) (undamped).
double closed_form_rao(double w) {
  const double k = wavenumber_airy(w);
  const double zp = std::cosh(k * (kDepth - kDraft)) / std::cosh(k * kDepth);
  const double zw = std::sinh(k * (kDepth - kDraft)) / std::sinh(k * kDepth);
  const double F = kRho * kG * kArea * zp - kAddedMass * w * w * zw;
  return F / (kRho * kG * kArea - w * w * (kMass + kAddedMass));
}

}  // namespace

TEST(LinearModel, HeaveCylinderMatchesClosedForm) {
  const io::LoadedCase c = io::load_case_text(cylinder_case("", 0.0), "cylinder.yaml");
  coupling::SystemDefinition sys = c.system;
  sys.sim.equilibrium = true;
  analysis::Simulation sim(sys);
  const coupling::DynamicState s0 = sim.initial_state();
  analysis::LinearModel lm = analysis::linearise_system(sim.platform(), s0.q, s0.v);
  ASSERT_EQ(lm.n(), 1);
  EXPECT_NEAR(lm.M(0, 0), kMass + kAddedMass, 1e-9 * kMass);
  EXPECT_NEAR(lm.K(0, 0), kRho * kG * kArea, 1e-6 * kRho * kG * kArea);  // C33 = rho g A_wp

  const std::vector<analysis::LinearMode> modes = analysis::linear_modes(lm);
  ASSERT_EQ(modes.size(), 1u);
  const double wn = std::sqrt(kRho * kG * kArea / (kMass + kAddedMass));
  EXPECT_NEAR(modes[0].natural_frequency_hz, wn / (2 * M_PI), 1e-6 * wn);
  EXPECT_NEAR(modes[0].damping_ratio, 0.0, 1e-9);

  analysis::FrequencyResponse fr(sim.platform(), lm);
  for (double T : {60.0, 20.0, 12.0, 8.0, 6.0, 4.0}) {
    const double w = 2 * M_PI / T;
    const std::complex<double> X = fr.response(w, 0.0)(0);
    const double ref = closed_form_rao(w);
    EXPECT_NEAR(std::abs(X), std::abs(ref), 2e-4 * std::abs(ref) + 1e-6) << "T " << T;
    // In phase with the elevation below resonance, in opposition above (undamped).
    EXPECT_NEAR(std::cos(std::arg(X)), ref > 0 ? 1.0 : -1.0, 1e-6) << "T " << T;
  }
}

// Heave-plate drag, linearised in a regular wave (harmonic, energy-equivalent 8/(3 pi) form): at
// resonance the response is X = F / (w B) with B = 8/(3 pi) c |u_r|, u_r = (u_w - i w X) the
// relative velocity at the plate, solved here by a scalar fixed point independent of the code.
TEST(LinearModel, RegularWaveDragLinearisationAtResonance) {
  const double cd = 5.0;
  const double wn = std::sqrt(kRho * kG * kArea / (kMass + kAddedMass));
  const double Tn = 2 * M_PI / wn;
  const std::string waves = ", waves: [{type: regular, height: 2.0, period: " + std::to_string(Tn) + "}]";
  const io::LoadedCase c = io::load_case_text(cylinder_case(waves, cd), "cylinder.yaml");
  coupling::SystemDefinition sys = c.system;
  sys.sim.equilibrium = true;
  const auto sea = sys.waves;
  analysis::Simulation sim(sys);
  const coupling::DynamicState s0 = sim.initial_state();
  analysis::LinearModel lm = analysis::linearise_system(sim.platform(), s0.q, s0.v);
  analysis::FrequencyResponse fr(sim.platform(), lm);
  const auto res = fr.linearise_drag(sea, {200, 1e-10, 0.5, 200});
  EXPECT_TRUE(res.converged);
  const std::complex<double> X = fr.response(wn, 0.0)(0);

  // Independent scalar model: excitation F0 (closed form, real); at the plate the vertical fluid
  // velocity is -w a Z_w sin(wt) (eta = a cos wt), phasor i w a Z_w.
  const double k = wavenumber_airy(wn);
  const double zp = std::cosh(k * (kDepth - kDraft)) / std::cosh(k * kDepth);
  const double zw = std::sinh(k * (kDepth - kDraft)) / std::sinh(k * kDepth);
  const double a = 1.0;  // per unit amplitude; the drag sees the 1 m amplitude wave
  const double c_plate = 0.5 * kRho * cd * kArea;
  const std::complex<double> I(0.0, 1.0);
  const std::complex<double> F0 = kRho * kG * kArea * zp - kAddedMass * wn * wn * zw;
  const std::complex<double> uw = I * wn * zw;  // vertical fluid velocity per unit amplitude
  const std::complex<double> H0 = kRho * kG * kArea - wn * wn * (kMass + kAddedMass);  // ~0 at resonance
  // B solves B = 8/(3 pi) c |u_w - i w X(B)| a, X(B) = (F0 + B u_w) / (H0 + i w B): bisection.
  auto X_of = [&](double b) { return (F0 + b * uw) / (H0 + I * wn * b); };
  auto g = [&](double b) { return 8.0 / (3.0 * M_PI) * c_plate * std::abs(uw - I * wn * X_of(b)) * a - b; };
  double lo = 1.0, hi = 1e10;
  ASSERT_GT(g(lo), 0.0);
  ASSERT_LT(g(hi), 0.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    (g(mid) > 0.0 ? lo : hi) = mid;
  }
  const double B = 0.5 * (lo + hi);
  const std::complex<double> Xr = X_of(B);
  EXPECT_NEAR(std::abs(X), std::abs(Xr), 1e-3 * std::abs(Xr));
  EXPECT_NEAR(lm.B_drag(0, 0), B, 1e-3 * B);
}

// The time domain on the same cylinder in a small regular wave: steady heave amplitude against the
// closed form (checks the hull's wave loads that the linear model takes its excitation from: the
// hydrostatic pressure on the instantaneous wetted surface plus the dynamic pressure, not twice).
TEST(LinearModel, TimeDomainCylinderHeaveMatchesClosedForm) {
  for (double T : {60.0, 20.0, 6.0}) {
    const std::string waves = ", waves: [{type: regular, height: 0.2, period: " + std::to_string(T) + "}]";
    const io::LoadedCase c = io::load_case_text(cylinder_case(waves, 0.0), "cylinder.yaml");
    coupling::SystemDefinition sys = c.system;
    sys.sim.t_end_s = 60.0 + 12.0 * T;
    sys.out.channels = {"Time", "PtfmHeave"};
    // No damping: the start transient at the natural period never decays; an exact sine start
    // is not needed: fit the wave frequency by least squares over whole periods after the ramp.
    analysis::Simulation sim(sys);
    test::CaptureSink sink;
    sim.run(sink);
    const double w = 2 * M_PI / T, wn = std::sqrt(kRho * kG * kArea / (kMass + kAddedMass));
    // Least squares on [cos wt, sin wt, cos wn t, sin wn t, 1] over the last 8 wave periods.
    Eigen::MatrixXd A(0, 5);
    Eigen::VectorXd y(0);
    std::vector<std::array<double, 6>> rows;
    for (const auto& r : sink.rows)
      if (r[0] >= sys.sim.t_end_s - 8.0 * T) rows.push_back({r[0], r[1]});
    A.resize(static_cast<int>(rows.size()), 5);
    y.resize(static_cast<int>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double t = rows[i][0];
      A.row(static_cast<int>(i)) << std::cos(w * t), std::sin(w * t), std::cos(wn * t), std::sin(wn * t), 1.0;
      y(static_cast<int>(i)) = rows[i][1];
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(y);
    const double amp = std::hypot(x(0), x(1)) / 0.1;
    const double ref = std::abs(closed_form_rao(w));
    std::printf("cylinder heave T %.0f s: time domain %.4f m/m, closed form %.4f m/m\n", T, amp, ref);
    EXPECT_NEAR(amp, ref, 0.02 * ref + 2e-3) << "T " << T;
  }
}

// The static equilibrium the linear analysis (and every run) starts from, for an asymmetric mass:
// the twin hull with its cog moved 0.1 m to port heels by phi with tan(phi) (GM_T + BM_T/2
// tan^2(phi)) = dy, the wall-sided formula (Biran, Ship Hydrostatics and Stability, 2003, sec. 6.5;
// the columns are vertical-sided through the waterline): GM_T = 2.300 m, BM_T = 14.6515 m (box
// formulas in cases/twin_hull/twin_hull_platform.yaml).
TEST(LinearModel, HeeledEquilibriumOfAnOffCentreMassMatchesTheWallSidedFormula) {
  const io::LoadedCase c = io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/free_decay_roll.yaml");
  coupling::SystemDefinition sys = c.system;
  sys.mooring = {};
  sys.sim.free_dofs = {false, false, true, true, true, false};
  ASSERT_EQ(sys.masses.size(), 1u);
  const double dy = 0.1;
  sys.masses[0].cog_m.y() += dy;
  sys.sim.equilibrium = true;
  analysis::Simulation sim(sys);
  ASSERT_TRUE(sim.equilibrium().has_value());
  const VecX& q = *sim.equilibrium();
  const Eigen::Quaterniond qt(q(3), q(4), q(5), q(6));
  const Mat3 R = qt.toRotationMatrix();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double GM = 2.300, BM = 14.6515;
  double t = dy / GM;  // tan(phi), Newton on tan (GM + BM/2 tan^2) = dy
  for (int i = 0; i < 30; ++i) t -= (t * (GM + 0.5 * BM * t * t) - dy) / (GM + 1.5 * BM * t * t);
  const double phi = std::atan(t);
  std::printf("heel %.4f deg, wall-sided formula %.4f deg\n", -roll * 180 / M_PI, phi * 180 / M_PI);
  EXPECT_NEAR(-roll, phi, 0.01 * phi);  // port down = negative roll about +x (docs/conventions.md)
}
