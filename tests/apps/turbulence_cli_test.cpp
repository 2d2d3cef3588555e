// `fowtsim turbulence` and `wind: {type: turbulent}` through the real command line: a TurbSim
// deck (data/turbsim/90m_12mps_twr.inp, made small) and a case to .bts, read back by fowtsim's
// reader; the same seed gives the same file; a run in generated turbulence; bad inputs exit 2
// naming the file and key.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/openfast_out.hpp"
#include "io/turbsim_bts.hpp"
#include "support/cli.hpp"

namespace fs = std::filesystem;
using fowt::test::run_cli_split;
using fowt::test::slurp;

namespace {

const std::string kSrc = FOWT_SOURCE_DIR;
const std::string kInp = std::string(FOWT_REFERENCE_DIR) + "/turbsim/90m_12mps_twr.inp";
const std::string kCase = kSrc + "/cases/nrel5mw_fixed/turbulent_12mps_ntm_b.yaml";

int code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

/// The 5 MW deck with some lines replaced (a smaller grid, a shorter time: the test stays fast).
std::string deck(const fs::path& dir, const std::string& name, std::vector<std::pair<std::string, std::string>> edits) {
  std::string t = slurp(kInp);
  for (const auto& [from, to] : edits) {
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
  }
  const fs::path p = dir / name;
  std::ofstream(p) << t;
  return p.string();
}

const std::vector<std::pair<std::string, std::string>> kSmall = {{"         31   NumGrid_Z", "          5   NumGrid_Z"},
                                                                  {"         31   NumGrid_Y", "          5   NumGrid_Y"},
                                                                  {"        630   AnalysisTime", "         30   AnalysisTime"},
                                                                  {"         60   UsableTime", "         10   UsableTime"}};

TEST(TurbulenceCli, TurbSimDeckToBtsReadBack) {
  const fs::path dir = fowt::test::fresh_temp_dir("turb_cli_inp");
  fs::create_directories(dir);
  const std::string inp = deck(dir, "small.inp", kSmall);
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string bts = (dir / "small.bts").string();
  ASSERT_EQ(code(run_cli_split("turbulence " + inp + " -o " + bts, out, err)), 0) << slurp(err);
  // The keys fowtsim does not use, listed once, on one line.
  const std::string e = slurp(err);
  EXPECT_NE(e.find("not used by fowtsim: Echo, RandSeed2,"), std::string::npos) << e;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  const fowt::io::TurbSimFile f = fowt::io::read_turbsim_bts(bts);
  // The deck's grid: 5 x 5 over 145 m (dz 36.25 m) centred on the 90 m hub: bottom 17.5 m, and
  // the tower line (WrADTWR True) from there down by dz while above the surface: 1 point.
  EXPECT_EQ(f.header.id, 8);
  EXPECT_EQ(f.header.ny, 5);
  EXPECT_EQ(f.header.nz, 5);
  EXPECT_EQ(f.header.n_tower, 1);
  EXPECT_DOUBLE_EQ(f.header.z_bottom_m, 17.5);
  EXPECT_DOUBLE_EQ(f.header.dz_m, 36.25);
  EXPECT_FLOAT_EQ(static_cast<float>(f.header.hub_speed_ms), 12.0f);
  EXPECT_EQ(f.header.nt, 600);  // 30 s / 0.05 s (AnalysisTime 30 >= 10 + 145/12)
  EXPECT_NE(f.header.description.find("seed 13428"), std::string::npos) << f.header.description;
  EXPECT_NE(slurp(out).find("wrote " + bts), std::string::npos);
  // The same deck again: the same bytes; another seed: another field.
  const std::string again = (dir / "again.bts").string(), other = (dir / "other.bts").string();
  ASSERT_EQ(code(run_cli_split("turbulence " + inp + " -o " + again, out, err)), 0);
  EXPECT_EQ(slurp(bts), slurp(again));
  ASSERT_EQ(code(run_cli_split("turbulence " + inp + " --seed 5 -o " + other, out, err)), 0);
  EXPECT_NE(slurp(bts), slurp(other));
}

TEST(TurbulenceCli, CaseFieldToBtsAndARunInIt) {
  const fs::path dir = fowt::test::fresh_temp_dir("turb_cli_case");
  fs::create_directories(dir);
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string bts = (dir / "case.bts").string();
  const std::string small = " --set wind.grid.ny=7 --set wind.grid.nz=7 --set simulation.t_end=4";
  ASSERT_EQ(code(run_cli_split("turbulence " + kCase + small + " -o " + bts, out, err)), 0) << slurp(err);
  const fowt::io::TurbSimFile f = fowt::io::read_turbsim_bts(bts);
  // Defaults from the NREL 5 MW: hub 90 m (tower 87.6 m + the apex), grid 2.3 R = 144.9 m square,
  // tower points (the case has a tower), 4 s + 144.9 / 12 s of field.
  EXPECT_NEAR(f.header.hub_height_m, 90.0, 0.1);
  EXPECT_NEAR(f.header.dy_m * 6, 144.9, 1e-3);
  EXPECT_EQ(f.header.n_tower, 1);  // bottom 17.55 m, dz 24.15 m (7 rows): only the bottom-centre grid point
  EXPECT_NEAR(f.header.z_bottom_m, 90.0 - 144.9 / 2, 0.1);
  EXPECT_GE(f.header.nt * f.header.dt_s, 4.0 + 144.9 / 12.0 - 1e-6);
  // A run in that wind (the field built in memory, no file).
  ASSERT_EQ(code(run_cli_split("run " + kCase + small + " -o " + dir.string(), out, err)), 0) << slurp(err);
  const fowt::io::OutTable o = fowt::io::read_openfast_out((dir / "turbulent_12mps_ntm_b.out").string());
  ASSERT_GE(o.index("Wind1VelX"), 0);
  const std::vector<double>& u = o.columns[o.index("Wind1VelX")];
  double lo = 1e9, hi = -1e9;
  for (double v : u) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_GT(hi - lo, 0.5);  // turbulent, sigma_u ~ 2 m/s
  EXPECT_GT(lo, 4.0);
  EXPECT_LT(hi, 20.0);
}

TEST(TurbulenceCli, BadInputsExitTwoNamingTheFileAndKey) {
  const fs::path dir = fowt::test::fresh_temp_dir("turb_cli_bad");
  fs::create_directories(dir);
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  const std::string bts = (dir / "x.bts").string();
  struct Bad {
    std::string args, needle;
  };
  const std::string bad_inp = deck(dir, "vkm.inp", {{"\"IECKAI\"      TurbModel", "\"IECVKM\"      TurbModel"}});
  const Bad bad[] = {
      {"turbulence " + kCase + " --set wind.speed_mps=-3 -o " + bts, "wind.speed_mps: must be > 0"},
      {"turbulence " + kCase + " --set wind.grid.ny=1 -o " + bts, "wind.grid.ny"},
      {"turbulence " + kCase + " --set wind.turbulence_class=D -o " + bts, "wind.turbulence_class"},
      {"run " + kCase + " --set wind.turbulence_class=D -o " + dir.string(), "wind.turbulence_class"},
      {"turbulence " + bad_inp + " -o " + bts, "vkm.inp:31: TurbModel: 'IECVKM' is not supported"},
      {"turbulence " + kCase, "-o FILE.bts is required"},
      {"turbulence " + kCase + " --seed x -o " + bts, "--seed expects a whole number"},
  };
  for (const Bad& b : bad) {
    EXPECT_EQ(code(run_cli_split(b.args, out, err)), 2) << b.args << "\n" << slurp(err);
    EXPECT_NE(slurp(err).find(b.needle), std::string::npos) << b.args << "\n" << slurp(err);
  }
  EXPECT_FALSE(fs::exists(bts));
}

}  // namespace
