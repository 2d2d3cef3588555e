// The OC4 surge decay with lumped-mass lines (cases/oc4/free_decay_surge_lumped.yaml) through the
// coupling: the line nodes are output channels; the anchor node stays at the anchor of the case
// file (MAP/MoorDyn decks: line 2 anchor (-837.6, 0, -200)) and the fairlead node rides with the
// platform at its body-frame fairlead (-40.868, 0, -14) (rigid-body kinematics of the reference
// point).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/simulation.hpp"
#include "coupling/assembly.hpp"
#include "io/case_file.hpp"
#include "mooring/lumped_mass_mooring.hpp"
#include "support/capture_sink.hpp"

using namespace fowt;

TEST(LumpedMassCase, NodeChannelsFollowAnchorAndFairlead) {
  io::LoadedCase lc = io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/oc4/free_decay_surge_lumped.yaml");
  lc.system.sim.t_end_s = 5.0;
  lc.system.out.channels = {"Time", "PtfmSurge", "PtfmPitch", "L2N0PX", "L2N0PZ", "L2N20PX", "L2N20PZ", "FAIRTEN2", "PtfmHeave"};
  analysis::Simulation sim(lc.system);
  test::CaptureSink out;
  sim.run(out);
  for (const auto& r : out.rows) {
    EXPECT_NEAR(r[3], -837.6, 1e-9);
    EXPECT_NEAR(r[4], -200.0, 1e-9);
    const double pitch = r[2] * kDegToRad;
    // Fairlead node = x + R(pitch) r_fairlead (roll and yaw stay zero by symmetry); the committed
    // node sits on the accepted pose to within the 1 um trial-reuse tolerance (lumped_mass_line.cpp).
    EXPECT_NEAR(r[5], r[1] - 40.868 * std::cos(pitch) - 14.0 * std::sin(pitch), 1e-5);
    EXPECT_NEAR(r[6], r[8] + 40.868 * std::sin(pitch) - 14.0 * std::cos(pitch), 1e-5);
    EXPECT_GT(r[7], 0.0);
  }
}

// The twin-hull surge decay with four three-segment lumped-mass lines
// (cases/twin_hull/mooring/free_decay_surge_lumped.yaml) runs; at t = 0 (the lines settled at the
// 3 m surge offset) the fairlead tensions match the quasi-static lines of four_lines.yaml at that
// offset within 1 %, and the 8 elements of each line are output nodes.
TEST(LumpedMassCase, TwinHullThreeSegmentLinesRun) {
  io::LoadedCase lc =
      io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/mooring/free_decay_surge_lumped.yaml");
  lc.system.sim.t_end_s = 2.0;
  lc.system.out.channels = {"Time", "PtfmSurge", "FAIRTEN1", "FAIRTEN2", "L1N8PX", "L1N0PZ", "PtfmPitch"};
  io::LoadedCase qs = io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/mooring/free_decay_surge.yaml");
  const auto qs_moor = fowt::coupling::build_mooring(qs.system);
  RigidMotion pose;
  pose.position_m = Vec3(3.0, 0.0, 0.0);
  qs_moor->loads(0.0, pose);
  {  // 2 + 4 + 2 elements; sub-step 0.9 x 2 / sqrt(4 k / m) of the polyester (four_lines_lumped.yaml)
    const auto m = fowt::coupling::build_mooring(lc.system);
    const auto* lm = dynamic_cast<const mooring::LumpedMassMooring*>(m.get());
    ASSERT_NE(lm, nullptr);
    EXPECT_EQ(lm->line(0).n_segments(), 8);
    const double k = 4.40e11 / 62.5, mass = 10.948 * 62.5;
    EXPECT_NEAR(lm->line(0).substep_s(), 0.9 * 2.0 / std::sqrt(4.0 * k / mass), 1e-9);
  }
  analysis::Simulation sim(lc.system);
  test::CaptureSink out;
  sim.run(out);
  ASSERT_GE(out.rows.size(), 40u);
  const auto& r0 = out.rows.front();
  EXPECT_NEAR(r0[2], qs_moor->tensions()[0].fairlead_N, 0.01 * qs_moor->tensions()[0].fairlead_N);
  EXPECT_NEAR(r0[3], qs_moor->tensions()[1].fairlead_N, 0.01 * qs_moor->tensions()[1].fairlead_N);
  for (const auto& r : out.rows) {
    EXPECT_NEAR(r[5], -150.0, 1e-9);        // anchor node stays
    const double p = r[6] * kDegToRad;  // fairlead node rides with the platform (roll, yaw zero)
    EXPECT_NEAR(r[4], r[1] + 33.5 * std::cos(p) - 8.3 * std::sin(p), 1e-4);
  }
}

// `mooring: {waves: true}` reaches the lines through the coupling (coupling/system_builder.cpp):
// the OC4 lumped-mass lines in a regular wave (H 6 m, T 10 s) get the wave kinematics hook, and
// their fairlead tensions differ from the same run with `waves: false` (drag and inertia of the
// water moving around the upper line); default off.
TEST(LumpedMassCase, WavesOptionPutsTheWaveOnTheLines) {
  const auto text = [](const std::string& waves) {
    return std::string("fowtsim: 1\n"
                       "environment:\n"
                       "  water_depth: 200\n"
                       "  water_density: 1025\n"
                       "  gravity: 9.80665\n"
                       "  waves:\n"
                       "    - {type: regular, height: 6.0, period: 10.0, direction_deg: 0}\n"
                       "platform: ") +
           FOWT_SOURCE_DIR + "/cases/oc4/oc4_platform.yaml\n" +
           "mooring:\n"
           "  model: lumped_mass\n"
           "  relaxation_time: 30\n" +
           waves +
           "  line_types:\n"
           "    - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8, cd: 2.0, ca: 0.8, cd_axial: 0.4, ca_axial: 0.25}\n"
           "  lines:\n"
           "    - {name: line1, type: chain, anchor: [418.8, 725.383, -200], fairlead: [20.434, 35.393, -14], length: 835.35}\n"
           "    - {name: line2, type: chain, anchor: [-837.6, 0, -200], fairlead: [-40.868, 0, -14], length: 835.35}\n"
           "    - {name: line3, type: chain, anchor: [418.8, -725.383, -200], fairlead: [20.434, -35.393, -14], length: 835.35}\n"
           "simulation: {dt: 0.05, t_end: 8, integrator: {type: hht, alpha: -0.05}}\n"
           "outputs: {channels: [Time, FAIRTEN2, PtfmSurge]}\n";
  };
  std::vector<std::vector<double>> runs;
  for (const std::string w : {"  waves: true\n", "  waves: false\n", ""}) {
    io::LoadedCase lc = io::load_case_text(text(w), "waves.yaml");
    analysis::Simulation sim(lc.system);
    const auto* lm = dynamic_cast<const mooring::LumpedMassMooring*>(sim.platform().mooring());
    ASSERT_NE(lm, nullptr);
    EXPECT_EQ(lm->line(1).has_wave_kinematics(), w == "  waves: true\n");
    test::CaptureSink out;
    sim.run(out);
    std::vector<double> T;
    for (const auto& r : out.rows) T.push_back(r[1]);
    runs.push_back(T);
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  double dmax = 0.0;
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    ASSERT_TRUE(std::isfinite(runs[0][i]));
    dmax = std::max(dmax, std::abs(runs[0][i] - runs[1][i]) / runs[1][i]);
    EXPECT_EQ(runs[1][i], runs[2][i]);  // default: off
  }
  std::printf("  OC4 line 2 in H 6 m / T 10 s: largest FAIRTEN2 change with waves on the line %.2f %%\n", 100.0 * dmax);
  // A wiring check (the magnitude of the wave load on a node is checked against the closed-form
  // Morison force in tests/mooring/lumped_mass_waves_test.cpp): the option reaches the lines and
  // changes the tension measurably, but it is a correction, not the tension itself.
  EXPECT_GT(dmax, 1e-3);
  EXPECT_LT(dmax, 0.5);
}
