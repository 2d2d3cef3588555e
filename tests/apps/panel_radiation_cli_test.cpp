// `fowtsim panel MESH.gdf --omega LIST -o DIR/NAME` (apps/cmd_panel.cpp): the radiation solve
// written as WAMIT's .1, .3 and .hst, read back by the repo's own WAMIT readers
// (io/wamit_first_order.hpp), which the potential-flow hull uses.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "io/wamit_first_order.hpp"
#include "panel/gdf_file.hpp"
#include "panel/mesh_generation.hpp"
#include "panel/radiation.hpp"
#include "support/cli.hpp"

namespace fowt {
namespace {

TEST(PanelRadiationCli, WritesWamitFilesTheReadersRead) {
  const auto dir = std::filesystem::temp_directory_path() / "fowt_panel_radiation_cli";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  panel::GdfFile g;
  g.title = "hemisphere R = 2, quarter";
  g.ulen = 2.0;  // WAMIT's length scale: the files' values are made non-dimensional with it
  g.gravity = 9.81;
  g.mesh = panel::symmetric_part(panel::hemisphere(2.0, 2.0 * 2.0 * kPi / 20), true, true);
  const std::string gdf = (dir / "hemi.gdf").string();
  panel::write_gdf(gdf, g);
  const std::string base = (dir / "wamit" / "hemi").string();
  const int rc = test::run_cli_split("panel " + gdf + " --rho 1025 --omega 1.0:2.0:0.5 --headings 0,90 -o " + base, out, err);
  ASSERT_EQ(WEXITSTATUS(rc), 0) << test::slurp(err);
  const hydro::RadiationCoefficients r = io::read_wamit_radiation(base + ".1", 2.0, 1025.0, 9.81);
  ASSERT_EQ(r.omega_rads.size(), 3u);
  EXPECT_NEAR(r.omega_rads[0], 1.0, 1e-6);  // PER = 2 pi / omega, written to 7 digits
  EXPECT_NEAR(r.omega_rads[2], 2.0, 1e-6);
  EXPECT_TRUE(r.has_zero && r.has_infinite);
  // The same solve in the test: the file holds it to its 7 significant digits.
  const panel::RadiationResult s = panel::solve_radiation(g.mesh, {1.0, 1.5, 2.0}, {1025.0, 9.81, Vec3::Zero(), {0.0, kPi / 2}});
  for (std::size_t k = 0; k < 3; ++k) {
    const double a = s.added_mass[k].cwiseAbs().maxCoeff(), b = s.damping[k].cwiseAbs().maxCoeff();
    EXPECT_LT((r.added_mass[k] - s.added_mass[k]).cwiseAbs().maxCoeff(), 2e-6 * a) << k;
    EXPECT_LT((r.damping[k] - s.damping[k]).cwiseAbs().maxCoeff(), 2e-6 * b) << k;
  }
  // The exciting force (.3): both headings, every frequency, to the file's 7 digits.
  const hydro::ExcitationCoefficients x = io::read_wamit_excitation(base + ".3", 2.0, 1025.0, 9.81);
  ASSERT_EQ(x.heading_rad.size(), 2u);
  EXPECT_NEAR(x.heading_rad[1], kPi / 2, 1e-6);
  for (std::size_t h = 0; h < 2; ++h)
    for (std::size_t k = 0; k < 3; ++k) {
      const double big = s.excitation[k][h].cwiseAbs().maxCoeff();
      EXPECT_LT((x.at(h, k) - s.excitation[k][h]).cwiseAbs().maxCoeff(), 2e-6 * big) << h << " " << k;
    }
  // The hydrostatics: C33 = rho g pi R^2 (the 20-gon's area inscribed in the waterline circle,
  // 20/2 R^2 sin(2 pi / 20), is 1.6 % less); C44 = C55 = rho g (pi R^4 / 4 + V zb) = 0, the
  // buoyancy acting through the hemisphere's centre (V zb = -(2/3 pi R^3)(3R/8)).
  const hydro::HydrostaticCoefficients h = io::read_wamit_hydrostatics(base + ".hst", 2.0, 1025.0, 9.81);
  const double c33 = 1025.0 * 9.81 * kPi * 4.0;
  EXPECT_NEAR(h.stiffness(2, 2), c33 * 10.0 * std::sin(2.0 * kPi / 20) / kPi, 0.002 * c33);
  EXPECT_LT(std::abs(h.stiffness(3, 3)), 0.02 * c33 * 4.0);
  EXPECT_LT(std::abs(h.stiffness(4, 4)), 0.02 * c33 * 4.0);
  // Bad --omega: exit 2 naming the option.
  EXPECT_EQ(WEXITSTATUS(test::run_cli_split("panel " + gdf + " --omega 1:0.5:0.1 -o " + base, out, err)), 2);
  EXPECT_NE(test::slurp(err).find("--omega"), std::string::npos) << test::slurp(err);
  EXPECT_EQ(WEXITSTATUS(test::run_cli_split("panel " + gdf + " -o " + base, out, err)), 2);
  std::filesystem::remove_all(dir);
}

TEST(PanelRadiationCli, FiniteDepthAndLid) {
  // --depth H --lid: the solve of finite depth with the irregular-frequency lid, as the library's;
  // the .1 of finite depth has no zero-frequency rows (PER = -1), its infinite-frequency rows the
  // bottom's images. Bad --depth: exit 2 naming it.
  const auto dir = std::filesystem::temp_directory_path() / "fowt_panel_depth_cli";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "out.txt").string(), err = (dir / "err.txt").string();
  panel::GdfFile g;
  g.title = "hemisphere R = 1, quarter";
  g.ulen = 1.0;
  g.gravity = 9.81;
  g.mesh = panel::symmetric_part(panel::hemisphere(1.0, 2.0 * kPi / 12), true, true);
  const std::string gdf = (dir / "hemi.gdf").string();
  panel::write_gdf(gdf, g);
  const std::string base = (dir / "hemi").string();
  const int rc = test::run_cli_split("panel " + gdf + " --omega 3.0 --headings 0 --depth 3 --lid -o " + base, out, err);
  ASSERT_EQ(WEXITSTATUS(rc), 0) << test::slurp(err);
  EXPECT_NE(test::slurp(out).find("depth 3"), std::string::npos) << test::slurp(out);
  const hydro::RadiationCoefficients r = io::read_wamit_radiation(base + ".1", 1.0, 1025.0, 9.81);
  EXPECT_FALSE(r.has_zero);
  EXPECT_TRUE(r.has_infinite);
  panel::RadiationOptions o{1025.0, 9.81, Vec3::Zero(), {0.0}};
  o.depth = 3.0;
  o.irregular_lid = true;
  const panel::RadiationResult s = panel::solve_radiation(g.mesh, {3.0}, o);
  EXPECT_LT((r.added_mass[0] - s.added_mass[0]).cwiseAbs().maxCoeff(), 2e-6 * s.added_mass[0].cwiseAbs().maxCoeff());
  EXPECT_LT((r.damping[0] - s.damping[0]).cwiseAbs().maxCoeff(), 2e-6 * s.damping[0].cwiseAbs().maxCoeff());
  for (const char* bad : {"0", "x"}) {
    EXPECT_EQ(WEXITSTATUS(test::run_cli_split("panel " + gdf + " --omega 1 --depth " + bad, out, err)), 2) << bad;
    EXPECT_NE(test::slurp(err).find("--depth"), std::string::npos) << test::slurp(err);
  }
  // The hemisphere reaches z = -1 m: a depth of 0.5 m puts it below the sea bed.
  EXPECT_EQ(WEXITSTATUS(test::run_cli_split("panel " + gdf + " --omega 1 --depth 0.5", out, err)), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fowt
