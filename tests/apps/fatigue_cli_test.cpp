// `fowtsim fatigue`: the CLI on records written here, whose DELs are known in closed form, and its
// bad-input errors (exit 2, naming the option or the file). The independent four-point count of
// random histories is tests/post/fatigue_reference.py (ctest Post.FatigueAgainstFourPointCount).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::read_csv_table;
using fowt::test::run_cli;
using fowt::test::slurp;

/// A .out of triangle loads of period 8 s, amplitude `a` (Fx) and 2a (My), sampled at 1 Hz over 200 s.
fs::path write_triangle(const fs::path& dir, const std::string& name, double a) {
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream f(p);
  f << "triangle loads\n\nTime\tFx\tMy\n(s)\t(kN)\t(kN-m)\n";
  const double tri[8] = {0, 0.5, 1, 0.5, 0, -0.5, -1, -0.5};
  for (int k = 0; k <= 200; ++k) f << k << "\t" << a * tri[k % 8] << "\t" << 2 * a * tri[k % 8] << "\n";
  return p;
}

TEST(FatigueCli, TriangleLoadsGiveTheirClosedFormDels) {
  // 25 periods between +-a, from 0 up to the first crest (t = 2 s) and from the last trough
  // (t = 198 s) up to 0 at t = 200 s: the reversals 0, a, -a, ..., -a, 0 have the ranges a, 49 times
  // 2a, a; each a half cycle (ASTM E1049-85 5.4.4), so 24.5 cycles of 2a and 1 of a, 25.5 in all.
  // DEL over N_eq = 200 (1 Hz x 200 s): ((24.5 (2a)^m + a^m) / 200)^(1/m).
  const fs::path d = fresh_temp_dir("fowt_fatigue_cli");
  const fs::path run = write_triangle(d, "tri.out", 3.0);
  ASSERT_EQ(WEXITSTATUS(run_cli("fatigue " + run.string() + " --m 3,4 -o " + (d / "f.csv").string())), 0);
  const auto t = read_csv_table(d / "f.csv");
  ASSERT_EQ(t.rows.size(), 4u);  // Fx and My, m = 3 and 4
  for (std::size_t r = 0; r < 4; ++r) {
    const double a = t.at(r, "channel") == "Fx" ? 3.0 : 6.0, m = t.num(r, "m");
    EXPECT_EQ(t.num(r, "duration_s"), 200.0);
    EXPECT_EQ(t.num(r, "cycles"), 25.5);
    const double ref = std::pow((24.5 * std::pow(2 * a, m) + std::pow(a, m)) / 200.0, 1.0 / m);
    EXPECT_NEAR(t.num(r, "del") / ref, 1.0, 1e-9) << t.at(r, "channel") << " m = " << m;
  }
  // --neq 1: the DEL is the m-norm of the ranges themselves.
  ASSERT_EQ(WEXITSTATUS(run_cli("fatigue " + run.string() + " -c Fx --m 4 --neq 1 -o " + (d / "n.csv").string())), 0);
  const auto n = read_csv_table(d / "n.csv");
  ASSERT_EQ(n.rows.size(), 1u);
  EXPECT_NEAR(n.num(0, "del") / std::pow(24.5 * std::pow(6.0, 4) + std::pow(3.0, 4), 0.25), 1.0, 1e-9);
  fs::remove_all(d);
}

TEST(FatigueCli, LifetimeDelWeighsTheRecords) {
  // Two records (amplitudes 1 and 2), weights 0.8 and 0.2: MLife's lifetime DEL over f_eq T_life
  // is (0.8 DEL_1^m + 0.2 DEL_2^m)^(1/m) with each DEL_j over f_eq T_j (post/fatigue.hpp).
  const fs::path d = fresh_temp_dir("fowt_fatigue_life");
  const fs::path r1 = write_triangle(d, "a.out", 1.0), r2 = write_triangle(d, "b.out", 2.0);
  ASSERT_EQ(WEXITSTATUS(run_cli("fatigue " + r1.string() + " " + r2.string() + " -c Fx --m 4 --weights 0.8,0.2 -o " +
                                (d / "l.csv").string())),
            0);
  const auto t = read_csv_table(d / "l.csv");
  ASSERT_EQ(t.rows.size(), 3u);
  ASSERT_EQ(t.at(2, "record"), "lifetime");
  const double d1 = t.num(0, "del"), d2 = t.num(1, "del");
  EXPECT_NEAR(d2 / d1, 2.0, 1e-9);  // the same history scaled by 2
  EXPECT_NEAR(t.num(2, "del"), std::pow(0.8 * std::pow(d1, 4) + 0.2 * std::pow(d2, 4), 0.25), 1e-9 * d1);
  EXPECT_NEAR(t.num(2, "n_eq"), 20 * 365.25 * 86400.0, 1.0);
  fs::remove_all(d);
}

TEST(FatigueCli, BadInputIsExitTwoNamingTheProblem) {
  const fs::path d = fresh_temp_dir("fowt_fatigue_bad");
  const fs::path run = write_triangle(d, "tri.out", 1.0);
  const fs::path log = d / "log";
  struct Case {
    std::string args, says;
  };
  const Case cases[] = {
      {"fatigue " + (d / "missing.out").string(), "missing.out"},
      {"fatigue " + run.string() + " -c Fz", "no channel 'Fz'"},
      {"fatigue " + run.string() + " --m 0", "--m"},
      {"fatigue " + run.string() + " --m three", "--m"},
      {"fatigue " + run.string() + " --neq -5", "--neq"},
      {"fatigue " + run.string() + " --neq 5 --feq 2", "--neq or --feq"},
      {"fatigue " + run.string() + " --weights 0.5,0.5", "--weights has 2 value(s) for 1 record(s)"},
      {"fatigue " + run.string() + " --life-years 20", "--life-years goes with --weights"},
      {"fatigue " + run.string() + " --start 300", "window"},
      {"fatigue", "runs is required"},
  };
  for (const Case& c : cases) {
    const int st = run_cli(c.args, "", log.string());
    EXPECT_EQ(WEXITSTATUS(st), 2) << c.args << "\n" << slurp(log);
    EXPECT_NE(slurp(log).find(c.says), std::string::npos) << c.args << "\n" << slurp(log);
  }
  fs::remove_all(d);
}

}  // namespace
