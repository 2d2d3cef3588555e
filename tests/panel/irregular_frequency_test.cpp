// Irregular-frequency removal (RigidModeOptions::irregular_lid, panel/waterline_lid.hpp) on a
// truncated vertical cylinder of radius a = 1 m and draft T = 1 m in deep water.
//
// Where the irregular frequencies are (derived here, as John 1950 and Ohmatsu 1975 describe them):
// the source distribution's interior potential solves Laplace's equation in the cylinder r < a,
// -T < z < 0, with phi = 0 on the wetted walls and bottom and dphi/dz = K phi on the interior free
// surface; separated, phi = J_m(j_{m,s} r / a) sinh(k (z + T)) cos(m theta), k = j_{m,s} / a, and
// the free-surface condition k cosh kT = K sinh kT gives K a = j_{m,s} coth(j_{m,s} T / a): heave
// (m = 0) first at K a = 2.404826 coth(2.404826) = 2.44435, surge (m = 1) at 3.831706 coth(3.831706)
// = 3.83531 (j_{0,1}, j_{1,1} from Abramowitz & Stegun 1964, Table 9.5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"
#include "panel/mesh_generation.hpp"
#include "panel/radiation.hpp"
#include "panel/rigid_modes.hpp"
#include "panel/waterline_lid.hpp"

namespace fowt::panel {
namespace {

constexpr double kRho = 1000.0, kG = 9.81;
const double kHeaveIrregular = 2.404825557695773 / std::tanh(2.404825557695773);  // K a, T = a
const double kSurgeIrregular = 3.831705970207512 / std::tanh(3.831705970207512);

PanelMesh cylinder(double h) { return symmetric_part(vertical_cylinder(1.0, -1.0, 0.0, h), true, true); }

RadiationResult solve(const PanelMesh& m, const std::vector<double>& ka, bool lid) {
  std::vector<double> w;
  for (double k : ka) w.push_back(std::sqrt(k * kG));
  RadiationOptions o{kRho, kG, Vec3::Zero(), {}};
  o.irregular_lid = lid;
  return solve_radiation(m, w, o);
}

TEST(WaterlineLid, CoversTheWaterplane) {
  const PanelMesh m = cylinder(0.26);
  const PanelMesh lid = waterline_lid(m);
  EXPECT_TRUE(lid.symmetric_x && lid.symmetric_y);
  double area = 0.0;
  for (const Panel& p : lid.panels) {
    const PanelGeometry g = panel_geometry(p);
    EXPECT_TRUE(is_lid_panel(p));
    EXPECT_GT(g.normal.z(), 0.99);
    area += g.area;
  }
  // The quarter of the waterline polygon's area (the divergence theorem's, panel_mesh.hpp).
  EXPECT_NEAR(4.0 * area, waterplane_area(m), 1e-9 * waterplane_area(m));
  // A waterline that does not close (a panel at the waterline taken away): InputError.
  PanelMesh open = m;
  for (std::size_t i = 0; i < open.panels.size(); ++i) {
    const PanelGeometry g = panel_geometry(open.panels[i]);
    if (std::abs(g.normal.z()) < 0.1 && g.centroid.z() > -0.2 && g.centroid.x() > 0.3 && g.centroid.y() > 0.3) {
      open.panels.erase(open.panels.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    }
  }
  EXPECT_THROW(waterline_lid(open), InputError);
}

TEST(IrregularFrequencies, TruncatedCylinderAcrossTheFirstHeaveAndSurgeOnes) {
  // K a at the irregular frequency and 0.1 either side, 56 quarter panels on the body (28 on the
  // lid). Measured, A33 / (rho pi a^2 T) and B33 / (rho pi a^2 T omega) at 2.344, 2.444, 2.544:
  //   no lid: A33 0.5626, 0.5302, 0.5767, B33 0.0011, -0.0113, 0.0016 (negative: no radiated energy
  //   can be); lid: A33 0.5665, 0.5680, 0.5693, B33 0.0029, 0.0024, 0.0019.
  // B11 at 3.735, 3.835, 3.935: no lid 0.1020, 0.0235, 0.1320; lid 0.1486, 0.1424, 0.1365.
  const PanelMesh m = cylinder(0.26);
  const double v = kRho * kPi;
  for (bool lid : {false, true}) {
    const RadiationResult h = solve(m, {kHeaveIrregular - 0.1, kHeaveIrregular, kHeaveIrregular + 0.1}, lid);
    // The surge triple only outside the sanitizer build (5-10 times slower).
    const bool surge = !std::getenv("FOWT_SANITIZED");
    const RadiationResult s = surge ? solve(m, {kSurgeIrregular - 0.1, kSurgeIrregular, kSurgeIrregular + 0.1}, lid) : h;
    auto a33 = [&](int k) { return h.added_mass[k](2, 2) / v; };
    auto b33 = [&](int k) { return h.damping[k](2, 2) / (v * h.omega[k]); };
    auto a11 = [&](int k) { return s.added_mass[k](0, 0) / v; };
    auto b11 = [&](int k) { return s.damping[k](0, 0) / (v * s.omega[k]); };
    const double ma33 = 0.5 * (a33(0) + a33(2)), ma11 = 0.5 * (a11(0) + a11(2)), mb11 = 0.5 * (b11(0) + b11(2));
    std::printf("lid %d: A33 %.4f %.4f %.4f B33 %.4f %.4f %.4f | A11 %.4f %.4f %.4f B11 %.4f %.4f %.4f\n", lid, a33(0), a33(1), a33(2),
                b33(0), b33(1), b33(2), a11(0), a11(1), a11(2), b11(0), b11(1), b11(2));
    if (!lid) {
      EXPECT_GT(std::abs(a33(1) - ma33), 0.03 * ma33);  // the spike
      EXPECT_LT(b33(1), 0.0);
      if (surge) EXPECT_LT(b11(1), 0.5 * mb11);
    } else {
      EXPECT_LT(std::abs(a33(1) - ma33), 0.005 * ma33);  // smooth: on the chord of its neighbours
      EXPECT_GT(b33(2), 0.0);
      EXPECT_GT(b33(1), b33(2));
      EXPECT_GT(b33(0), b33(1));
      if (surge) {
        EXPECT_LT(std::abs(a11(1) - ma11), 0.01 * ma11);
        EXPECT_LT(std::abs(b11(1) - mb11), 0.02 * mb11);
      }
    }
  }
  // The lid needs a finite frequency: the Rankine limits have no irregular frequencies.
  RigidModeOptions o{kRho, Vec3::Zero(), true};
  EXPECT_THROW(solve_rigid_modes(m, RankineGreenFunction(FreeSurface::zero_frequency), o), InputError);
}

TEST(IrregularFrequencies, TheLidLeavesOtherFrequenciesAlone) {
  // At K a = 1, far below the first irregular frequency, the exterior solution is the same with and
  // without the lid (the lid changes only the interior potential). Both extrapolated to zero panel
  // size from 56 and 208 quarter panels (O(h) convergence; the lid's own error is larger on a
  // coarse mesh: B11 9 % apart there). Measured (A / (rho pi a^2 T), B / (... omega)):
  //   no lid A33 0.5203 B33 0.0512 A11 0.5803 B11 0.5480; lid 0.5205 0.0516 0.5808 0.5417.
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "two meshes, the finer of 312 quarter panels with its lid";
  const RadiationResult c0 = solve(cylinder(0.26), {1.0}, false), c1 = solve(cylinder(0.26), {1.0}, true);
  const RadiationResult f0 = solve(cylinder(0.13), {1.0}, false), f1 = solve(cylinder(0.13), {1.0}, true);
  for (int i : {0, 2}) {
    const double a0 = 2.0 * f0.added_mass[0](i, i) - c0.added_mass[0](i, i), a1 = 2.0 * f1.added_mass[0](i, i) - c1.added_mass[0](i, i);
    const double b0 = 2.0 * f0.damping[0](i, i) - c0.damping[0](i, i), b1 = 2.0 * f1.damping[0](i, i) - c1.damping[0](i, i);
    std::printf("mode %d: A %.1f / %.1f (lid), B %.1f / %.1f (lid)\n", i + 1, a0, a1, b0, b1);
    EXPECT_NEAR(a1, a0, 0.02 * a0) << "mode " << i + 1;
    EXPECT_NEAR(b1, b0, 0.02 * b0) << "mode " << i + 1;
  }
}

}  // namespace
}  // namespace fowt::panel
