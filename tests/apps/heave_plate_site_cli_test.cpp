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

// Design 3 parked at the site (JONSWAP Hs 5 m, Tp 10.5 s): its upper pontoons (1.6 m, axis 1.8 m
// above the SWL) are awash on most crests. Hydro's strip model once switched a horizontal member's
// whole added mass and drag on and off as the surface crossed its axis, and took the waterline
// cap's -rho g eta A_wp off its buoyancy as on a column (2 MN down per 70 m pontoon under a 2 m
// crest): a 1 mm change of the start grew by a factor of ten every 20 s, to half a metre of heave
// and a degree of pitch by 150 s (and the same hull in a 4 m regular wave stopped with a Newton
// failure). A damped system driven by the same wave forgets its start (the free response decays;
// e.g. Meirovitch, Elements of Vibration Analysis, ch. 3): a 1 mm heave offset at the start is
// smaller still after 100 s (it is 4e-4 m now; it was 3e-2 m and 3e-2 deg of pitch then).
TEST(HeavePlateSiteRuns, ParkedRunForgetsItsStart) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (tests/hydro/near_surface_member_test.cpp covers the code)";
  const fs::path dir = scratch("forget");
  const std::string base = "run " + kStudy + "design3_parked.yaml --quiet --set simulation.t_end=110";
  ASSERT_EQ(run(base + " -o " + (dir / "a").string()), 0);
  ASSERT_EQ(run(base + " -o " + (dir / "b").string() + " --set simulation.initial.heave=0.001"), 0);
  const auto a = fowt::io::read_openfast_out((dir / "a" / "design3_parked.out").string());
  const auto b = fowt::io::read_openfast_out((dir / "b" / "design3_parked.out").string());
  ASSERT_GT(a.columns[0].back(), 109.9);
  ASSERT_EQ(a.columns[0].size(), b.columns[0].size());
  const auto& t = a.columns[0];
  const auto& ha = a.columns[static_cast<std::size_t>(a.index("PtfmHeave"))];
  const auto& hb = b.columns[static_cast<std::size_t>(b.index("PtfmHeave"))];
  const auto& pa = a.columns[static_cast<std::size_t>(a.index("PtfmPitch"))];
  const auto& pb = b.columns[static_cast<std::size_t>(b.index("PtfmPitch"))];
  double dh = 0.0, dp = 0.0, range = 0.0, lo = 1e9;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 100.0) {
      dh = std::max(dh, std::abs(ha[k] - hb[k]));
      dp = std::max(dp, std::abs(pa[k] - pb[k]));
      lo = std::min(lo, ha[k]);
      range = std::max(range, ha[k] - lo);
    }
  EXPECT_GT(range, 0.1);  // the sea does move it
  EXPECT_LT(dh, 1e-3);    // [m] the start offset has not grown
  EXPECT_LT(dp, 1e-2);    // [deg]
  fs::remove_all(dir);
}

// `fowtsim stability` of a platform in a tide (design 5 at the site, +3.5 m; its columns stand only
// 1.49 m above the water): a free-floating hull's hydrostatics do not depend on where the still-water
// level is (translation invariance of the hydrostatic pressure -rho g (z - level)), so its stability
// table is the one at mean sea level. The solver once
// started at the hull's z = 0 under the tide, found no waterline there and reported no equilibrium.
TEST(HeavePlateSiteRuns, StabilityInATideIsTheStabilityAtMeanSeaLevel) {
  const fs::path dir = scratch("tide");
  std::vector<std::vector<std::string>> rows[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / std::to_string(k);
    const std::string set = k == 0 ? " --set 'environment={water_depth: 200, mean_water_level: 0}'" : "";
    ASSERT_EQ(run("stability " + kStudy + "design5_parked.yaml -o " + out.string() + set), 0);
    std::ifstream f(out / "design5_parked_stability.csv");
    for (std::string line; std::getline(f, line);) {
      if (line.empty() || line[0] == '#' || line.rfind("condition", 0) == 0) continue;
      std::vector<std::string> r;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) r.push_back(c);
      rows[k].push_back(r);
    }
  }
  ASSERT_EQ(rows[0].size(), 2u);
  ASSERT_EQ(rows[1].size(), rows[0].size());
  for (std::size_t i = 0; i < rows[0].size(); ++i)
    for (int col : {2, 3, 8}) {  // displacement, GM, vanishing angle
      const double a = std::stod(rows[0][i][static_cast<std::size_t>(col)]);
      EXPECT_NEAR(std::stod(rows[1][i][static_cast<std::size_t>(col)]), a, 1e-4 * std::abs(a)) << i << " " << col;
    }
  fs::remove_all(dir);
}

// The static equilibrium's load continuation (coupling/static_equilibrium.cpp) on the two designs
// of the grid whose operating equilibrium Newton once missed. The thrust's moment pitches a moored
// semi downwind (+x here), so a physical operating equilibrium has pitch >= 0; where the column tops
// reach the waterline first, the platform carries only part of the thrust and the run must say so.
// 24 m x 6 %: a full-load Newton step from the unloaded pose once landed on an upwind root at
// -12.8 deg with a column top under water. Design 5 (1.49 m freeboard): Newton wandered for 50
// iterations and stopped with a residual of 897 kN "in heave". Now both say how much of the loads
// the platform carries on the branch from the unloaded pose, at a downwind pitch.
TEST(HeavePlateSiteRuns, LowFreeboardDesignsReportTheLoadTheyCarry) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "Release build only (the sanitizer build runs the equilibrium with a rotor in shorter tests)";
  const fs::path dir = scratch("carry");
  const std::string designs[2] = {
      "linear " + kStudy + "site_screening.yaml --set platform.semi.offset_columns.base.diameter=24"
          " --set platform.semi.offset_columns.base.height_fraction=0.06 --set 'platform.semi.fairleads={above_keel: 12.2}'",
      "run " + kStudy + "design5_operational.yaml --set simulation.t_end=1"};
  for (int k = 0; k < 2; ++k) {
    const fs::path log_file = dir / ("log" + std::to_string(k));
    const int status = fowt::test::run_cli(designs[k] + " -o " + dir.string(), "", log_file.string());
    const std::string log = fowt::test::slurp(log_file);
    ASSERT_TRUE(WIFEXITED(status)) << log;
    EXPECT_EQ(WEXITSTATUS(status), 3) << log;  // a numerical failure, with its message
    const auto at = log.find("the last found carries ");
    ASSERT_NE(at, std::string::npos) << log;
    double percent = NAN, pitch = NAN;
    std::sscanf(log.c_str() + at, "the last found carries %lf", &percent);
    std::sscanf(log.c_str() + log.find("pitch", at), "pitch %lf", &pitch);
    EXPECT_GT(percent, 0.0) << log;
    EXPECT_LT(percent, 100.0) << log;
    EXPECT_GE(pitch, 0.0) << log;  // downwind, on the branch from the unloaded pose
  }
  fs::remove_all(dir);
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
