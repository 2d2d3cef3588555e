// HHT-alpha on linear test systems, against the closed-form properties of the method
// (Hilber, Hughes & Taylor 1977, "Improved numerical dissipation for time integration algorithms
// in structural dynamics", Earthquake Eng. Struct. Dyn. 5:283-292).
#include <gtest/gtest.h>

#include <cmath>

#include "core/eigenproblems.hpp"

#include "core/error.hpp"
#include "coupling/hht_integrator.hpp"

using namespace fowt;
using namespace fowt::coupling;

namespace {

// m x'' + c x' + k x = 0, one DOF, flat positions.
class Oscillator : public SecondOrderSystem {
 public:
  Oscillator(double m, double c, double k) : m_(m), c_(c), k_(k) {}
  int n_pos() const override { return 1; }
  int n_vel() const override { return 1; }
  void increment_pos(VecX& q1, const VecX& q0, const VecX& dq) const override { q1 = q0 + dq; }
  VecX difference_pos(const VecX& q1, const VecX& q0) const override { return q1 - q0; }
  void position_rate(const VecX&, const VecX& v, VecX& qdot) const override { qdot = v; }
  void evaluate(double, const VecX& q, const VecX& v, MatX& M, VecX& F) override {
    M.setConstant(1, 1, m_);
    F.setConstant(1, -k_ * q(0) - c_ * v(0));
  }
  void tangent(double, const VecX&, const VecX&, MatX& C, MatX& K) override {
    C.setConstant(1, 1, c_);
    K.setConstant(1, 1, k_);
  }
  double acceleration_scale(int) const override { return 1e-12; }

 private:
  double m_, c_, k_;
};

DynamicState start(double x0, double v0) {
  DynamicState s;
  s.q = VecX::Constant(1, x0);
  s.v = VecX::Constant(1, v0);
  s.a = VecX::Zero(1);
  return s;
}

HhtOptions options(double alpha) {
  HhtOptions o;
  o.alpha = alpha;
  o.newton_tol = 1e-12;
  return o;
}

}  // namespace

// Spectral radius in the limit omega*h -> infinity: rho_inf = (1 + alpha) / (1 - alpha)
// (Hilber et al. 1977; e.g. alpha = -0.3 -> 0.5385). Measured as the largest eigenvalue modulus of
// the one-step amplification matrix of (x, h v, h^2 a), built column by column by stepping from
// unit states of a very stiff oscillator (omega h = 1e5).
TEST(Hht, SpectralRadiusAtHighFrequency) {
  for (double alpha : {-1.0 / 3.0, -0.2, -0.1, -0.05}) {
    const double h = 1.0, k = 1e10;
    Eigen::Matrix3d A;
    for (int j = 0; j < 3; ++j) {
      // State (x, h v, h^2 a) = unit vector j. F_n = -k x_n depends on x_n only, so a_n can be
      // set freely after initialise().
      Oscillator sys(1.0, 0.0, k);
      HhtIntegrator hht(sys, options(alpha));
      DynamicState s = start(j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 / h : 0.0);
      hht.initialise(s);
      s.a(0) = j == 2 ? 1.0 / (h * h) : 0.0;
      hht.step(s, h);
      A.col(j) << s.q(0), h * s.v(0), h * h * s.a(0);
    }
    const double rho = eigen_decompose(MatX(A), false).values.cwiseAbs().maxCoeff();
    const double rho_ref = (1.0 + alpha) / (1.0 - alpha);
    EXPECT_NEAR(rho, rho_ref, 1e-3 * rho_ref) << "alpha = " << alpha;
  }
}

// Second-order accuracy: halving h divides the error of x(t) by about 4.
// Reference: exact solution x = cos(t) of x'' + x = 0.
TEST(Hht, SecondOrderConvergenceOnOscillator) {
  auto error_at_10 = [](double h) {
    Oscillator sys(1.0, 0.0, 1.0);
    HhtIntegrator hht(sys, options(-0.1));
    DynamicState s = start(1.0, 0.0);
    hht.initialise(s);
    const int n = static_cast<int>(std::lround(10.0 / h));
    for (int i = 0; i < n; ++i) hht.step(s, h);
    return std::abs(s.q(0) - std::cos(10.0));
  };
  const double e1 = error_at_10(0.02), e2 = error_at_10(0.01), e3 = error_at_10(0.005);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.1);
}

// With alpha = 0, HHT is the trapezoidal rule, which conserves the energy of an undamped linear
// oscillator exactly (Newmark 1959; Hughes, The Finite Element Method, 9.3).
TEST(Hht, UndampedOscillatorKeepsEnergyAtAlphaZero) {
  const double k = 4.0, m = 1.0;
  Oscillator sys(m, 0.0, k);
  HhtIntegrator hht(sys, options(0.0));
  DynamicState s = start(0.3, 0.7);
  hht.initialise(s);
  const double e0 = 0.5 * k * 0.3 * 0.3 + 0.5 * m * 0.7 * 0.7;
  for (int i = 0; i < 20000; ++i) hht.step(s, 0.05);  // ~320 periods
  const double e = 0.5 * k * s.q(0) * s.q(0) + 0.5 * m * s.v(0) * s.v(0);
  EXPECT_NEAR(e / e0, 1.0, 1e-9);
}

// Damped oscillator: the decay over many periods approaches the exact exp(-zeta omega t) at small h.
TEST(Hht, DampedOscillatorDecayMatchesClosedForm) {
  const double wn = 2.0, zeta = 0.05;
  Oscillator sys(1.0, 2.0 * zeta * wn, wn * wn);
  HhtIntegrator hht(sys, options(0.0));
  DynamicState s = start(1.0, 0.0);
  hht.initialise(s);
  const double h = 0.001, T = 20.0;
  for (int i = 0; i < static_cast<int>(T / h); ++i) hht.step(s, h);
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double x_ref = std::exp(-zeta * wn * T) * (std::cos(wd * T) + zeta * wn / wd * std::sin(wd * T));
  EXPECT_NEAR(s.q(0), x_ref, 1e-5);
}

TEST(Hht, OptionsOutOfRangeAreInputErrors) {
  Oscillator sys(1.0, 0.0, 1.0);
  HhtOptions o;
  o.alpha = -0.5;
  EXPECT_THROW(HhtIntegrator(sys, o), InputError);
  o.alpha = 0.1;
  EXPECT_THROW(HhtIntegrator(sys, o), InputError);
}
