// The run summary's set-up lines (#26 item 4): the time before the first step, by part, and the
// kinematics table's blocks made during the run. Only the format and the sums are checked (no
// wall-time bounds: a sanitizer build is several times slower).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::run_cli;
using fowt::test::slurp;

const std::string kPlatform = std::string(FOWT_SOURCE_DIR) + "/cases/oc4/irregular_jonswap.yaml";

std::string run(const fs::path& d, const std::string& sets) {
  fs::create_directories(d);
  EXPECT_EQ(WEXITSTATUS(run_cli("run -q " + kPlatform + " -o " + d.string() + " " + sets)), 0);
  return slurp(d / "irregular_jonswap.sum.txt");
}

/// The set-up line's total and the sum of its eight parts (read, stages, waves, build, operating
/// point, equilibrium, channels, start), checked against setup_wall_s.
void check_setup_line(const std::string& sum) {
  std::smatch m;
  const std::regex line(
      R"(setup_wall: ([0-9.]+) s \(read ([0-9.]+), stages ([0-9.]+), waves ([0-9.]+), build ([0-9.]+), )"
      R"(operating point ([0-9.]+), equilibrium ([0-9.]+), channels ([0-9.]+), start ([0-9.]+)\))");
  ASSERT_TRUE(std::regex_search(sum, m, line)) << sum;
  double parts = 0.0;
  for (int k = 2; k <= 9; ++k) parts += std::stod(m[k]);
  EXPECT_NEAR(std::stod(m[1]), parts, 8 * 0.0005 + 1e-12) << "the parts add up to the total (3 decimals each)";
  std::smatch w;
  ASSERT_TRUE(std::regex_search(sum, w, std::regex(R"(\nsetup_wall_s: ([0-9.e+-]+))"))) << sum;
  EXPECT_NEAR(std::stod(w[1]), std::stod(m[1]), 0.0005 + 1e-12);
}

// The platform in its irregular sea, 70 s: a table of 283 samples x 585 points (46 members' strips,
// ends and waterlines) fits in the default 64 MB, made whole at the first look-up (in `start`);
// with a budget of 1 MB it is streamed in blocks of 256 samples (the least a block holds), two of
// them for the run's 283 stored samples.
TEST(SetupSummary, SaysTheSetupByPartAndTheKinematicsBlocks) {
  const fs::path d = fresh_temp_dir("fowt_setup_summary");
  const std::string whole = run(d / "whole", "--set simulation.t_end=70");
  check_setup_line(whole);
  std::smatch m;
  const std::regex blocks(R"(wave_kinematics_wall: (\d+) blocks of (\d+) samples x (\d+) points made during the run in )"
                          R"(([0-9.]+) s, at most ([0-9.]+) MB held)");
  ASSERT_TRUE(std::regex_search(whole, m, blocks)) << whole;
  EXPECT_EQ(m[1], "1");
  const std::size_t points = std::stoul(m[3]);
  EXPECT_GT(points, 100u);
  // t_end + 2 table steps (0.25 s) on the grid, and a guard sample at each end.
  EXPECT_EQ(std::stoul(m[2]), static_cast<std::size_t>(70.5 / 0.25) + 1 + 2);

  const std::string streamed = run(d / "streamed", "--set simulation.t_end=70 --set simulation.wave_table_mb=1");
  check_setup_line(streamed);
  ASSERT_TRUE(std::regex_search(streamed, m, blocks)) << streamed;
  EXPECT_EQ(m[1], "2");
  EXPECT_EQ(m[2], "256");
  EXPECT_EQ(std::stoul(m[3]), points);
  EXPECT_NEAR(std::stod(m[5]), 2.0 * static_cast<double>(points) * (256 + 3) * 8 * 4 / 1e6, 0.05);

  const std::string still = run(d / "still", "--set simulation.t_end=2 --set environment.waves=[]");
  check_setup_line(still);
  EXPECT_NE(still.find("wave_kinematics_wall: summed directly (no table)"), std::string::npos) << still;
  fs::remove_all(d);
}

}  // namespace
