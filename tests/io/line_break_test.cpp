// Issue #3, line failure: after a break, the platform's mean offset moves to the new equilibrium
// predicted by the remaining lines' restoring curve. OC4 semi held against a steady force of
// 4e5 N towards -x (a preload, as a mean wind thrust would be), surge only, heavily damped so it
// settles (damping 1.2e6 N s/m, about critical near the new equilibrium); the up-force line (line 2, anchor at -x) breaks at 50 s. Reference: the surge offset
// where the two remaining lines' horizontal force (the quasi-static catenary, checked against
// Irvine's equations and the OC4 stiffness in tests/mooring/) balances the 4e5 N, found by
// bisection here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "mooring/quasi_static_mooring.hpp"
#include "support/capture_sink.hpp"
#include "support/oc4_mooring.hpp"

using namespace fowt;
namespace fs = std::filesystem;


TEST(LineBreak, MeanOffsetMovesToTheRemainingLinesEquilibrium) {
  const fs::path dir = fs::temp_directory_path() / ("fowt_break_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path src = fs::path(FOWT_SOURCE_DIR) / "cases" / "oc4";
  const double F = 4.0e5;
  std::ofstream(dir / "break.yaml")
      << "fowtsim: 1\n"
         "environment: {water_depth: 200}\n"
         "platform:\n"
         "  masses: [{name: p, mass: 1.4073e7, cog: [0, 0, -9.9], inertia: [1e10, 1e10, 1.2e10]}]\n"
         "  hull:\n"
         "    members: [{name: c, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 29.78, cd: 0, ca: 0}]\n"
         "  additional:\n"
         "    preload: [-" << F << ", 0, 0, 0, 0, 0]\n"
         "    damping: [[1.2e6,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]\n"
         "mooring:\n"
         "  model: quasi_static\n"
         "  seabed_friction: 1.0\n"
         "  line_types: [{name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}]\n"
         "  lines:\n"
         "    - {name: line1, type: chain, anchor: [418.8, 725.383, -200], fairlead: [20.434, 35.393, -14], length: 835.35}\n"
         "    - {name: line2, type: chain, anchor: [-837.6, 0, -200], fairlead: [-40.868, 0, -14], length: 835.35, break_time: 50}\n"
         "    - {name: line3, type: chain, anchor: [418.8, -725.383, -200], fairlead: [20.434, -35.393, -14], length: 835.35}\n"
         "simulation: {dt: 0.1, t_end: 1500, dofs: [surge], initial: {surge: -5}}\n"
         "outputs: {channels: [Time, PtfmSurge, FAIRTEN1, FAIRTEN2, LINEBRK2]}\n";
  const io::LoadedCase lc = io::load_case((dir / "break.yaml").string());
  analysis::Simulation sim(lc.system);
  test::CaptureSink out;
  const analysis::RunSummary sum = sim.run(out);
  ASSERT_EQ(sum.events.size(), 1u);
  EXPECT_NE(sum.events[0].find("line 2 broke"), std::string::npos) << sum.events[0];

  // Reference equilibrium with lines 1 and 3 only: Fx_moor(x) = F (the preload pushes to -x).
  const auto all = test::oc4_lines();  // lines 1 and 3 are the two that remain
  mooring::QuasiStaticMooring two({all[0], all[2]}, test::oc4_env());
  auto residual = [&](double x) {
    RigidMotion b;
    b.position_m = Vec3(x, 0, 0);  // surge only, as the run (dofs: [surge])
    return two.loads(0.0, b).force_N.x() - F;
  };
  double lo = 0.0, hi = 100.0;  // residual(lo) > 0 (taut lines pull hard), residual(hi) < 0 (slackened)
  ASSERT_GT(residual(lo), 0.0);
  ASSERT_LT(residual(hi), 0.0);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  const double x_ref = 0.5 * (lo + hi);
  const double x_end = out.rows.back()[1];
  std::printf("after the break: surge %.3f m (remaining lines' equilibrium %.3f m); before: %.3f m\n", x_end, x_ref,
              out.rows[490][1]);
  EXPECT_NEAR(x_end, x_ref, 0.01 * std::abs(x_ref));
  EXPECT_EQ(out.rows.back()[4], 1.0);  // LINEBRK2
  EXPECT_EQ(out.rows[400][4], 0.0);
  EXPECT_EQ(out.rows.back()[3], 0.0);  // a broken line carries no tension
}
