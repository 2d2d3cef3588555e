// Resource limits (issue #25 item 6): what a run will cost is known before it starts; an output
// that cannot fit its folder's free space is refused with the estimate (exit 2, nothing simulated),
// and a very large sea or step count is warned about. The estimate is checked against the file a
// short run writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "analysis/run_estimate.hpp"
#include "io/case_file.hpp"
#include "support/cli.hpp"

namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::run_cli;
using fowt::test::slurp;

namespace {
const std::string kCase = std::string(FOWT_SOURCE_DIR) + "/cases/oc4/irregular_jonswap.yaml";
}

TEST(ResourceEstimate, OutputSizeMatchesTheFileARunWrites) {
  const fs::path d = fresh_temp_dir("fowt_estimate");
  fs::create_directories(d);
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + kCase + " -q -o " + d.string() + " --set simulation.t_end=20")), 0);
  const double actual = static_cast<double>(fs::file_size(d / "irregular_jonswap.out"));
  const fowt::io::LoadedCase c = fowt::io::load_case(kCase, {"simulation.t_end=20"});
  // 20 channels in the case's outputs list (Time included).
  const fowt::analysis::RunEstimate e = fowt::analysis::estimate_run(c.system, c.system.out.channels.size());
  EXPECT_EQ(e.steps, 400.0);  // 20 s / 0.05 s
  EXPECT_EQ(e.rows, 201.0);   // every second step (outputs.decimation: 2) and t = 0
  // The rows are the file but for its header (a few hundred bytes): within 2 %.
  EXPECT_NEAR(e.output_bytes / actual, 1.0, 0.02) << e.output_bytes << " vs " << actual;
  fs::remove_all(d);
}

TEST(ResourceEstimate, AnOutputPastTheFreeSpaceIsRefusedBeforeTheRun) {
  const fs::path d = fresh_temp_dir("fowt_estimate_big");
  fs::create_directories(d);
  // t_end 1e12 s at dt 0.05 s: 2e13 rows of 20 channels, some 6e15 bytes (6 PB).
  const int rc = run_cli("run " + kCase + " -q -o " + d.string() + " --set simulation.t_end=1e12", "", (d / "log").string());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string log = slurp(d / "log");
  EXPECT_NE(log.find("the output would take about"), std::string::npos) << log;
  EXPECT_NE(log.find(" PB ("), std::string::npos) << log;
  EXPECT_NE(log.find("free: shorten simulation.t_end"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d / "irregular_jonswap.out"));
  fs::remove_all(d);
}

TEST(ResourceEstimate, CheckSaysTheCostAndWarnsOfAHugeSea) {
  const fs::path d = fresh_temp_dir("fowt_estimate_check");
  fs::create_directories(d);
  ASSERT_EQ(WEXITSTATUS(run_cli("check " + kCase, "", (d / "log").string())), 0);
  EXPECT_NE(slurp(d / "log").find("a run: 7.2e+04 steps"), std::string::npos) << slurp(d / "log");  // 3600 s / 0.05 s
  // cutoff_hz up to 50 Hz at a 3600 s repeat period: (50 - 0.03) Hz x 3600 s = 179 892 components.
  ASSERT_EQ(WEXITSTATUS(run_cli("check " + kCase + " --set 'environment.waves.0.cutoff_hz=[0.03, 50]'", "", (d / "log").string())), 0);
  const std::string log = slurp(d / "log");
  EXPECT_NE(log.find("wave components: the kinematics set-up grows"), std::string::npos) << log;
  fs::remove_all(d);
}

// A binary output is written whole at the end, its rows held in memory until then: float64 per value
// (io/openfast_binary_write.cpp). t_end 1e8 s at dt 0.05 s, every second step: 1e9 rows of 20
// channels, 8 bytes each = 1.6e11 bytes (160 GB), past any machine this suite runs on (the test
// reads the machine's memory and skips on one with more).
TEST(ResourceEstimate, ABinaryOutputPastTheMachinesMemoryIsRefusedBeforeTheRun) {
  const double ram = fowt::analysis::physical_memory_bytes();
  if (!(ram > 0.0) || ram > 1.0e11) GTEST_SKIP() << "physical memory " << ram << " bytes";
  const fowt::io::LoadedCase c = fowt::io::load_case(kCase, {"simulation.t_end=1e8", "outputs.format=binary"});
  const fowt::analysis::RunEstimate e = fowt::analysis::estimate_run(c.system, c.system.out.channels.size());
  EXPECT_DOUBLE_EQ(e.memory_bytes, (1e9 + 1.0) * 20 * 8.0);
  // The text .out of the same run holds nothing: rows are written as they come.
  const fowt::io::LoadedCase t = fowt::io::load_case(kCase, {"simulation.t_end=1e8"});
  EXPECT_EQ(fowt::analysis::estimate_run(t.system, t.system.out.channels.size()).memory_bytes, 0.0);
  const fs::path d = fresh_temp_dir("fowt_estimate_memory");
  fs::create_directories(d);
  const int rc = run_cli("run " + kCase + " -q -o " + d.string() + " --set simulation.t_end=1e8 --set outputs.format=binary", "",
                         (d / "log").string());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  const std::string log = slurp(d / "log");
  EXPECT_NE(log.find("the run would need about 160 GB of memory"), std::string::npos) << log;
  EXPECT_NE(log.find("outputs.format: text writes the rows as they come"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d / "irregular_jonswap.outb"));
  fs::remove_all(d);
}
