// The radiation and diffraction problems in water of finite depth (panel/radiation.hpp with
// RadiationOptions::depth, panel/finite_depth_green_function.hpp) on the floating hemisphere of
// radius a = 1 m in h = 2 m: the relations every solution of finite depth must satisfy, whatever the
// mesh converges to — the damping from the radiated energy flux, B_jj = k / (8 pi rho g Cg) times
// the integral over the headings of |X_j|^2 with the finite-depth group velocity Cg (Newman 1977,
// Marine Hydrodynamics, §6.19; for the axisymmetric body B33 = k |X3|^2 / (4 rho g Cg), B11 =
// k |X1(0)|^2 / (8 rho g Cg)), Haskind's exciting force equal to the direct one, the long-wave heave
// force rho g Awp — and the deep-water limit (h = 60 m) equal to the infinite-depth solve.
// No published table of a body in finite depth is copied here yet (Yeung 1981, Appl. Ocean Res. 3,
// was not found): the bottom's effect on these numbers is checked by the relations alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/error.hpp"
#include "panel/dispersion.hpp"
#include "panel/mesh_generation.hpp"
#include "panel/radiation.hpp"
#include "panel/rigid_modes.hpp"

namespace fowt::panel {
namespace {

constexpr double kRho = 1000.0, kG = 9.81;

TEST(FiniteDepthRadiation, HemisphereEnergyRelationAndHaskind) {
  // Flat panels converge as O(panel size) (radiation_test.cpp): the quarter hemisphere with 16 and
  // 32 panels round, both B and the energy relation's extrapolated to h -> 0 (2 f(h/2) - f(h)).
  // Measured (h = 2 m; solve / energy relation, N s/m):
  //   nu a 0.3: B33 1683.2 / 1679.2, B11 260.2 / 258.2;  nu a 1.0: B33 1768.6 / 1776.5, B11 2411.3 / 2414.2
  // (deep water, the same meshes: B33 at nu a 0.3 about 1190: the bottom at h = 2 a raises it by 40 %).
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "meshes of 16 and 64 quarter panels at 2 frequencies in finite depth";
  const double h = 2.0;
  const std::vector<double> nu{0.3, 1.0};
  std::vector<double> w;
  for (double n : nu) w.push_back(std::sqrt(n * kG));
  RadiationOptions opt{kRho, kG, Vec3::Zero(), {0.0}};
  opt.depth = h;
  const RadiationResult c = solve_radiation(symmetric_part(hemisphere(1.0, 2.0 * kPi / 16), true, true), w, opt);
  const RadiationResult f = solve_radiation(symmetric_part(hemisphere(1.0, 2.0 * kPi / 32), true, true), w, opt);
  RadiationOptions deep = opt;
  deep.depth = std::numeric_limits<double>::infinity();
  const RadiationResult d = solve_radiation(symmetric_part(hemisphere(1.0, 2.0 * kPi / 16), true, true), {w[0]}, deep);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double k0 = propagating_wavenumber(nu[k], h), cg = group_velocity(k0, h, kG);
    auto e33 = [&](const RadiationResult& r) { return k0 * std::norm(r.excitation[k][0](2)) / (4.0 * kRho * kG * cg); };
    auto e11 = [&](const RadiationResult& r) { return k0 * std::norm(r.excitation[k][0](0)) / (8.0 * kRho * kG * cg); };
    const double b33 = 2.0 * f.damping[k](2, 2) - c.damping[k](2, 2), b11 = 2.0 * f.damping[k](0, 0) - c.damping[k](0, 0);
    const double eb33 = 2.0 * e33(f) - e33(c), eb11 = 2.0 * e11(f) - e11(c);
    std::printf("nu a %.2f, h = 2 a: B33 %.1f (energy %.1f), B11 %.1f (energy %.1f); A33 %.1f, A11 %.1f (extrapolated)\n", nu[k], b33,
                eb33, b11, eb11, 2.0 * f.added_mass[k](2, 2) - c.added_mass[k](2, 2), 2.0 * f.added_mass[k](0, 0) - c.added_mass[k](0, 0));
    EXPECT_NEAR(b33, eb33, 0.02 * eb33) << "nu a " << nu[k];
    EXPECT_NEAR(b11, eb11, 0.02 * eb11) << "nu a " << nu[k];
    const Vec6c &x = f.excitation[k][0], &xh = f.haskind[k][0];
    EXPECT_LT(std::abs(x(0) - xh(0)), 0.01 * std::abs(x(0))) << "nu a " << nu[k];
    EXPECT_LT(std::abs(x(2) - xh(2)), 0.01 * std::abs(x(2))) << "nu a " << nu[k];
  }
  EXPECT_GT(c.damping[0](2, 2), 1.2 * d.damping[0](2, 2));  // the bottom matters at h = 2 a
  opt.depth = 0.5;  // the hemisphere reaches z = -1 m, below the bed
  EXPECT_THROW(solve_radiation(symmetric_part(hemisphere(1.0, 2.0 * kPi / 8), true, true), w, opt), InputError);
}

TEST(FiniteDepthRadiation, DeepWaterLimitAndLongWaves) {
  const PanelMesh m = symmetric_part(hemisphere(1.0, 2.0 * kPi / 16), true, true);
  RadiationOptions opt{kRho, kG, Vec3::Zero(), {0.0}};
  const std::vector<double> w{std::sqrt(0.8 * kG)};
  const RadiationResult d = solve_radiation(m, w, opt);
  opt.depth = 60.0;
  const RadiationResult f = solve_radiation(m, w, opt);
  for (int i : {0, 2, 4}) {
    EXPECT_NEAR(f.added_mass[0](i, i), d.added_mass[0](i, i), 1e-4 * d.added_mass[0](i, i)) << i;
    EXPECT_NEAR(f.damping[0](i, i), d.damping[0](i, i), 1e-4 * d.damping[0](i, i)) << i;
  }
  EXPECT_LT(std::abs(f.excitation[0][0](0) - d.excitation[0][0](0)), 1e-4 * std::abs(d.excitation[0][0](0)));
  // Long waves in h = 3 m (nu a = 0.005, k0 h = 0.12): the heave force tends to rho g Awp (within 5 %: the
  // 16-gon's waterplane, 2.6 % smaller than the circle's, and the O(k a) diffraction).
  opt.depth = 3.0;
  const RadiationResult l = solve_radiation(m, {std::sqrt(0.005 * kG)}, opt);
  EXPECT_NEAR(std::abs(l.excitation[0][0](2)), kRho * kG * kPi, 0.05 * kRho * kG * kPi);
}

TEST(FiniteDepthRadiation, InfiniteFrequencyLimitOfTheImageSeries) {
  // The infinite-frequency limit in h = 1.5 m (phi = 0 on z = 0, dphi/dz = 0 on the bed: the image
  // series, green_function.hpp) is what the finite-depth wave solve tends to as nu grows: at
  // nu a = 200 within 1 % (measured: A33 1308.9 / 1306.1, A11 668.7 / 664.7 kg), and differs from
  // the deep-water limit (A33 1082.8: the bed 0.5 a below the keel).
  const PanelMesh m = symmetric_part(hemisphere(1.0, 2.0 * kPi / 16), true, true);
  const Mat6 a = limit_added_mass(m, FreeSurface::infinite_frequency, {kRho, Vec3::Zero()}, 1.5);
  const Mat6 deep = limit_added_mass(m, FreeSurface::infinite_frequency, {kRho, Vec3::Zero()});
  RadiationOptions o{kRho, kG, Vec3::Zero(), {}};
  o.depth = 1.5;
  const RadiationResult r = solve_radiation(m, {std::sqrt(200.0 * kG)}, o);
  for (int i : {0, 2}) EXPECT_NEAR(r.added_mass[0](i, i), a(i, i), 0.01 * a(i, i)) << i;
  EXPECT_GT(a(2, 2), 1.1 * deep(2, 2));
  EXPECT_THROW(limit_added_mass(m, FreeSurface::zero_frequency, {kRho, Vec3::Zero()}, 1.5), InputError);
}

}  // namespace
}  // namespace fowt::panel
