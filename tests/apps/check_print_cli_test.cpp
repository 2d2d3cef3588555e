// `fowtsim check CASE --print`: the case as read, written back as one YAML case, is the same model:
// run from its own folder it gives the original case's rows to the last digit written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support/cli.hpp"

namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::run_cli;
using fowt::test::slurp;

namespace {

/// Runs CASE and its resolved form for `t_end` s; the rows of both.
void expect_same_run(const std::string& rel, const std::string& t_end) {
  SCOPED_TRACE(rel);
  const fs::path c = fs::path(FOWT_SOURCE_DIR) / rel;
  const std::string stem = c.stem().string();
  const fs::path d = fresh_temp_dir("fowt_print_" + stem);
  fs::create_directories(d / "a");
  fs::create_directories(d / "b");
  const std::string set = " --set simulation.t_end=" + t_end + " -q";
  ASSERT_EQ(WEXITSTATUS(run_cli("check " + c.string() + " --print -o " + d.string(), "", (d / "log").string())), 0)
      << slurp(d / "log");
  const fs::path y = d / (stem + ".resolved.yaml");
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + y.string() + " -o " + (d / "b").string() + set, "", (d / "log").string())), 0)
      << slurp(d / "log");
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + c.string() + " -o " + (d / "a").string() + set)), 0);
  const std::string ra = fowt::test::out_rows(d / "a" / (stem + ".out"));
  EXPECT_GT(ra.size(), 500u);
  EXPECT_EQ(fowt::test::out_rows(d / "b" / (stem + ".resolved.out")), ra);
  fs::remove_all(d);
}

}  // namespace

// The coupled and turbulent cases are Release-only (long set-ups); the sanitizer build runs the others.
TEST(CheckPrint, CoupledTurbineInWaves) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long set-up: Release build only";
  expect_same_run("cases/oc4_5mw/rated_jonswap.yaml", "3");
}
TEST(CheckPrint, GeneratedSemiParked) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long set-up: Release build only";
  expect_same_run("cases/heave_plate_study/design1_parked.yaml", "3");
}
TEST(CheckPrint, TurbulentWindGenerated) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long set-up: Release build only";
  expect_same_run("cases/nrel5mw_fixed/turbulent_12mps_ntm_b.yaml", "2");
}
TEST(CheckPrint, LumpedLines) { expect_same_run("cases/oc4/free_decay_surge_lumped.yaml", "3"); }
TEST(CheckPrint, Flooding) { expect_same_run("cases/oc4/flood_offset_column.yaml", "3"); }

TEST(CheckPrint, ToStandardOutputWithItsHeader) {
  const fs::path d = fresh_temp_dir("fowt_print_stdout");
  fs::create_directories(d);
  const fs::path c = fs::path(FOWT_SOURCE_DIR) / "cases" / "oc4" / "free_decay_heave.yaml";
  ASSERT_EQ(WEXITSTATUS(fowt::test::run_cli_split("check " + c.string() + " --print --set simulation.t_end=50",
                                                  (d / "out").string(), (d / "err").string())),
            0);
  const std::string y = slurp(d / "out");
  EXPECT_EQ(y.rfind("# fowtsim ", 0), 0u) << y.substr(0, 300);
  EXPECT_NE(y.find("valid (22 hull members"), std::string::npos);
  EXPECT_NE(y.find("# --set simulation.t_end=50"), std::string::npos);
  EXPECT_NE(y.find("t_end: 50"), std::string::npos);
  fs::remove_all(d);
}
