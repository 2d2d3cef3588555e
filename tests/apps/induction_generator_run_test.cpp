// `rotor.generator` (control/induction_generator.hpp) in a run: the NREL 5 MW rotor on the land
// tower in a steady 11 m/s wind with a simple induction generator on the grid instead of a torque
// controller (synchronous 1164 rpm on the high-speed shaft, rated slip 1 %, rated torque 43094 N m,
// pull-out ratio 2), pitch held at 0. Every row's GenTq is the law of its GenSpeed,
// T = 43094 / (0.01 x 121.894 rad/s) x (Omega_gen - 121.894 rad/s) = 35354 N m s/rad x slip, and
// GenPwr = 0.944 T Omega_gen; the rotor settles where the aerodynamic torque is N T (its
// acceleration small after 4 s, the generator's time constant J / (N^2 k) = 0.13 s).
// And the case keys' errors (exit 2, file, line, key path).
#include <gtest/gtest.h>

#include <cmath>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/openfast_out.hpp"
#include "support/cli.hpp"

namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::run_cli;
using fowt::test::slurp;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string case_text(const std::string& generator, const std::string& extra_rotor = "") {
  const std::string t = std::string(FOWT_SOURCE_DIR) + "/turbines/nrel5mw/";
  std::string af;
  for (const char* a : {"Cylinder1", "Cylinder2", "DU40_A17", "DU35_A17", "DU30_A17", "DU25_A17", "DU21_A17", "NACA64_A17"})
    af += std::string(af.empty() ? "" : ", ") + t + "Airfoils/" + a + ".dat";
  return "fowtsim: 1\n"
         "title: NREL 5 MW on land, an induction generator on the grid\n"
         "environment: {water_depth: 50}\n"
         "wind: {type: steady, speed_mps: 11, reference_height_m: 90, shear_exponent: 0}\n"
         "tower: " + t + "tower_land.yaml\n"
         "rotor:\n"
         "  blade: " + t + "NRELOffshrBsline5MW_AeroDyn_blade.dat\n"
         "  airfoils: [" + af + "]\n"
         "  drivetrain: {gearbox_ratio: 97, generator_inertia: 534.116, generator_efficiency: 0.944}\n"
         "  generator: " + generator + "\n" + extra_rotor +
         "  initial: {rotor_speed_rpm: 12, pitch_deg: 0}\n"
         "simulation: {dt: 0.025, t_end: 4}\n"
         "outputs: {channels: [Time, RotSpeed, GenSpeed, GenTq, GenPwr, RotTorq]}\n";
}

}  // namespace

TEST(InductionGeneratorRun, TorqueIsTheLawOfTheSpeed) {
  const fs::path d = fresh_temp_dir("fowt_sig_run");
  fs::create_directories(d);
  std::ofstream(d / "sig.yaml")
      << case_text("{type: simple_induction, synchronous_speed_rpm: 1164, rated_slip_percent: 1, rated_torque: 43094, pullout_ratio: 2}");
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + (d / "sig.yaml").string() + " -o " + d.string() + " -q", "", (d / "log").string())), 0)
      << slurp(d / "log");
  const fowt::io::OutTable t = fowt::io::read_openfast_out((d / "sig.out").string());
  const int ig = t.index("GenSpeed"), iq = t.index("GenTq"), ip = t.index("GenPwr"), ia = t.index("RotTorq");
  ASSERT_TRUE(ig > 0 && iq > 0 && ip > 0 && ia > 0);
  const double sync = 1164.0 * 2.0 * kPi / 60.0, k = 43094.0 / (0.01 * sync);
  const std::size_t n = t.columns[0].size();
  ASSERT_GT(n, 100u);
  for (std::size_t r = 0; r < n; ++r) {
    const double w = t.columns[static_cast<std::size_t>(ig)][r] * 2.0 * kPi / 60.0;
    const double q = t.columns[static_cast<std::size_t>(iq)][r] * 1e3;  // kN-m -> N m
    // the .out's 8 digits of GenSpeed (5e-5 rpm) are 0.2 N m of torque
    EXPECT_NEAR(q, k * (w - sync), 0.5) << "row " << r;
    EXPECT_NEAR(t.columns[static_cast<std::size_t>(ip)][r] * 1e3, 0.944 * q * w, 1e-6 * std::abs(q * w) + 1.0) << "row " << r;
  }
  // Settled: the aerodynamic torque (RotTorq, LSS) balances the generator's, N T, within 1 %; the
  // slip is below the pull-out (2 %) and above zero (generating).
  const double q_end = t.columns[static_cast<std::size_t>(iq)][n - 1], a_end = t.columns[static_cast<std::size_t>(ia)][n - 1];
  EXPECT_NEAR(a_end, 97.0 * q_end, 0.01 * a_end);
  const double slip = t.columns[static_cast<std::size_t>(ig)][n - 1] / 1164.0 - 1.0;
  EXPECT_GT(slip, 0.0);
  EXPECT_LT(slip, 0.02);
  fs::remove_all(d);
}

struct BadGenerator {
  const char* name;
  const char* generator;
  const char* extra;
  const char* expect;
};
class InductionGeneratorBadCase : public ::testing::TestWithParam<BadGenerator> {};
TEST_P(InductionGeneratorBadCase, Exit2NamingTheKey) {
  const BadGenerator& b = GetParam();
  const fs::path d = fresh_temp_dir(std::string("fowt_sig_bad_") + b.name);
  fs::create_directories(d);
  std::ofstream(d / "bad.yaml") << case_text(b.generator, b.extra);
  EXPECT_EQ(WEXITSTATUS(run_cli("check " + (d / "bad.yaml").string(), "", (d / "log").string())), 2);
  const std::string log = slurp(d / "log");
  EXPECT_NE(log.find(b.expect), std::string::npos) << log;
  EXPECT_NE(log.find("bad.yaml:"), std::string::npos) << log;
  fs::remove_all(d);
}
INSTANTIATE_TEST_SUITE_P(
    Keys, InductionGeneratorBadCase,
    ::testing::Values(
        BadGenerator{"controller", "{type: simple_induction, synchronous_speed_rpm: 1164, rated_slip_percent: 1, rated_torque: 43094, pullout_ratio: 2}",
                     "  controller: {type: baseline, preset: nrel5mw_land}\n", "a generator on the grid sets the torque itself"},
        BadGenerator{"poles", "{type: thevenin, line_frequency_hz: 60, poles: 3, stator_resistance: 0.002, rotor_resistance: 0.002, line_voltage: 690, "
                              "stator_leakage_reactance: 0.03, rotor_leakage_reactance: 0.03, magnetizing_reactance: 1}",
                     "", "rotor.generator.poles: expected an even number > 0"},
        BadGenerator{"pullout", "{type: simple_induction, synchronous_speed_rpm: 1164, rated_slip_percent: 1, rated_torque: 43094, pullout_ratio: 0.5}",
                     "", "rotor.generator.pullout_ratio: expected >= 1"},
        BadGenerator{"type", "{type: doubly_fed}", "", "rotor.generator.type"}),
    [](const ::testing::TestParamInfo<BadGenerator>& i) { return std::string(i.param.name); });
