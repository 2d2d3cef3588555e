// The heave-plate study's site cases (cases/heave_plate_study/, issue #9) through the real CLI: a short
// run of design 3 operating with the floating DTU 10 MW (controller dtu10mw_nautilus_floating) against
// the land-based steady state at 10.5 m/s, and a short parked run (feathered, idling).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/openfast_out.hpp"
#include "support/cli.hpp"
#include "support/dtu10mw_reference.hpp"
#include "support/out_stats.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
const std::string kStudy = std::string(FOWT_SOURCE_DIR) + "/cases/heave_plate_study/";

fs::path scratch(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("fowt_hps_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

int run(const std::string& args) {
  const std::string cmd = std::string(FOWT_CLI) + " " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Rotor-disc average of (U(z) / U_hub)^3 for the power law U ~ z^alpha about hub height `hub` over a
// disc of radius R (midpoint rule in r and azimuth): the shear's effect on the power of a rotor
// that averages the cube of the wind.
double shear_power_factor(double alpha, double hub, double R) {
  const int nr = 200, na = 360;
  double s = 0.0, area = 0.0;
  for (int i = 0; i < nr; ++i) {
    const double r = (i + 0.5) * R / nr;
    for (int j = 0; j < na; ++j) {
      const double z = hub + r * std::sin((j + 0.5) * 2.0 * kPi / na);
      s += std::pow(z / hub, 3.0 * alpha) * r;
      area += r;
    }
  }
  return s / area;
}

}  // namespace

// Design 3 operating at the site, 80 s from the static equilibrium (waves ramped in 30 s), means over
// 30-80 s, against the land-based steady state at 10.5 m/s:
//  - aerodynamic power vs Bak et al. 2013 Table 3.5 (tests/support/dtu10mw_reference.hpp): between 8
//    and 11 m/s the table's Ct is constant (0.814), i.e. the rotor runs at constant TSR and Cp, so
//    P(10.5) = P(10) (10.5/10)^3 = 8,435 kW; and vs `fowtsim curve` of the land case at 10.5 m/s;
//  - rotor speed vs that land curve (constant TSR: speed ~ the effective wind);
//  - the floating rotor sees less: its shaft is tilted by 5 deg + the platform's mean pitch, so the
//    wind normal to the disc is U cos(5 deg + pitch) (power by cos^3 relative to the land rotor's
//    cos^3 5 deg), and the sheared wind (alpha 0.14, hub 118.04 m) averages (U/U_hub)^3 over the disc
//    to s < 1 (the land case has no shear). Expected P = P_land c^3 s, speed = speed_land (c^3 s)^(1/3),
//    c = cos(5 deg + pitch) / cos 5 deg. Tolerances: power 3 %, speed 1 % (waves and the platform's
//    motion, the 50 s window), pitch 0 below rated (< 0.05 deg).
TEST(HeavePlateSiteRuns, OperationalMeansNearTheLandSteadyState) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build covers these code paths in shorter tests)";
  const fs::path dir = scratch("op");
  ASSERT_EQ(run("curve " + std::string(FOWT_SOURCE_DIR) + "/cases/dtu10mw_fixed/steady_8mps.yaml --wind 10.5:10.5:1 -o " +
                dir.string()),
            0);
  std::ifstream csv(dir / "steady_8mps_curve.csv");
  std::vector<double> land;
  for (std::string line; std::getline(csv, line);) {
    if (line.empty() || line[0] == '#' || std::isalpha(static_cast<unsigned char>(line[0]))) continue;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) land.push_back(std::stod(c));
  }
  ASSERT_GE(land.size(), 5u);  // wind, rpm, pitch, GenPwr, RotPwr, ...
  const double land_rpm = land[1], land_pitch = land[2], land_rotpwr = land[4];
  ASSERT_EQ(run("run " + kStudy + "design3_operational.yaml -o " + dir.string() + " --quiet --set simulation.t_end=80"), 0);
  const auto t = fowt::io::read_openfast_out((dir / "design3_operational.out").string());
  const double rpm = fowt::test::mean_after(t, "RotSpeed", 30.0), pitch = fowt::test::mean_after(t, "BldPitch1", 30.0);
  const double pwr = fowt::test::mean_after(t, "RotPwr", 30.0), ptfm_pitch = fowt::test::mean_after(t, "PtfmPitch", 30.0);
  const double table = fowt::test::dtu10mw_table35(10.0).aero_power_kW * std::pow(1.05, 3);
  const double c = std::cos((5.0 + ptfm_pitch) * kPi / 180.0) / std::cos(5.0 * kPi / 180.0);
  const double s = shear_power_factor(0.14, 118.04, 89.15);
  const double f = c * c * c * s;
  std::printf("design 3 operating: %.3f rpm, pitch %.3f deg, RotPwr %.1f kW, platform pitch %.2f deg; land 10.5 m/s: %.3f rpm, "
              "%.2f deg, %.1f kW (Table 3.5: %.1f kW); tilt c^3 %.4f, shear %.4f\n",
              rpm, pitch, pwr, ptfm_pitch, land_rpm, land_pitch, land_rotpwr, table, c * c * c, s);
  EXPECT_GT(ptfm_pitch, 2.0);  // the thrust pitches the platform (the correction matters)
  EXPECT_NEAR(pwr, table * f, 0.03 * table * f);
  EXPECT_NEAR(pwr, land_rotpwr * f, 0.03 * land_rotpwr * f);
  EXPECT_NEAR(rpm, land_rpm * std::cbrt(f), 0.01 * land_rpm);
  EXPECT_NEAR(pitch, land_pitch, 0.05);
}

// Design 3 parked at the site, 80 s: completes, blades at 90 deg, no power, the idling rotor nearly
// still (|mean| < 0.5 rpm), a small rotor thrust (the feathered blades' drag: < 50 kN against 1.4 MN
// operating), the platform upright on average (|pitch| < 1 deg: no thrust moment).
TEST(HeavePlateSiteRuns, ParkedRunCompletes) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build covers these code paths in shorter tests)";
  const fs::path dir = scratch("parked");
  ASSERT_EQ(run("run " + kStudy + "design3_parked.yaml -o " + dir.string() + " --quiet --set simulation.t_end=80"), 0);
  const auto t = fowt::io::read_openfast_out((dir / "design3_parked.out").string());
  ASSERT_GT(t.columns[0].back(), 79.9);
  EXPECT_NEAR(fowt::test::mean_after(t, "BldPitch1", 0.0), 90.0, 1e-9);
  EXPECT_EQ(fowt::test::mean_after(t, "GenPwr", 0.0), 0.0);
  EXPECT_LT(std::abs(fowt::test::mean_after(t, "RotSpeed", 30.0)), 0.5);
  EXPECT_LT(std::abs(fowt::test::mean_after(t, "RotThrust", 30.0)), 50.0);
  EXPECT_LT(std::abs(fowt::test::mean_after(t, "PtfmPitch", 30.0)), 1.0);
}

// The grid study's base (site_screening.yaml: design 3 with the DTU 10 MW operating at the site) with
// a thinner, smaller heave plate (20 m x 14 % of h), the fairleads fixed to the structure as the grid
// study has them. The operating rotor's loads (iterated BEM, averaged over azimuths) carry a noise of
// tens of N that once stalled the static equilibrium (exit 3, "did not converge": residual 53 N); it
// converges on the Newton step now (docs/coupling.md). Reference: the generator solves the draft for
// the system's mass plus the lines' vertical pull at rest (design3_platform.yaml), so the moored
// system floats at the tide, heave +3.5 m; the thrust's moment and the upwind line's extra pull move
// it by about a decimetre (< 0.2 m), and it pitches downwind (0-6 deg).
TEST(HeavePlateSiteRuns, ScreeningEquilibriumOfAThinPlateDesignConverges) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "Release build only (the sanitizer build runs the equilibrium with a rotor in shorter tests)";
  const fs::path dir = scratch("screen");
  const std::string set = " --set platform.semi.offset_columns.base.diameter=20"
                          " --set platform.semi.offset_columns.base.height_fraction=0.14"
                          " --set 'platform.semi.fairleads={above_keel: 12.2}'";
  const fs::path log_file = dir / "linear.log";
  const int status = fowt::test::run_cli("linear " + kStudy + "site_screening.yaml -o " + dir.string() + set, "",
                                         log_file.string());
  const std::string log = fowt::test::slurp(log_file);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;
  double heave = NAN, pitch = NAN;
  const auto at = log.find("Equilibrium (calm water");
  ASSERT_NE(at, std::string::npos) << log;
  std::sscanf(log.c_str() + log.find("heave", at), "heave %lf", &heave);
  std::sscanf(log.c_str() + log.find("pitch", at), "pitch %lf", &pitch);
  EXPECT_NEAR(heave, 3.5, 0.2) << log;
  EXPECT_GT(pitch, 0.0) << log;
  EXPECT_LT(pitch, 6.0) << log;
}
