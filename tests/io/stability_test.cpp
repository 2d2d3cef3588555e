// Static stability (issue #8) of a box barge 60 x 20 m, draft 4 m, KG 4 m (tests/support/box_barge.hpp):
// the GZ curve vs the wall-sided formula; a flooded off-centre wing compartment's equilibrium heel,
// sinkage and GM vs hand calculations by the lost-buoyancy and the added-weight methods; the
// free-surface correction to GM vs i / V. References: Biran, Ship Hydrostatics and Stability, 2nd ed.
// (2014): wall-sided formula GZ = sin(phi) (GM + BM tan^2(phi) / 2), sec. 6.4; damaged stability by
// lost buoyancy and added weight, ch. 11; free-surface correction, sec. 6.8.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/stability.hpp"
#include "analysis/stability_wind.hpp"
#include "coupling/assembly.hpp"
#include "io/case_file.hpp"
#include "support/box_barge.hpp"

using namespace fowt;
using test::BoxBarge;

namespace {
std::unique_ptr<coupling::FloatingPlatform> platform(const std::string& extra) {
  static io::LoadedCase lc;  // the platform keeps references into the definition's data
  lc = io::load_case_text(BoxBarge::yaml(extra), "barge.yaml");
  return coupling::build_system(lc.system, {.waves = false}).platform;
}
coupling::StabilityOptions fine(double max_deg, double step_deg) {
  coupling::StabilityOptions o;
  o.heel_max_rad = max_deg * kDegToRad;
  o.heel_step_rad = step_deg * kDegToRad;
  return o;
}

// Wing compartment: full length, y from 7 to 10 (b = 3, centre y = 8.5), keel to deck, permeability
// 0.9, open to the sea through a hole in the side shell.
const char* kWing =
    "flooding:\n"
    "  compartments:\n"
    "    - {name: wing, shape: rectangular, end_a: [-30, 8.5, 1], end_b: [30, 8.5, 1], width: 3, height: 10, permeability: 0.9}\n"
    "  openings:\n"
    "    - {name: hole, compartment: wing, position: [0, 10, -3], area: 1.0, discharge_coefficient: 0.6}\n";
}  // namespace

TEST(Stability, IntactBoxGzFollowsTheWallSidedFormula) {
  // Exact for a wall-sided hull until the deck edge immerses (tan phi = 6/10) or the bilge emerges
  // (tan phi = 4/10): phi < 21.8 deg here. GM = 6.3333 m, BM = 8.3333 m.
  auto p = platform("");
  const auto cond = analysis::stability_conditions(*p);
  ASSERT_EQ(cond.size(), 1u);
  const analysis::GzCurve c = analysis::gz_curve(*p, cond[0], 0.0, fine(20, 5));
  const double GM = 2.0 + 400.0 / 48.0 - 4.0, BM = 400.0 / 48.0;
  int n = 0;
  for (const auto& pt : c.points) {
    const double ph = std::abs(pt.heel_rad);
    const double ref = std::copysign(std::sin(ph) * (GM + 0.5 * BM * std::tan(ph) * std::tan(ph)), pt.heel_rad);
    EXPECT_NEAR(pt.gz_m, ref, 1e-6 + 1e-5 * std::abs(ref)) << pt.heel_rad / kDegToRad;
    EXPECT_NEAR(pt.trim_rad, 0.0, 1e-9);
    ++n;
  }
  EXPECT_EQ(n, 9);
  EXPECT_NEAR(c.summary.equilibrium_heel_rad, 0.0, 1e-9);
}

TEST(Stability, FloodedWingCompartmentByLostBuoyancyAndAddedWeight) {
  // Hand calculation (mu = 0.9, l = 60, b = 3 at y_c = 8.5; L = 60, B = 20, T = 4, KG = 4, V = 4800):
  //  lost buoyancy (constant displacement V, the compartment's waterplane a = mu l b lost):
  //    a = 162 m^2, A' = L B - a = 1038 m^2, v = a T = 648 m^3, sinkage dT = v / A' = 0.62428 m;
  //    remaining waterplane centroid y_f = -a y_c / A' = -1.32659 m;
  //    KB' = (V T/2 - v T/2 + v (T + dT/2)) / V;  I' = L B^3/12 - mu (l b^3/12 + l b y_c^2) - A' y_f^2;
  //    GM' = KB' + I'/V - KG;  transverse shift of B: y_B = v (y_f - y_c) / V = y_f.
  //    Wall-sided (exact for these boxes while no deck edge or bilge crosses the water):
  //      tan(phi) (GM' + BM'/2 tan^2(phi)) = |y_B|.
  //  added weight (the water w = rho v_w inside, intact waterplane A = L B): v_w = a T / (1 - a/A),
  //    dT'' = v_w / A (= dT), V'' = V + v_w, KG'' = (V KG + v_w (T+dT)/2) / V''. The water is in free
  //    communication with the sea, so the hull turns about the centroid y_f of the effective waterplane
  //    and the free-surface correction is the flooded area's moment about that axis (Biran ch. 11):
  //    GM'' = (T+dT)/2 + (L B^3/12 + L B y_f^2 - mu l b^3/12 - a (y_c - y_f)^2) / V'' - KG'';
  //    heeling moment v_w y_c; small angle tan(phi) = v_w y_c / (V'' GM'').
  //  Both methods give the same righting moment, V GM' = V'' GM'', and the same heeling moment,
  //  v_w y_c = v (y_c - y_f): so the same heel, also by the wall-sided equation.
  const double L = 60, B = 20, T = 4, KG = 4, V = L * B * T, mu = 0.9, l = 60, b = 3, yc = 8.5;
  const double a = mu * l * b, Ap = L * B - a, v = a * T, dT = v / Ap, yf = -a * yc / Ap;
  const double KBp = (V * T / 2 - v * T / 2 + v * (T + dT / 2)) / V;
  const double Ip = L * B * B * B / 12 - mu * (l * b * b * b / 12 + l * b * yc * yc) - Ap * yf * yf;
  const double BMp = Ip / V, GMp = KBp + BMp - KG, yB = v * (yf - yc) / V;
  double t = std::abs(yB) / GMp;  // Newton on t (GM' + BM' t^2 / 2) = |yB|
  for (int i = 0; i < 50; ++i) t -= (t * (GMp + 0.5 * BMp * t * t) - std::abs(yB)) / (GMp + 1.5 * BMp * t * t);
  const double phi_lb = std::atan(t);
  const double vw = a * T / (1 - a / (L * B)), Vpp = V + vw, KGpp = (V * KG + vw * (T + dT) / 2) / Vpp;
  const double GMpp =
      (T + dT) / 2 + (L * B * B * B / 12 + L * B * yf * yf - mu * l * b * b * b / 12 - a * (yc - yf) * (yc - yf)) / Vpp - KGpp;
  const double phi_aw = std::atan(vw * yc / (Vpp * GMpp));
  std::printf("hand: sinkage %.5f m, GM' %.5f m (V GM' %.1f), GM'' %.5f m (V'' GM'' %.1f), heel lost buoyancy %.4f deg "
              "(wall-sided), added weight %.4f deg (small angle)\n",
              dT, GMp, V * GMp, GMpp, Vpp * GMpp, phi_lb / kDegToRad, phi_aw / kDegToRad);
  EXPECT_NEAR(V * GMp, Vpp * GMpp, 1e-9 * V * GMp);  // the two methods agree on the righting moment
  EXPECT_NEAR(vw * yc, v * (yc - yf), 1e-9 * vw * yc);  // ... and on the heeling moment

  auto p = platform(kWing);
  const auto cond = analysis::stability_conditions(*p);
  ASSERT_EQ(cond.size(), 2u);
  ASSERT_EQ(cond[1].name, "damaged");
  const RigidMotion eq = analysis::free_floating_equilibrium(*p, cond[1]);
  const double tilt = std::acos(eq.orientation(2, 2));
  std::printf("fowtsim: heel %.4f deg, heave %.5f m\n", tilt / kDegToRad, eq.position_m.z());
  EXPECT_GT(eq.orientation(1, 2), 0.0);  // the body z axis leans to +y: heels towards the damaged side
  EXPECT_NEAR(tilt, phi_lb, 1e-4 * phi_lb);
  // The small-angle formula is 5 % high at 18 deg (the wall-sided term BM tan^2 / 2 it leaves out).
  EXPECT_NEAR(std::tan(tilt) * (1 + 0.5 * BMp / GMp * std::tan(tilt) * std::tan(tilt)), std::tan(phi_aw), 1e-4 * std::tan(phi_aw));
  // Sinkage: the waterline pivots about the remaining waterplane's centroid y_f, so the reference
  // point (y = 0, on the damaged side of y_f) lies dT + (0 - y_f) tan(phi) below the waterplane along
  // the body z axis, i.e. cos(phi) times that below the still-water level.
  EXPECT_NEAR(eq.position_m.z(), -(dT + (0 - yf) * std::tan(phi_lb)) * std::cos(phi_lb), 1e-5);
  // Initial GM of the damaged condition: the GZ slope at upright (lost-buoyancy displacement V).
  analysis::StabilityCondition dam = cond[1];
  const analysis::GzCurve c = analysis::gz_curve(*p, dam, 0.0, fine(0.5, 0.25));
  double slope = NAN;
  for (std::size_t i = 0; i + 1 < c.points.size(); ++i)
    if (c.points[i].heel_rad <= 0 && c.points[i + 1].heel_rad > 0)
      slope = (c.points[i + 1].gz_m - c.points[i].gz_m) / (c.points[i + 1].heel_rad - c.points[i].heel_rad);
  std::printf("fowtsim: GZ slope at upright %.5f m (hand GM' %.5f m)\n", slope, GMp);
  EXPECT_NEAR(slope, GMp, 5e-3 * GMp);
  EXPECT_NEAR(c.summary.displacement_kg, BoxBarge::mass(), 1e-6 * BoxBarge::mass());
}

TEST(Stability, FreeSurfaceCorrectionIsIOverV) {
  // A centre tank 20 x 10 m, keel to 4 m above it, half full (400 m^3) with a free surface. The
  // liquid's GM is the solid one (the water frozen at its upright centre) less i / V_total with
  // i = l b^3 / 12 = 1666.7 m^4 (Biran sec. 6.8). Solid: the water adds 400 m^3 at KG 1 m, the
  // barge sinks dT = 400 / 1200 m; KB = (T + dT)/2, BM = (L B^3/12) / V_total.
  const std::string tank =
      "flooding:\n"
      "  compartments:\n"
      "    - {name: tank, shape: rectangular, end_a: [-10, 0, -2], end_b: [10, 0, -2], width: 10, height: 4,\n"
      "       initial_fill: {volume: 400}}\n";
  auto p = platform(tank);
  const auto cond = analysis::stability_conditions(*p);
  const analysis::GzCurve c = analysis::gz_curve(*p, cond[0], 0.0, fine(0.5, 0.25));
  double slope = NAN;
  for (std::size_t i = 0; i + 1 < c.points.size(); ++i)
    if (c.points[i].heel_rad <= 0 && c.points[i + 1].heel_rad > 0)
      slope = (c.points[i + 1].gz_m - c.points[i].gz_m) / (c.points[i + 1].heel_rad - c.points[i].heel_rad);
  const double V = 4800 + 400, dT = 400.0 / 1200.0, T = 4 + dT;
  const double KG = (4800 * 4.0 + 400 * 1.0) / V;
  const double GM_solid = T / 2 + (60.0 * 8000 / 12) / V - KG, fsc = 20.0 * 1000 / 12 / V;
  std::printf("GM fluid %.5f m, solid %.5f m, correction %.5f m (i/V %.5f m)\n", slope, GM_solid, GM_solid - slope, fsc);
  EXPECT_NEAR(GM_solid - slope, fsc, 2e-3 * fsc);
  EXPECT_NEAR(c.summary.displacement_kg, 1025.0 * V, 1e-6 * 1025.0 * V);
}

TEST(Stability, WindHeelingMomentIsTheDragTimesTheLeverToTheLateralResistance) {
  // A deck house on the box barge: a block of side area Ax = Ay = 200 m^2 (plan area 0) with its
  // centre of pressure 10 m above the still water, C_s 1, no height coefficient, rho_air 1.225.
  // Upright, the wind across the heel axis x blows along -y (a x z): drag F = 1/2 rho C_s Ay V^2,
  // lever to the centre of lateral resistance of the underwater box (its centroid, T/2 = 2 m under
  // the water) 10 + 2 = 12 m: HM = F 12 (MODU Code 3.2.2). At 51.44 m/s: F = 324,103 N, HM = 3.889e6 N m.
  const std::string deck =
      "  windage:\n"
      "    air_density: 1.225\n"
      "    height_coefficient: none\n"
      "    items: [{name: deck house, type: block, centre: [0, 0, 10], area: [200, 200, 0], shape_coefficient: 1.0}]\n";
  static io::LoadedCase lc;
  lc = io::load_case_text(BoxBarge::yaml(deck), "barge.yaml");
  auto p = coupling::build_system(lc.system, {.waves = false}).platform;
  ASSERT_TRUE(analysis::has_wind_heeling(lc.system));
  const double V = 51.44, F = 0.5 * 1.225 * 200.0 * V * V;
  const auto hm = analysis::wind_heeling_moment(lc.system, *p, V);
  EXPECT_NEAR(hm(RigidMotion{}, Vec3::UnitX()), F * 12.0, 1e-6 * F * 12.0);
  // The curve and its measures: the wind heel of a wall-sided box, RM(phi) = HM(phi); upright GM
  // 6.33 m, so about HM / (rho g V GM) = 0.0127 rad; the area ratio far above 1.3.
  coupling::StabilityOptions o = fine(40, 0.5);
  const auto cond = analysis::stability_conditions(*p);
  const analysis::GzCurve c = analysis::gz_curve(*p, cond[0], 0.0, o, hm);
  const double small_angle = F * 12.0 / (1025.0 * 9.80665 * 4800.0 * (2.0 + 400.0 / 48.0 - 4.0));
  EXPECT_NEAR(c.summary.wind_heel_rad, small_angle, 0.03 * small_angle);
  EXPECT_TRUE(c.summary.criterion_met);
  EXPECT_GT(c.summary.area_ratio, 1.3);
}
