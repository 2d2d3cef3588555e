// The damage cases through the CLI, as a user runs them (issue #8): a capsize ends the run cleanly
// (exit 0, the events table and the summary name it, the rows so far are kept); `fowtsim stability`
// writes both conditions, and its intact GM of the twin hull equals the box-formula value of
// cases/twin_hull/twin_hull_platform.yaml (GM_T = KB + BM_T - KG = 2.300 m, GM_L = 3.425 m).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;

int run(const std::string& a) { return fowt::test::run_cli(a); }
using fowt::test::slurp;
fs::path temp_dir(const std::string& name) {
  const fs::path d = fowt::test::fresh_temp_dir(name);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(FloodingCli, CapsizeEndsTheRunCleanlyWithItsEvents) {
  const fs::path dir = temp_dir("fowt_capsize_");
  const std::string kase = std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/damage/flood_1500t_line_break.yaml";
  ASSERT_EQ(run("run " + kase + " -o " + dir.string() + " --quiet --set simulation.t_end=400"), 0);
  const std::string ev = slurp(dir / "flood_1500t_line_break.events.csv");
  EXPECT_EQ(ev.rfind("time_s,kind,detail\n", 0), 0u) << ev;
  EXPECT_NE(ev.find(",damage,"), std::string::npos) << ev;
  EXPECT_NE(ev.find(",line_break,"), std::string::npos) << ev;
  EXPECT_NE(ev.find(",capsize,"), std::string::npos) << ev;
  const std::string sum = slurp(dir / "flood_1500t_line_break.sum.txt");
  EXPECT_NE(sum.find("ended_by:"), std::string::npos) << sum;
  // The rows up to the capsize are kept, and the run stopped there (before t_end).
  const std::string out = slurp(dir / "flood_1500t_line_break.out");
  std::istringstream lines(out);
  std::string line, last;
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  const double t_last = std::strtod(last.c_str(), nullptr);
  EXPECT_GT(t_last, 150.0);
  EXPECT_LT(t_last, 400.0);
}

TEST(FloodingCli, StabilityWritesBothConditionsAndTheIntactGm) {
  const fs::path dir = temp_dir("fowt_stab_");
  const std::string kase = std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/damage/flood_column_head_seas.yaml";
  ASSERT_EQ(run("stability " + kase + " -o " + dir.string()), 0);
  std::ifstream f(dir / "flood_column_head_seas_stability.csv");
  std::string line;
  double gm_t = 0, gm_l = 0;
  bool damaged = false;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("condition", 0) == 0) continue;
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    ASSERT_GE(c.size(), 4u);
    if (c[0] == "intact" && c[1] == "0") gm_t = std::stod(c[3]);
    if (c[0] == "intact" && c[1] == "90") gm_l = std::stod(c[3]);
    damaged = damaged || c[0] == "damaged";
  }
  EXPECT_TRUE(damaged);
  // GZ slope over the first 1 deg: within 0.2 % of the upright GM (the wall-sided term is 1e-4 there).
  EXPECT_NEAR(gm_t, 2.300, 0.005);
  EXPECT_NEAR(gm_l, 3.425, 0.007);
  EXPECT_TRUE(fs::exists(dir / "flood_column_head_seas_stability_gz.csv"));
  // The console line gives every angle its value, or says why there is none (issue #21 item 4:
  // it printed "vanishing  deg" where GZ stayed positive to the curve's end).
  ASSERT_EQ(WEXITSTATUS(fowt::test::run_cli("stability " + kase + " -o " + dir.string(), "", (dir / "log").string())), 0);
  const std::string log = slurp(dir / "log");
  EXPECT_EQ(log.find("vanishing  deg"), std::string::npos) << log;
  EXPECT_EQ(log.find("vanishing nan"), std::string::npos) << log;
  EXPECT_NE(log.find("vanishing beyond "), std::string::npos) << log;  // the damaged semi at 45 deg: GZ > 0 to 27 deg
  EXPECT_EQ(WEXITSTATUS(run("stability")), 2);
  EXPECT_EQ(WEXITSTATUS(run("stability " + kase + " --bogus")), 2);
}
