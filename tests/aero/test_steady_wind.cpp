// Steady wind: power-law shear against the closed form, direction and upflow rotations, the
// surface, and input checks.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/steady_wind.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

namespace fowt::aero {
namespace {

SteadyWindParams base() {
  SteadyWindParams p;
  p.speed_ms = 11.4;
  p.reference_height_m = 90.0;
  p.shear_exponent = 0.14;
  return p;
}

TEST(SteadyWind, PowerLawShearMatchesClosedForm) {
  // U(h) = U_ref (h / h_ref)^alpha (IEC 61400-1 ed.3 6.3.1.2; InflowWind PLExp).
  const SteadyWind w(base());
  for (double z : {1.0, 10.0, 30.0, 63.0, 90.0, 126.5, 150.0}) {
    const Vec3 v = w.velocity(0.0, Vec3(3.0, -7.0, z));
    EXPECT_NEAR(v.x(), 11.4 * std::pow(z / 90.0, 0.14), 1e-12) << "z = " << z;
    EXPECT_EQ(v.y(), 0.0);
    EXPECT_EQ(v.z(), 0.0);
  }
  EXPECT_DOUBLE_EQ(w.velocity(0.0, Vec3(0, 0, 90.0)).x(), 11.4);  // reference height: U_ref exactly
  EXPECT_DOUBLE_EQ(w.reference_speed(), 11.4);
}

TEST(SteadyWind, ZeroExponentIsUniform) {
  SteadyWindParams p = base();
  p.shear_exponent = 0.0;
  const SteadyWind w(p);
  EXPECT_DOUBLE_EQ(w.velocity(0.0, Vec3(0, 0, 0.01)).x(), 11.4);
  EXPECT_DOUBLE_EQ(w.velocity(0.0, Vec3(0, 0, 300.0)).x(), 11.4);
}

TEST(SteadyWind, ZeroAtAndBelowTheSurfaceNoNaN) {
  // h <= 0: zero wind (InflowWind returns zero for z <= 0), never NaN from (h/h_ref)^alpha.
  const SteadyWind w(base());
  for (double z : {0.0, -1e-12, -5.0, -200.0}) {
    const Vec3 v = w.velocity(0.0, Vec3(0, 0, z));
    EXPECT_TRUE(v.allFinite());
    EXPECT_EQ(v.norm(), 0.0);
  }
  // Continuous at the surface with alpha > 0: U(1 mm) ~ 11.4 (1e-3/90)^0.14.
  EXPECT_NEAR(w.velocity(0.0, Vec3(0, 0, 1e-3)).x(), 11.4 * std::pow(1e-3 / 90.0, 0.14), 1e-12);
}

TEST(SteadyWind, HeightsFromAGivenSurfaceLevel) {
  // surface_level_m shifts the height origin: h = z - surface.
  SteadyWindParams p = base();
  p.surface_level_m = 2.5;
  const SteadyWind w(p);
  EXPECT_NEAR(w.velocity(0.0, Vec3(0, 0, 92.5)).x(), 11.4, 1e-12);
  EXPECT_NEAR(w.velocity(0.0, Vec3(0, 0, 42.5)).x(), 11.4 * std::pow(40.0 / 90.0, 0.14), 1e-12);
  EXPECT_EQ(w.velocity(0.0, Vec3(0, 0, 2.0)).norm(), 0.0);
}

TEST(SteadyWind, DirectionRotatesCounterClockwiseAboutZ) {
  // Closed form: V = U [cos(beta), sin(beta), 0]; beta counter-clockwise from +x (docs/conventions.md).
  SteadyWindParams p = base();
  p.shear_exponent = 0.0;
  for (double deg : {0.0, 30.0, 90.0, -45.0, 180.0}) {
    p.direction_rad = deg * kDegToRad;
    const Vec3 v = SteadyWind(p).velocity(0.0, Vec3(0, 0, 50.0));
    EXPECT_NEAR(v.x(), 11.4 * std::cos(deg * kDegToRad), 1e-12);
    EXPECT_NEAR(v.y(), 11.4 * std::sin(deg * kDegToRad), 1e-12);
    EXPECT_NEAR(v.z(), 0.0, 1e-15);
    EXPECT_NEAR(v.norm(), 11.4, 1e-12);  // a rotation keeps the speed
  }
}

TEST(SteadyWind, UpflowTiltsTheFlowUpwards) {
  // InflowWind VFlowAng: V1' = cos(theta) V1, Vz = sin(theta) V1 (no vertical input speed),
  // then rotated by the direction: [cos(theta) cos(beta), cos(theta) sin(beta), sin(theta)] U.
  SteadyWindParams p = base();
  p.shear_exponent = 0.0;
  p.upflow_rad = 8.0 * kDegToRad;
  p.direction_rad = 20.0 * kDegToRad;
  const Vec3 v = SteadyWind(p).velocity(0.0, Vec3(0, 0, 90.0));
  const double c = std::cos(p.upflow_rad), s = std::sin(p.upflow_rad);
  EXPECT_NEAR(v.x(), 11.4 * c * std::cos(p.direction_rad), 1e-12);
  EXPECT_NEAR(v.y(), 11.4 * c * std::sin(p.direction_rad), 1e-12);
  EXPECT_NEAR(v.z(), 11.4 * s, 1e-12);
  EXPECT_GT(v.z(), 0.0);
}

TEST(SteadyWind, IndependentOfHorizontalPosition) {
  const SteadyWind w(base());
  EXPECT_EQ(w.velocity(1.0, Vec3(0, 0, 70.0)), w.velocity(1.0, Vec3(-500.0, 321.0, 70.0)));
}

TEST(SteadyWind, RejectsBadInput) {
  SteadyWindParams p = base();
  p.speed_ms = -1.0;
  EXPECT_THROW(SteadyWind{p}, InputError);
  p = base();
  p.reference_height_m = 0.0;
  EXPECT_THROW(SteadyWind{p}, InputError);
  p = base();
  p.shear_exponent = -0.1;
  EXPECT_THROW(SteadyWind{p}, InputError);
  p = base();
  p.upflow_rad = 0.5 * kPi;
  EXPECT_THROW(SteadyWind{p}, InputError);
  try {
    p = base();
    p.speed_ms = std::nan("");
    SteadyWind w(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wind.speed_mps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fowt::aero
