// QuasiStaticMooring: the OC4-DeepCwind mooring against published values, and the analytic
// 6x6 stiffness against finite differences of the loads.
#include <gtest/gtest.h>

#include "support/oc4_mooring.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "mooring/quasi_static_mooring.hpp"

using namespace fowt;
using namespace fowt::mooring;

namespace {

// OC4-DeepCwind mooring from data/oc4semi/ (MAP++ deck
// NRELOffshrBsline5MW_OC4DeepCwindSemi_MAP.dat: line 1 anchor (418.8, 725.383, -200), fairlead
// (20.434, 35.393, -14), repeated at 120 and 240 deg; MoorDyn deck lists the same three lines).
// Line type "Material": D 0.0766 m, 113.35 kg/m, EA 7.536e8 N, CB 1.0; L 835.35 m.
using test::oc4_env;
using test::oc4_lines;


RigidMotion pose(const Vec3& x, const Vec3& theta) {
  RigidMotion m;
  m.position_m = x;
  m.orientation = rotation_from_vector(theta);
  return m;
}

// Central differences of the loads: K_fd(:, j) = -(W(q + h e_j) - W(q - h e_j)) / (2h), with the
// rotation perturbation applied as exp([dtheta]x) R (small rotation about global axes).
Mat6 fd_stiffness(QuasiStaticMooring& m, const RigidMotion& p0) {
  Mat6 K;
  for (int j = 0; j < 6; ++j) {
    // Steps large enough that the Newton tolerance (1e-10 L ~ 8e-8 m) is not amplified into the
    // difference quotient, small enough for the O(h^2) truncation (fairlead moves <= 0.05 m).
    const double h = j < 3 ? 0.05 : 1e-3;
    Vec6 w[2];
    for (int k = 0; k < 2; ++k) {
      const double s = k == 0 ? h : -h;
      RigidMotion p = p0;
      if (j < 3) {
        p.position_m[j] += s;
      } else {
        p.orientation = rotation_from_vector(s * Vec3::Unit(j - 3)) * p0.orientation;
      }
      w[k] = to_vector(m.loads(0.0, p));
    }
    K.col(j) = -(w[0] - w[1]) / (2 * h);
  }
  return K;
}

}  // namespace

TEST(QuasiStaticMooring, Oc4ZeroOffsetAgainstPublishedValues) {
  QuasiStaticMooring m(oc4_lines(), oc4_env());
  ASSERT_EQ(m.n_lines(), 3u);
  const Wrench w = m.loads(0.0, RigidMotion{});
  const LinearContribution lin = m.linearise(RigidMotion{});
  const Mat6& K = lin.stiffness;
  const CatenarySolution& s = m.line_solution(0);
  std::printf("OC4 zero offset: H %.1f N  V %.1f N  fairlead T %.1f N  anchor T %.1f N  "
              "grounded %.2f m  total Fz %.1f N\n",
              s.horizontal_N, s.vertical_N, m.tensions()[0].fairlead_N, m.tensions()[0].anchor_N,
              s.grounded_length_m, w.force_N.z());
  std::printf("K11 %.4e  K22 %.4e  K33 %.4e  K44 %.4e  K55 %.4e  K66 %.4e  K15 %.4e  K24 %.4e\n",
              K(0, 0), K(1, 1), K(2, 2), K(3, 3), K(4, 4), K(5, 5), K(0, 4), K(1, 3));

  // Symmetry of three identical lines 120 deg apart: no net horizontal force or yaw moment.
  EXPECT_NEAR(w.force_N.head<2>().norm(), 0.0, 1e-6 * s.horizontal_N);
  EXPECT_NEAR(w.moment_Nm.norm(), 0.0, 1e-3 * s.horizontal_N);
  for (const auto& t : m.tensions()) EXPECT_NEAR(t.fairlead_N, m.tensions()[0].fairlead_N, 1e-3);

  // Vertical pull of the three lines from the published mass balance (data/oc4semi/
  // DEFINITION.md, Robertson et al. 2014 NREL/TP-5000-60601): buoyancy 13,917 m^3 x 1025 kg/m^3
  // minus platform 1.3473e7 kg, tower 249,718 kg, hub 56,780 kg, blades 3 x 17,740 kg and nacelle
  // 240,000 kg = 1.922e5 kg ("~1.93e5 kg" in DEFINITION.md). Tolerance 1%: the masses carry 4-5
  // significant figures but are marked "(check)".
  // Not asserted: J. Jonkman on the NREL forum (forums.nrel.gov/t/1455) quotes V_f = 613,000 N per
  // line (1,839,000 N total) at X_f = 796.732 m, Z_f = 186 m; this model gives ~3% more, in line
  // with the mass balance above, which the 1.839e6 N figure does not close (it would leave 5.5e3 kg).
  const double pull_kg = 13917.0 * 1025.0 - (1.3473e7 + 249718.0 + 56780.0 + 3 * 17740.0 + 240000.0);
  EXPECT_NEAR(-w.force_N.z() / (pull_kg * 9.80665), 1.0, 0.01);

  // Linearised mooring stiffness at zero offset, data/oc4semi/DEFINITION.md (from
  // NREL/TP-5000-60601, marked "(check)"): K11 = K22 = 7.08e4 N/m, K33 = 1.91e4 N/m,
  // K44 = K55 = 8.73e7 N m/rad. Tolerance 5% for that uncertainty.
  EXPECT_NEAR(K(0, 0) / 7.08e4, 1.0, 0.05);
  EXPECT_NEAR(K(1, 1) / 7.08e4, 1.0, 0.05);
  EXPECT_NEAR(K(2, 2) / 1.91e4, 1.0, 0.05);
  EXPECT_NEAR(K(3, 3) / 8.73e7, 1.0, 0.05);
  EXPECT_NEAR(K(4, 4) / 8.73e7, 1.0, 0.05);
}

TEST(QuasiStaticMooring, StiffnessMatchesFiniteDifferencesOfLoads) {
  QuasiStaticMooring m(oc4_lines(), oc4_env());
  const RigidMotion poses[] = {RigidMotion{}, pose(Vec3(12.0, -5.0, 1.5), Vec3(0.05, -0.12, 0.3)),
                               pose(Vec3(-20.0, 8.0, -2.0), Vec3(-0.2, 0.25, -0.1))};
  for (const RigidMotion& p : poses) {
    const Mat6 K = m.linearise(p).stiffness;
    const Mat6 Kfd = fd_stiffness(m, p);
    // Compare per block with the block's scale (N/m, N/rad, N m/m, N m/rad differ by ~1e3-1e6).
    for (int bi = 0; bi < 2; ++bi)
      for (int bj = 0; bj < 2; ++bj) {
        const Mat3 a = K.block<3, 3>(3 * bi, 3 * bj), b = Kfd.block<3, 3>(3 * bi, 3 * bj);
        const double scale = K.block<3, 3>(3 * bi, 3 * bi).norm() + b.norm();
        EXPECT_LT((a - b).norm(), 1e-5 * scale)
            << "block " << bi << bj << "\nK\n" << a << "\nK_fd\n" << b;
      }
  }
}

TEST(QuasiStaticMooring, LinesPullTheFairleadTowardsTheAnchorAndDown) {
  QuasiStaticMooring m(oc4_lines(), oc4_env());
  // Surge +10 m: the up-wave lines (anchors at -x side: line 2 at 180 deg) get tauter, and the
  // net force restores the body towards -x (sign check of F = H e - V z).
  const Wrench w = m.loads(0.0, pose(Vec3(10, 0, 0), Vec3::Zero()));
  EXPECT_LT(w.force_N.x(), 0.0);
  EXPECT_LT(w.force_N.z(), 0.0);
  EXPECT_GT(m.tensions()[1].fairlead_N, m.tensions()[0].fairlead_N);
}

TEST(QuasiStaticMooring, WarmStartedLoadsAreCheap) {
  QuasiStaticMooring m(oc4_lines(), oc4_env());
  // A slow surge-pitch oscillation sampled at dt = 0.0125 s, 3 calls per step.
  const int steps = 20000;
  int max_iter = 0;
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    const double t = 0.0125 * k;
    for (int c = 0; c < 3; ++c) {
      const RigidMotion p = pose(Vec3(8 * std::sin(0.06 * t), 0, 0.5 * std::sin(0.35 * t)),
                                 Vec3(0, 0.05 * std::sin(0.23 * t), 0));
      sink += m.loads(t, p).force_N.x();
      for (std::size_t i = 0; i < 3; ++i) max_iter = std::max(max_iter, m.line_solution(i).iterations);
    }
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
                    (3.0 * steps);
  std::printf("loads(): %.3f us per call (3 lines), max Newton iterations %d (sink %g)\n", us, max_iter, sink);
  EXPECT_LE(max_iter, 3);
}

TEST(QuasiStaticMooring, UnreachableAnchorIsAnInputErrorNamingTheLine) {
  try {
    QuasiStaticMooring m(oc4_lines(1000.0), oc4_env());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("mooring.lines[1]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot reach its anchor"), std::string::npos) << msg;
    EXPECT_NE(msg.find("835.35 m unstretched"), std::string::npos) << msg;
  }
}

TEST(QuasiStaticMooring, BadLinePropertiesAreInputErrors) {
  auto with = [](auto edit) {
    auto lines = oc4_lines();
    edit(lines[2]);
    return lines;
  };
  EXPECT_THROW(QuasiStaticMooring(with([](MooringLine& l) { l.unstretched_length_m = 0; }), oc4_env()),
               InputError);
  EXPECT_THROW(QuasiStaticMooring(with([](MooringLine& l) { l.unstretched_length_m = -1; }), oc4_env()),
               InputError);
  EXPECT_THROW(QuasiStaticMooring(with([](MooringLine& l) { l.type.ea_N = 0; }), oc4_env()), InputError);
  EXPECT_THROW(QuasiStaticMooring(with([](MooringLine& l) { l.type.ea_N = -5e8; }), oc4_env()), InputError);
  EXPECT_THROW(QuasiStaticMooring(with([](MooringLine& l) { l.type.diameter_m = 0; }), oc4_env()), InputError);
  EXPECT_THROW(QuasiStaticMooring(with([](MooringLine& l) { l.type.diameter_m = -0.07; }), oc4_env()),
               InputError);
  EXPECT_THROW(QuasiStaticMooring(with([](MooringLine& l) { l.seabed_friction = -1; }), oc4_env()), InputError);
  try {
    QuasiStaticMooring(with([](MooringLine& l) { l.type.ea_N = 0; }), oc4_env());
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mooring.lines[2]"), std::string::npos) << e.what();
  }
}

// Apparent weight: (113.35 - 1025 pi 0.0766^2 / 4) = 108.63 kg/m in water (DEFINITION.md,
// Robertson et al. 2014 Table), times g.
TEST(LineType, WetWeightMatchesPublishedApparentMass) {
  const LineType t = oc4_lines()[0].type;
  EXPECT_NEAR(t.wet_weight_per_length(oc4_env()) / 9.80665, 108.63, 0.005);
}
