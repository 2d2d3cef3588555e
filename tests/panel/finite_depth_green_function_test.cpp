// The finite-depth wave Green function (panel/finite_depth_green_function.hpp) and the dispersion
// relation (panel/dispersion.hpp) against closed forms: the roots' own equations and limits, the
// conditions G satisfies (Laplace's equation, dG/dz = nu G on the free surface, dG/dz = 0 on the
// bottom, reciprocity), its two independent representations (John's eigenfunction series and the
// wavenumber integral) where both converge, and its deep-water limit against the infinite-depth
// function (itself checked against tables in wave_green_function_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/error.hpp"
#include "panel/dispersion.hpp"
#include "panel/finite_depth_green_function.hpp"
#include "panel/wave_green_function.hpp"

namespace fowt::panel {
namespace {

using C = std::complex<double>;

TEST(PanelDispersion, RootsSatisfyTheirEquations) {
  for (double y : {1e-4, 0.05, 1.0, 3.0, 30.0, 400.0}) {  // nu h from shallow to deep water
    const double h = 7.0, nu = y / h, k0 = propagating_wavenumber(nu, h);
    EXPECT_NEAR(k0 * std::tanh(k0 * h), nu, 1e-14 * nu) << y;
    for (int n : {1, 2, 10}) {
      const double kn = evanescent_wavenumber(nu, h, n);
      EXPECT_GT(kn * h, (n - 0.5) * kPi);
      EXPECT_LT(kn * h, n * kPi);
      EXPECT_NEAR(kn * std::tan(kn * h), -nu, 1e-10 * std::max(1.0, nu)) << y << " n " << n;
    }
  }
  // x tanh x = 1 at x = 1.19967864 and x tan x = -1 first at 2.79838605 (A&S 1964, Table 4.19,
  // the roots of x tan x = c continued: 2.7983860457 for c = -1, the propagating root 1.1996786402).
  EXPECT_NEAR(propagating_wavenumber(1.0, 1.0), 1.1996786402, 1e-9);
  EXPECT_NEAR(evanescent_wavenumber(1.0, 1.0, 1), 2.7983860457, 1e-9);
  // Shallow water: k0 -> sqrt(nu / h); deep water: k0 -> nu.
  EXPECT_NEAR(propagating_wavenumber(1e-8, 1.0), 1e-4, 1e-10);
  EXPECT_NEAR(propagating_wavenumber(2.0, 100.0), 2.0, 1e-14);
  // Group velocity: shallow water sqrt(g h), deep water g / (2 omega).
  EXPECT_NEAR(group_velocity(1e-5, 10.0, 9.81), std::sqrt(9.81 * 10.0), 1e-6);
  EXPECT_NEAR(group_velocity(1.0, 1e3, 9.81), 0.5 * std::sqrt(9.81), 1e-12);
  EXPECT_THROW(propagating_wavenumber(-1.0, 1.0), InputError);
  EXPECT_THROW(propagating_wavenumber(1.0, 0.0), InputError);
}

/// G and its gradient by either representation, with central differences of G for the gradient check.
C g_at(double nu, double h, const Vec3& x, const Vec3& xi) { return finite_depth_green(nu, h, x, xi).g; }

TEST(FiniteDepthGreenFunction, SeriesAndIntegralAgree) {
  // John's series and the integral form are independent representations of the same function;
  // where the series still converges (R > 0.15 h) and the integral is used (R < h / 2) they agree.
  const double h = 10.0;
  for (double nu : {0.02, 0.3, 1.5})
    for (double R : {1.5, 3.0, 4.9})
      for (double z : {0.0, -2.0}) {
        const Vec3 x(R * 0.6, R * 0.8, z), xi(0.0, 0.0, -3.0);
        const WavePoint a = finite_depth_green(nu, h, x, xi), b = finite_depth_green_series(nu, h, x, xi);
        const double scale = std::abs(b.g);
        EXPECT_LT(std::abs(a.g - b.g), 1e-8 * scale) << "nu " << nu << " R " << R << " z " << z;
        EXPECT_LT((a.grad - b.grad).norm(), 1e-7 * b.grad.norm()) << "nu " << nu << " R " << R << " z " << z;
      }
}

TEST(FiniteDepthGreenFunction, BoundaryConditionsReciprocityAndGradient) {
  const double h = 6.0;
  for (double nu : {0.05, 0.8, 4.0})
    for (double R : {0.7, 2.0, 5.0, 12.0}) {  // both branches (R = h / 2 = 3 the switch)
      const Vec3 xi(0.3, -0.2, -1.4);
      const Vec3 d(R * 0.8, R * 0.6, 0.0);
      // dG/dz = nu G on z = 0 (the free surface), dG/dz = 0 on z = -h (the bottom).
      const WavePoint s = finite_depth_green(nu, h, xi + d + Vec3(0, 0, 1.4), xi);
      EXPECT_LT(std::abs(s.grad.z() - nu * s.g), 1e-8 * std::abs(nu * s.g) + 1e-10) << "nu " << nu << " R " << R;
      const WavePoint b = finite_depth_green(nu, h, xi + d + Vec3(0, 0, -h + 1.4), xi);
      EXPECT_LT(std::abs(b.grad.z()), 1e-8 * b.grad.norm() + 1e-10) << "nu " << nu << " R " << R;
      // Reciprocity G(x, xi) = G(xi, x), and the gradient against central differences.
      const Vec3 x = xi + d + Vec3(0, 0, -2.1);
      const WavePoint p = finite_depth_green(nu, h, x, xi), q = finite_depth_green(nu, h, xi, x);
      EXPECT_LT(std::abs(p.g - q.g), 1e-10 * std::abs(p.g));
      const double e = 1e-4;
      for (int c = 0; c < 3; ++c) {
        const Vec3 dc = e * Vec3::Unit(c);
        const C fd = (g_at(nu, h, x + dc, xi) - g_at(nu, h, x - dc, xi)) / (2.0 * e);
        EXPECT_LT(std::abs(fd - p.grad(c)), 1e-6 * p.grad.norm()) << "nu " << nu << " R " << R << " c " << c;
      }
      // Laplace's equation: the second differences of G sum to zero (to the differences' error).
      const double e2 = 1e-3;
      C lap = -6.0 * p.g;
      for (int c = 0; c < 3; ++c) lap += g_at(nu, h, x + e2 * Vec3::Unit(c), xi) + g_at(nu, h, x - e2 * Vec3::Unit(c), xi);
      EXPECT_LT(std::abs(lap / (e2 * e2)), 1e-3 * std::abs(p.g) / (R * R)) << "nu " << nu << " R " << R;
    }
}

TEST(FiniteDepthGreenFunction, DeepWaterLimit) {
  // h = 400 m, points within 5 m of the surface: the finite-depth function equals the
  // infinite-depth one (1/r + 1/r' + its wave part) to the bottom's effect, which decays as the
  // evanescent bottom terms (e^{-nu h} at these frequencies) plus the image 1/r2's O(1/h) and
  // its partner in the integral (together O(r^2 / h^3)).
  const double h = 400.0;
  for (double nu : {0.2, 1.0, 3.0})
    for (double R : {0.5, 3.0}) {
      const Vec3 x(R, 0.0, -0.7), xi(0.0, 0.0, -1.9);
      const WavePoint f = finite_depth_green(nu, h, x, xi);
      const WavePoint w = wave_part(nu, x, xi);
      const C inf = w.g + 1.0 / (x - xi).norm() + 1.0 / (x - Vec3(xi.x(), xi.y(), -xi.z())).norm();
      EXPECT_LT(std::abs(f.g - inf), 1e-6 * std::abs(inf)) << "nu " << nu << " R " << R;
    }
}

}  // namespace
}  // namespace fowt::panel
