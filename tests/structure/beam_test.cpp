// Beam elements and BeamModel against closed-form beam theory. References beside each test.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/eigenproblems.hpp"

#include "core/error.hpp"
#include "structure/beam_model.hpp"
#include "structure/modal.hpp"

using namespace fowt;
using namespace fowt::structure;

namespace {

constexpr double kL = 80.0, kEI = 3.0e11, kM = 4000.0;  // a uniform tower-like cantilever

BeamModelInput uniform(int n_el, double tip_mass = 0.0, double g = 0.0) {
  BeamModelInput in;
  in.source = "uniform";
  BeamSection s;
  s.mass_per_length_kgm = kM;
  s.ei_x_Nm2 = kEI;
  s.ei_y_Nm2 = kEI;
  s.gj_Nm2 = 2.3e11;
  s.ea_N = 1.0e11;
  s.polar_inertia_per_length_kgm = 2.0e4;
  in.stations = {{0.0, s}, {kL, s}};
  in.base_z_m = 0.0;
  in.top_z_m = kL;
  in.n_elements = n_el;
  in.tip.mass_kg = tip_mass;
  in.gravity_ms2 = g;
  return in;
}

// Bending frequencies in x, ascending (each x mode has a y twin: the section is symmetric).
std::vector<double> bending_x_hz(const BeamModel& b, const ModalResult& r) {
  std::vector<double> f;
  for (int i = 0; i < r.freq_hz.size(); ++i)
    if (b.classify(r.shapes.col(i)) == ModeKind::bending_x) f.push_back(r.freq_hz(i));
  return f;
}

double omega_cantilever(double betaL) { return betaL * betaL * std::sqrt(kEI / (kM * std::pow(kL, 4))); }

double bisect(const std::function<double(double)>& f, double a, double b) {
  for (int i = 0; i < 200; ++i) {
    const double c = 0.5 * (a + b);
    if ((f(a) < 0) == (f(c) < 0)) a = c; else b = c;
  }
  return 0.5 * (a + b);
}

}  // namespace

// Euler-Bernoulli cantilever roots beta_n L = 1.8751, 4.6941, 7.8548 (Blevins, Formulas for Natural
// Frequency and Mode Shape, 1979, Table 8-1; Clough & Penzien, Dynamics of Structures, §18-3).
TEST(BeamCantilever, FirstThreeBendingFrequenciesMatchEulerBernoulli) {
  const BeamModel b = BeamModel::create(uniform(20));
  const ModalResult r = b.modes_fixed_base(30);
  const auto f = bending_x_hz(b, r);
  ASSERT_GE(f.size(), 3u);
  const double betaL[3] = {1.87510407, 4.69409113, 7.85475744};
  for (int n = 0; n < 3; ++n) {
    const double ref = omega_cantilever(betaL[n]) / (2 * kPi);
    EXPECT_NEAR(f[n], ref, 0.005 * ref) << "mode " << n + 1;
  }
}

TEST(BeamCantilever, FrequenciesConvergeWithMeshRefinement) {
  const double ref = omega_cantilever(7.85475744) / (2 * kPi);  // 3rd mode: the slowest to converge
  double prev_err = 1e9;
  for (int ne : {4, 8, 16, 32}) {
    const BeamModel b = BeamModel::create(uniform(ne));
    const auto f = bending_x_hz(b, b.modes_fixed_base(40));
    const double err = std::abs(f[2] - ref) / ref;
    EXPECT_LT(err, prev_err) << ne << " elements";
    if (ne >= 8) {
      EXPECT_LT(err, prev_err / 8.0) << "consistent-mass Hermite: O(h^4) convergence";
    }
    prev_err = err;
  }
  EXPECT_LT(prev_err, 1e-5);
}

// Tip deflection under a tip load: P L^3 / (3 EI) (cubic Hermite elements are exact for it).
TEST(BeamCantilever, StaticTipDeflectionIsPL3Over3EI) {
  const BeamModel b = BeamModel::create(uniform(10));
  VecX f = VecX::Zero(b.n_dof());
  const double P = 1.0e6;
  f(b.top_dof(0)) = P;
  f(b.top_dof(1)) = -2.0 * P;
  const VecX u = b.static_deflection_fixed_base(f, false);
  const double ref = P * kL * kL * kL / (3 * kEI);
  EXPECT_NEAR(u(b.top_dof(0)), ref, 1e-9 * ref);
  EXPECT_NEAR(u(b.top_dof(1)), -2.0 * ref, 1e-9 * ref);
  EXPECT_NEAR(u(b.top_dof(4)), P * kL * kL / (2 * kEI), 1e-9 * ref / kL);  // slope P L^2/(2EI) = +ry
}

// Cantilever with a tip point mass M_t: 1 + cos(bL) cosh(bL) + mu bL (cos bL sinh bL - sin bL cosh bL) = 0,
// mu = M_t/(m L) (Blevins 1979, Table 8-8; Karnovsky & Lebed, Formulas for Structural Dynamics, 2001).
TEST(BeamCantilever, TipMassFrequencyMatchesFrequencyEquation) {
  for (double mu : {0.25, 1.0, 5.0}) {
    const BeamModel b = BeamModel::create(uniform(20, mu * kM * kL));
    const auto f = bending_x_hz(b, b.modes_fixed_base(10));
    const double bl = bisect([mu](double x) {
      return 1 + std::cos(x) * std::cosh(x) + mu * x * (std::cos(x) * std::sinh(x) - std::sin(x) * std::cosh(x));
    }, 0.1, 1.8751);
    const double ref = omega_cantilever(bl) / (2 * kPi);
    EXPECT_NEAR(f[0], ref, 0.001 * ref) << "mu = " << mu;
  }
}

// Buckling of the geometric stiffness alone: tip load P_cr = pi^2 EI/(4 L^2) (Euler); own weight
// (q L)_cr = 7.837 EI/L^2 (Greenhill; Timoshenko & Gere, Theory of Elastic Stability, 2nd ed., §2.10).
// Solved as -Kg phi = (1/lambda) K phi: the largest 1/lambda gives the critical load factor.
TEST(BeamGeometricStiffness, BucklingLoadsOfTipLoadAndOwnWeight) {
  auto critical_factor = [](const BeamModel& b) {
    const int nf = b.n_dof() - 6;
    const MatX K = b.stiffness_fixed_base(false);
    const MatX Kg = b.geometric_stiffness().bottomRightCorner(nf, nf);
    return 1.0 / generalized_symmetric_eigen(-Kg, K, false).values.maxCoeff();
  };
  BeamModelInput tip = uniform(20);
  tip.tip_axial_load_N = 1.0e6;
  const double Pcr = kPi * kPi * kEI / (4 * kL * kL);
  EXPECT_NEAR(critical_factor(BeamModel::create(tip)) * 1.0e6, Pcr, 1e-4 * Pcr);
  const BeamModel w = BeamModel::create(uniform(20, 0.0, 9.81));
  const double qLcr = 7.837 * kEI / (kL * kL);
  EXPECT_NEAR(critical_factor(w) * kM * 9.81 * kL, qLcr, 1e-3 * qLcr);
}

// Frequency under a compressive tip load, with a heavy tip mass so that the beam is a spring: exact
// lateral stiffness of an axially loaded cantilever k(P) = P k /(tan(kL) - kL), k = sqrt(P/EI)
// (Timoshenko & Gere §1.11, beam-column with a lateral end load), versus 3EI/L^3 unloaded.
// Also Galef's approximation f^2 = f0^2 (1 - P/P_cr) for the bare beam under a tip load.
TEST(BeamGeometricStiffness, CompressionLowersTheFirstFrequency) {
  const double Pcr = kPi * kPi * kEI / (4 * kL * kL);
  const double Mt = 50.0 * kM * kL;
  for (double ratio : {0.2, 0.5}) {
    const double P = ratio * Pcr;
    BeamModelInput in = uniform(20, Mt);
    in.tip_axial_load_N = P;
    const BeamModel b = BeamModel::create(in);
    const BeamModel b0 = BeamModel::create(uniform(20, Mt));
    const double f = bending_x_hz(b, b.modes_fixed_base(6))[0];
    const double f0 = bending_x_hz(b0, b0.modes_fixed_base(6))[0];
    const double k = std::sqrt(P / kEI);
    const double kP = P * k / (std::tan(k * kL) - k * kL), k0 = 3 * kEI / std::pow(kL, 3);
    EXPECT_NEAR(f / f0, std::sqrt(kP / k0), 0.003) << "P/Pcr = " << ratio;

    BeamModelInput bare = uniform(20);
    bare.tip_axial_load_N = P;
    const BeamModel bb = BeamModel::create(bare);
    const double fb = bending_x_hz(bb, bb.modes_fixed_base(6))[0];
    const double fb0 = omega_cantilever(1.87510407) / (2 * kPi);
    EXPECT_NEAR(fb * fb / (fb0 * fb0), 1.0 - ratio, 0.03) << "Galef, P/Pcr = " << ratio;
  }
}

// Free vibration from an initial tip displacement (the static shape under a tip load) with 1%
// modal damping on every mode decays at the logarithmic decrement delta = 2 pi zeta / sqrt(1 - zeta^2)
// (Clough & Penzien, Dynamics of Structures, eq. 2-39). Newmark average acceleration (no numerical
// damping; Newmark 1959), dt = T1/400; peaks of the tip deflection from the 5th to the 25th cycle.
TEST(BeamDamping, FreeDecayFollowsTheLogarithmicDecrement) {
  const double zeta = 0.01;
  const BeamModel b = BeamModel::create(uniform(12, 0.5 * kM * kL, 9.81));
  const MatX M = b.mass_fixed_base(), K = b.stiffness_fixed_base(true);
  const ModalResult r = modal_analysis(M, K);
  const MatX C = modal_damping_matrix(M, r.shapes, r.omega_rads, VecX::Constant(r.shapes.cols(), zeta));
  const VecX phiCphi = (r.shapes.transpose() * C * r.shapes).diagonal();
  EXPECT_NEAR(phiCphi(0), 2 * zeta * r.omega_rads(0), 1e-9 * r.omega_rads(0));

  VecX f = VecX::Zero(b.n_dof());
  f(b.top_dof(0)) = 1.0e6;
  VecX x = b.static_deflection_fixed_base(f, true).tail(M.rows());
  VecX v = VecX::Zero(M.rows());
  VecX a = M.ldlt().solve(-K * x);
  double T1 = 1e9;
  for (int i = 0; i < r.freq_hz.size(); ++i)
    if (b.classify(b.modes_fixed_base(0).shapes.col(i)) == ModeKind::bending_x) { T1 = 1.0 / r.freq_hz(i); break; }
  const double dt = T1 / 400.0, beta = 0.25, gamma = 0.5;
  const MatX Keff = K + gamma / (beta * dt) * C + 1.0 / (beta * dt * dt) * M;
  const Eigen::LDLT<MatX> solver(Keff);
  const int tip = b.top_dof(0) - 6;
  std::vector<double> peaks;
  double xm2 = x(tip), xm1 = x(tip);
  for (int step = 0; step < 26 * 400; ++step) {
    const VecX rhs = M * (x / (beta * dt * dt) + v / (beta * dt) + (0.5 / beta - 1) * a) +
                     C * (gamma / (beta * dt) * x + (gamma / beta - 1) * v + dt * (gamma / (2 * beta) - 1) * a);
    const VecX xn = solver.solve(rhs);
    const VecX an = (xn - x) / (beta * dt * dt) - v / (beta * dt) - (0.5 / beta - 1) * a;
    v += dt * ((1 - gamma) * a + gamma * an);
    x = xn;
    a = an;
    if (xm1 > xm2 && xm1 >= x(tip) && xm1 > 0) peaks.push_back(xm1);
    xm2 = xm1;
    xm1 = x(tip);
  }
  ASSERT_GE(peaks.size(), 25u);
  const double delta = std::log(peaks[4] / peaks[24]) / 20.0;
  const double ref = 2 * kPi * zeta / std::sqrt(1 - zeta * zeta);
  EXPECT_NEAR(delta, ref, 0.01 * ref);
}

// Rayleigh coefficients give exactly zeta at both anchor frequencies.
TEST(BeamDamping, RayleighCoefficientsHitBothFrequencies) {
  const auto c = rayleigh_from_two_modes(2.0, 18.0, 0.01);
  EXPECT_NEAR(c.a0_per_s / (2 * 2.0) + c.a1_s * 2.0 / 2, 0.01, 1e-12);
  EXPECT_NEAR(c.a0_per_s / (2 * 18.0) + c.a1_s * 18.0 / 2, 0.01, 1e-12);
}

// Base coupling: the rigid-body mass about the base equals the lumped-integral values
// (mass m L + M_t; first moment m L^2/2 + M_t L; consistent Hermite mass reproduces rigid motion
// exactly, so the pitch inertia is m L^3/3 + M_t L^2 plus the section polar terms = 0 here for ry).
TEST(BeamCoupling, RigidBodyMassAboutTheBase) {
  const double Mt = 1.0e5;
  const BeamModel b = BeamModel::create(uniform(10, Mt));
  const Mat6 Mr = b.rigid_mass_about_base();
  const double mL = kM * kL;
  EXPECT_NEAR(Mr(0, 0), mL + Mt, 1e-9 * mL);
  EXPECT_NEAR(Mr(2, 2), mL + Mt, 1e-9 * mL);
  EXPECT_NEAR(Mr(0, 4), mL * kL / 2 + Mt * kL, 1e-9 * mL * kL);   // x force from pitch acceleration
  EXPECT_NEAR(Mr(4, 4), mL * kL * kL / 3 + Mt * kL * kL, 1e-9 * mL * kL * kL);
  EXPECT_NEAR(Mr(5, 5), 2.0e4 * kL, 1e-9 * mL);                     // torsion: polar inertia only
  const MatX Mc = b.inertial_coupling();
  EXPECT_EQ(Mc.rows(), b.n_dof() - 6);
  // Consistency: M_ff T_f + M_fb = M_fT; a rigid motion of the whole beam gives no elastic force.
  const MatX T = b.rigid_body_influence();
  EXPECT_LT((b.elastic_stiffness() * T).norm(), 1e-6 * b.elastic_stiffness().norm());
}

// Bad input: each problem is named with its station.
TEST(BeamModelInput, BadInputNamesTheStation) {
  BeamModelInput in = uniform(10);
  BeamStation mid = in.stations[0];
  mid.z_m = 90.0;  // above the next station
  in.stations.insert(in.stations.begin() + 1, mid);
  in.stations[2].section.ei_x_Nm2 = -1.0;
  try {
    BeamModel::create(in);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("uniform: station 3 (z = 80 m) is not above station 2"), std::string::npos) << m;
    EXPECT_NE(m.find("station 3 (z = 80 m): ei_x_Nm2 = -1 must be > 0"), std::string::npos) << m;
  }
  BeamModelInput neg = uniform(10);
  neg.stations[1].section.mass_per_length_kgm = -5.0;
  EXPECT_THROW(BeamModel::create(neg), InputError);
  BeamModelInput low = uniform(10);
  low.top_z_m = -1.0;
  try {
    BeamModel::create(low);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("top_z_m = -1 m is not above base_z_m = 0 m"), std::string::npos) << e.what();
  }
}
