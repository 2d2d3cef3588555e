// The OpenFAST r-test linearisation decks run by fowtsim as they are (data/openfast_r_test/, copied
// from OpenFAST/r-test dev @ cc0bb3b), against the baselines OpenFAST wrote (their `.outb`):
// `fowtsim run DECK.fst --allow rigid_blades,rigid_drivetrain,fixed_yaw,rotor_as_mass`, then
// `fowtsim compare BASELINE RUN` over the whole run (5 s for the OC4 semi, 2 s for the OC3 spar).
// Both start from rest at the undisplaced pose in still water, which is not their equilibrium: what
// the baselines show is the platform settling, mm and hundredths of a degree in these seconds.
//
// The figures measured (README "The linearisation decks against their baselines", where each
// difference is explained) are beside the assertions; the bands hold them with a margin of about
// half the measured deviation again. Without a rotor in fowtsim (CompAero 0: rotor_as_mass) there
// is no spin and no azimuth-dependent load: sway, roll and yaw stay at zero where OpenFAST's
// spinning, flexible rotor moves them by 1e-4 m and 1e-4 deg; asserted as such.
#include <gtest/gtest.h>

#include <cmath>
#include <sys/wait.h>

#include <filesystem>
#include <string>

#include "io/output_table.hpp"
#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;
using fowt::test::read_csv_table;

const fs::path kDir = fs::path(FOWT_REFERENCE_DIR) / "openfast_r_test";

struct DeckRun {
  fowt::test::CsvTable t;
  fowt::io::OutTable ref, run;
  std::size_t row(const std::string& ch) const {
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.at(r, "channel") == ch) return r;
    ADD_FAILURE() << "no row " << ch;
    return 0;
  }
  double get(const std::string& ch, const std::string& col) const { return t.num(row(ch), col); }
  /// The last value of a channel of the baseline / the run.
  static double last(const fowt::io::OutTable& o, const std::string& ch) {
    const int i = o.index(ch);
    EXPECT_GE(i, 0) << ch;
    return i < 0 ? NAN : o.columns[static_cast<std::size_t>(i)].back();
  }
};

DeckRun run_deck(const std::string& deck) {
  const fs::path out = fowt::test::fresh_temp_dir("fowt_rtest_lin_" + deck);
  fs::create_directories(out);
  const fs::path fst = kDir / deck / (deck + ".fst");
  const int rc = fowt::test::run_cli("run " + fst.string() + " -o " + out.string() + " --allow rigid_blades,rigid_drivetrain,fixed_yaw,rotor_as_mass", "",
                                     (out / "run.log").string());
  EXPECT_EQ(WEXITSTATUS(rc), 0) << fowt::test::slurp(out / "run.log");
  const fs::path base = kDir / deck / (deck + ".outb"), mine = out / (deck + ".out");
  EXPECT_EQ(WEXITSTATUS(fowt::test::run_cli("compare " + base.string() + " " + mine.string() + " -o " + (out / "compare.csv").string())), 0);
  DeckRun r{read_csv_table(out / "compare.csv"), fowt::io::read_output_table(base.string()), fowt::io::read_output_table(mine.string())};
  fs::remove_all(out);
  return r;
}

}  // namespace

TEST(RtestLinearBaseline, Oc4SemiSettlesAsOpenFast) {
  const DeckRun c = run_deck("5MW_OC4Semi_Linear");
  // Surge: mean -3.226 mm (OpenFAST) / -2.901 mm (fowtsim), r 0.9958; at 5 s -9.376 / -9.417 mm.
  EXPECT_GT(c.get("PtfmSurge", "correlation"), 0.99);
  EXPECT_NEAR(c.get("PtfmSurge", "mean_run"), -0.0032255, 0.0005);
  EXPECT_NEAR(DeckRun::last(c.run, "PtfmSurge"), -0.009376, 0.0005);
  // Heave: mean -4.095 / -4.400 mm, r 0.99995; at 5 s -10.93 / -11.66 mm. The +7 % of its size is
  // not explained (README): only its shape (the correlation) is asserted, not a bound on its size
  // set after measuring it.
  EXPECT_GT(c.get("PtfmHeave", "correlation"), 0.999);
  // Pitch: mean -0.01781 / -0.01672 deg, r 0.9987; at 5 s -0.05119 / -0.05108 deg.
  EXPECT_GT(c.get("PtfmPitch", "correlation"), 0.995);
  EXPECT_NEAR(DeckRun::last(c.run, "PtfmPitch"), -0.051191, 0.003);
  // MAP++'s lines (T[k] matched with FAIRTENk): line 2, anchored at 180 deg, slackens with the
  // surge to -x: mean 1,107,077 / 1,107,085 N, std 190.8 / 193.1 N, r 0.9978; the other two hold
  // 1,107,291 / 1,107,279 N and 1,107,289 / 1,107,279 N; the anchors 650,969 / 650,980 N (line 2).
  EXPECT_GT(c.get("T[2]", "correlation"), 0.99);
  EXPECT_NEAR(c.get("T[2]", "mean_run"), 1107076.67, 30.0);
  EXPECT_NEAR(c.get("T[2]", "std_run"), 190.78, 30.0);
  EXPECT_NEAR(c.get("T[1]", "mean_run"), 1107290.93, 30.0);
  EXPECT_NEAR(c.get("T[3]", "mean_run"), 1107289.22, 30.0);
  EXPECT_GT(c.get("T_a[2]", "correlation"), 0.99);
  EXPECT_NEAR(c.get("T_a[2]", "mean_run"), 650968.89, 40.0);
  // Without the spinning rotor: OpenFAST's roll std 2.53e-4 deg, sway 8.8e-5 m, yaw 2.6e-4 deg;
  // fowtsim's stay at rounding level (the approximation rotor_as_mass, not a model's error).
  EXPECT_NEAR(c.get("PtfmRoll", "std_ref"), 2.53e-4, 0.2e-4);
  EXPECT_LT(c.get("PtfmRoll", "std_run"), 1e-6);
  EXPECT_LT(c.get("PtfmSway", "std_run"), 1e-6);
}

TEST(RtestLinearBaseline, Oc3SparSettlesAsOpenFast) {
  const DeckRun c = run_deck("5MW_OC3Spar_Linear");
  // 2 s: surge r 0.908, at 2 s -5.44 / -7.12 mm; pitch r 0.923, at 2 s -0.00459 / -0.00583 deg;
  // heave r 0.960, at 2 s +1.74 / +0.92 mm; fairlead 1: mean 911,095 / 911,084 N.
  EXPECT_GT(c.get("PtfmSurge", "correlation"), 0.85);
  EXPECT_NEAR(DeckRun::last(c.run, "PtfmSurge"), -0.005436, 0.0025);
  EXPECT_GT(c.get("PtfmPitch", "correlation"), 0.85);
  EXPECT_NEAR(DeckRun::last(c.run, "PtfmPitch"), -0.0045856, 0.002);
  EXPECT_GT(c.get("PtfmHeave", "correlation"), 0.9);
  EXPECT_NEAR(DeckRun::last(c.run, "PtfmHeave"), 0.0017393, 0.0012);
  EXPECT_NEAR(c.get("T[1]", "mean_run"), 911094.66, 30.0);
}
