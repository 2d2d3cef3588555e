// fowtsim import / run DECK.fst / check DECK.fst on the r-test deck 5MW_OC4Semi_WSt_WavesWN
// (data/openfast_r_test/): the imported case run gives the same rows as the deck run in memory;
// refused decks exit 2 naming file, line and key; the run summary says what was approximated.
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

const fs::path kFst = fs::path(FOWT_REFERENCE_DIR) / "openfast_r_test" / "5MW_OC4Semi_WSt_WavesWN" / "5MW_OC4Semi_WSt_WavesWN.fst";
const std::string kAllow = "--allow rigid_blades,rigid_drivetrain,fixed_yaw,quasi_steady_airfoils,excitation_state_space,first_order_waves";

}  // namespace

TEST(ImportCli, ImportThenRunEqualsRunOfTheDeck) {
  const fs::path d = fresh_temp_dir("fowt_import_rt");
  fs::create_directories(d / "a");
  fs::create_directories(d / "b");
  const std::string set = " --set simulation.t_end=2 -q";
  ASSERT_EQ(WEXITSTATUS(run_cli("import " + kFst.string() + " -o " + (d / "case.yaml").string() + " " + kAllow)), 0);
  const std::string y = slurp(d / "case.yaml");
  EXPECT_NE(y.find("# 5MW_OC4Semi_WSt_WavesWN.fst:6 TMax"), std::string::npos);
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + (d / "case.yaml").string() + " -o " + (d / "a").string() + set)), 0);
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + kFst.string() + " -o " + (d / "b").string() + set + " " + kAllow)), 0);
  const std::string ra = fowt::test::out_rows(d / "a" / "case.out"), rb = fowt::test::out_rows(d / "b" / "5MW_OC4Semi_WSt_WavesWN.out");
  EXPECT_GT(ra.size(), 1000u);
  EXPECT_EQ(ra, rb);
  const std::string sum = slurp(d / "b" / "5MW_OC4Semi_WSt_WavesWN.sum.txt");
  EXPECT_NE(sum.find("approximated: rigid_blades: NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat:8 FlapDOF1 = True"), std::string::npos) << sum;
  fs::remove_all(d);
}

TEST(ImportCli, CheckDeck) {
  const fs::path d = fresh_temp_dir("fowt_import_ck");
  fs::create_directories(d);
  EXPECT_EQ(WEXITSTATUS(run_cli("check " + kFst.string() + " " + kAllow, "", (d / "log").string())), 0) << slurp(d / "log");
  EXPECT_NE(slurp(d / "log").find("valid (25 hull members"), std::string::npos) << slurp(d / "log");
  fs::remove_all(d);
}

TEST(ImportCli, RefusedWithoutTheFlagsExit2) {
  const fs::path d = fresh_temp_dir("fowt_import_rf");
  fs::create_directories(d);
  EXPECT_EQ(WEXITSTATUS(run_cli("run " + kFst.string() + " -o " + d.string(), "", (d / "log").string())), 2);
  const std::string log = slurp(d / "log");
  // ElastoDyn's blade DOFs are no approximation since fowtsim has the elastic blades (they import
  // as rotor.blades: {model: elastic}; tests/io/openfast_deck_test.cpp); the drivetrain's is.
  EXPECT_EQ(log.find("FlapDOF1"), std::string::npos) << log;
  EXPECT_NE(log.find("NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat:12 DrTrDOF"), std::string::npos) << log;
  EXPECT_NE(log.find("--allow rigid_drivetrain"), std::string::npos) << log;
  EXPECT_EQ(WEXITSTATUS(run_cli("import " + kFst.string() + " -o " + (d / "c.yaml").string() + " --allow wobbly", "", (d / "log2").string())), 2);
  EXPECT_NE(slurp(d / "log2").find("--allow wobbly: unknown approximation"), std::string::npos);
  EXPECT_EQ(WEXITSTATUS(run_cli("import " + kFst.string() + " --hydro panels " + kAllow, "", (d / "log3").string())), 2);
  EXPECT_EQ(WEXITSTATUS(run_cli("import /nonexistent/x.fst", "", (d / "log4").string())), 2);
  EXPECT_NE(slurp(d / "log4").find("/nonexistent/x.fst"), std::string::npos);
  fs::remove_all(d);
}

TEST(ImportCli, CheckPrintOfADeckRunsAsTheDeck) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build runs the shorter CheckPrint tests)";
  // `check DECK.fst --print -o DIR` writes the imported case resolved; run from DIR it gives the
  // deck's own rows (the same model, its data files found from DIR).
  const fs::path d = fresh_temp_dir("fowt_import_pr");
  fs::create_directories(d / "a");
  fs::create_directories(d / "b");
  const std::string set = " --set simulation.t_end=2 -q";
  ASSERT_EQ(WEXITSTATUS(run_cli("check " + kFst.string() + " --print -o " + d.string() + " " + kAllow)), 0);
  const fs::path y = d / "5MW_OC4Semi_WSt_WavesWN.resolved.yaml";
  ASSERT_TRUE(fs::exists(y));
  EXPECT_NE(slurp(y).find("# default"), std::string::npos);
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + y.string() + " -o " + (d / "a").string() + set, "", (d / "log").string())), 0)
      << slurp(d / "log");
  ASSERT_EQ(WEXITSTATUS(run_cli("run " + kFst.string() + " -o " + (d / "b").string() + set + " " + kAllow)), 0);
  const std::string ra = fowt::test::out_rows(d / "a" / "5MW_OC4Semi_WSt_WavesWN.resolved.out");
  EXPECT_GT(ra.size(), 1000u);
  EXPECT_EQ(ra, fowt::test::out_rows(d / "b" / "5MW_OC4Semi_WSt_WavesWN.out"));
  fs::remove_all(d);
}
