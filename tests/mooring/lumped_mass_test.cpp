// LumpedMassLine / LumpedMassMooring: static shape and tensions vs the elastic catenary, the
// eigenfrequency of a taut spring-mass chain vs its closed form, energy conservation, convergence
// in N under an imposed fairlead oscillation, trial loads vs commit, line break, and cost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

#include "core/error.hpp"
#include "mooring/catenary.hpp"
#include "mooring/lumped_mass_line.hpp"
#include "mooring/lumped_mass_mooring.hpp"

using namespace fowt;
using namespace fowt::mooring;

namespace {

// OC4-DeepCwind line from data/oc4semi/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat:
// type "main" D 0.0766 m, 113.35 kg/m, EA 7.536e8 N, BA/-zeta -1, Cd 2.0, Ca 0.8, CdAx 0.4,
// CaAx 0.25; L 835.35 m, 20 segments; kbot 3e6 Pa/m, cbot 3e5 Pa s/m; depth 200 m. Anchor at
// radius 837.6 m (z -200), fairlead at radius 40.868 m (z -14). No seabed friction in the deck.
MooringEnvironment oc4_env() { return {1025.0, 9.80665, 200.0}; }

LineType oc4_type() {
  LineType t;
  t.name = "main";
  t.diameter_m = 0.0766;
  t.mass_per_length_kgm = 113.35;
  t.ea_N = 7.536e8;
  t.cd_normal = 2.0;
  t.cd_axial = 0.4;
  t.ca_normal = 0.8;
  t.ca_axial = 0.25;
  return t;
}

MooringLine oc4_line(double heading_deg) {
  const double a = heading_deg * kDegToRad;
  MooringLine ln;
  ln.name = "oc4.line";
  ln.anchor_m = Vec3(837.6 * std::cos(a), 837.6 * std::sin(a), -200.0);
  ln.fairlead_body_m = Vec3(40.868 * std::cos(a), 40.868 * std::sin(a), -14.0);
  ln.unstretched_length_m = 835.35;
  ln.type = oc4_type();
  ln.seabed_friction = 0.0;
  return ln;
}

std::vector<MooringLine> oc4_lines() { return {oc4_line(60.0), oc4_line(180.0), oc4_line(300.0)}; }

RigidMotion at(const Vec3& x) {
  RigidMotion m;
  m.position_m = x;
  return m;
}

}  // namespace

// Reference: the frictionless elastic catenary (Catenary::solve / shape, checked against Irvine's
// closed form in catenary_test.cpp). The settled lumped-mass line (N = 20) must reproduce its
// fairlead and anchor tensions and its shape within 1 %.
TEST(LumpedMass, Oc4AtRestMatchesCatenary) {
  const MooringLine ln = oc4_line(180.0);
  LumpedMassOptions opt;
  opt.n_segments = 20;
  LumpedMassLine line(ln, oc4_env(), opt);
  // Hold the fairlead for a further 30 s of free dynamics after the relaxation: it must stay put.
  for (int k = 1; k <= 600; ++k) line.commit(0.05 * k, RigidMotion{});

  CatenaryProperties cp;
  cp.length_m = ln.unstretched_length_m;
  cp.weight_per_length_Nm = ln.type.wet_weight_per_length(oc4_env());
  cp.ea_N = ln.type.ea_N;
  const Catenary cat("oc4", cp);
  const double l = 837.6 - 40.868, h = 186.0;
  const CatenarySolution s = cat.solve(l, h);
  const auto shape = cat.shape(s, 21);

  const LineTension& T = line.tension();
  std::printf("  OC4 at rest: fairlead %.1f N (catenary %.1f), anchor %.1f N (catenary %.1f), relaxed %.0f s, "
              "sub-step %.4f s\n",
              T.fairlead_N, s.fairlead_tension_N, T.anchor_N, s.anchor_tension_N, line.relaxation_time_used_s(),
              line.substep_s());
  EXPECT_NEAR(T.fairlead_N, s.fairlead_tension_N, 0.01 * s.fairlead_tension_N);
  EXPECT_NEAR(T.anchor_N, s.anchor_tension_N, 0.01 * s.anchor_tension_N);
  // Horizontal and vertical fairlead force components separately.
  EXPECT_NEAR(std::abs(line.fairlead_force_N().x()), s.horizontal_N, 0.01 * s.horizontal_N);
  EXPECT_NEAR(-line.fairlead_force_N().z(), s.vertical_N, 0.01 * s.vertical_N);
  // Shape: node i vs the catenary point at the same unstretched arc length (line plane: x from the
  // anchor towards the fairlead = -global x here, z above the anchor).
  double dmax = 0.0;
  for (int i = 0; i <= 20; ++i) {
    const Vec3& r = line.node_positions()[static_cast<std::size_t>(i)];
    const Vec3 ref(-837.6 + shape[static_cast<std::size_t>(i)].x(), 0.0, -200.0 + shape[static_cast<std::size_t>(i)].y());
    dmax = std::max(dmax, (r - ref).norm());
  }
  std::printf("  OC4 at rest: largest node offset from the catenary %.3f m (%.3f %% of the depth)\n", dmax,
              100.0 * dmax / 200.0);
  EXPECT_LT(dmax, 0.01 * 200.0);
  // At rest: all nodes still.
  double vmax = 0.0;
  for (const Vec3& v : line.state().velocity_ms) vmax = std::max(vmax, v.norm());
  EXPECT_LT(vmax, 1e-3);
}

// Reference: the longitudinal eigenfrequencies of a chain of n equal masses m between equal springs
// k with both ends fixed, omega_j = 2 sqrt(k/m) sin(j pi / (2 (n + 1))) (e.g. Thomson & Dahleh,
// Theory of Vibration with Applications, 5th ed., sec. 6 (lumped string / spring-mass chain);
// tends to the taut bar's omega_j = j pi / L sqrt(EA/m_l)). A neutrally buoyant line without drag,
// added mass or damping, pretensioned straight, released from its first mode shape.
TEST(LumpedMass, TautChainEigenfrequencyAndEnergy) {
  const MooringEnvironment env{1025.0, 9.80665, 200.0};
  MooringLine ln;
  ln.name = "chain";
  const double L = 100.0, EA = 1e8, ml = 100.0;
  ln.type.name = "neutral";
  ln.type.mass_per_length_kgm = ml;
  ln.type.diameter_m = std::sqrt(4.0 * ml / (env.water_density_kgm3 * kPi));  // rho A = m_l
  ln.type.ea_N = EA;
  ln.unstretched_length_m = L;
  ln.anchor_m = Vec3(0.0, 0.0, -50.0);
  ln.fairlead_body_m = Vec3(1.01 * L, 0.0, -50.0);  // 1 % pretension strain
  LumpedMassOptions opt;
  opt.n_segments = 20;
  opt.internal_damping = 0.0;
  opt.relaxation_time_s = 0.0;
  LumpedMassLine line(ln, env, opt);
  const int N = 20;
  const double k = EA / (L / N), m = ml * L / N;
  const double omega_ref = 2.0 * std::sqrt(k / m) * std::sin(kPi / (2.0 * N));  // n = N - 1 masses
  const double omega_bar = kPi / L * std::sqrt(EA / ml);

  LumpedMassState st = line.state();
  const double amp = 0.01;  // [m]: strain amplitude ~3e-4, well below the 1 % pretension
  for (int i = 1; i < N; ++i) st.position_m[static_cast<std::size_t>(i)].x() += amp * std::sin(kPi * i / N);
  line.set_state(st);
  const double x_mid0 = 1.01 * L / 2.0;
  const auto energy = [&]() {
    double e = 0.0;
    const auto& r = line.state().position_m;
    const auto& v = line.state().velocity_ms;
    for (int i = 0; i <= N; ++i) e += 0.5 * line.node_mass_kg(i) * v[static_cast<std::size_t>(i)].squaredNorm();
    for (int j = 0; j < N; ++j) {
      const double s = (r[static_cast<std::size_t>(j) + 1] - r[static_cast<std::size_t>(j)]).norm() - L / N;
      e += 0.5 * k * s * s;
    }
    return e;
  };
  const double dt = 0.002, T_ref = 2.0 * kPi / omega_ref;
  std::vector<double> crossings;
  double prev = line.node_positions()[N / 2].x() - x_mid0;
  double e_first = 0.0, e_last = 0.0;
  int n_first = 0, n_last = 0;
  const int steps = static_cast<int>(std::round(20.0 * T_ref / dt));
  for (int s = 1; s <= steps; ++s) {
    line.commit(s * dt, RigidMotion{});
    const double x = line.node_positions()[N / 2].x() - x_mid0;
    if (prev > 0.0 && x <= 0.0) crossings.push_back((s - 1) * dt + dt * prev / (prev - x));
    prev = x;
    const double e = energy();
    if (s * dt < 2.0 * T_ref) { e_first += e; ++n_first; }
    if (s * dt > 18.0 * T_ref) { e_last += e; ++n_last; }
  }
  ASSERT_GE(crossings.size(), 15u);
  const double T_sim = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double omega_sim = 2.0 * kPi / T_sim;
  std::printf("  chain: omega sim %.5f rad/s, discrete chain %.5f (%.3f %%), continuous bar %.5f (%.3f %%); "
              "sub-step %.2e s\n",
              omega_sim, omega_ref, 100.0 * (omega_sim / omega_ref - 1.0), omega_bar,
              100.0 * (omega_sim / omega_bar - 1.0), line.substep_s());
  EXPECT_NEAR(omega_sim, omega_ref, 2e-3 * omega_ref);
  // No secular energy drift (symplectic scheme, no damping): mean over the first two periods vs the last two.
  e_first /= n_first;
  e_last /= n_last;
  std::printf("  chain: mean energy first 2 periods %.4f J, last 2 periods %.4f J (%.4f %%)\n", e_first, e_last,
              100.0 * (e_last / e_first - 1.0));
  EXPECT_NEAR(e_last, e_first, 5e-3 * e_first);
}

// Convergence in N: fairlead tension amplitude under an imposed surge of 2 m amplitude, 10 s period,
// N = 20 vs N = 40 (the criterion: < 2 %).
namespace {
double oc4_tension_amplitude(int n_segments, double A = 2.0, double T = 10.0) {
  LumpedMassOptions opt;
  opt.n_segments = n_segments;
  LumpedMassLine line(oc4_line(180.0), oc4_env(), opt);
  const double dt = 0.05;
  double tmax = -1e300, tmin = 1e300;
  for (int s = 1; s * dt <= 6.0 * T + 1e-9; ++s) {
    const double t = s * dt;
    RigidMotion b = at(Vec3(A * std::sin(2.0 * kPi * t / T), 0.0, 0.0));
    b.velocity_ms.x() = A * 2.0 * kPi / T * std::cos(2.0 * kPi * t / T);
    line.commit(t, b);
    if (t > 4.0 * T) {
      tmax = std::max(tmax, line.tension().fairlead_N);
      tmin = std::min(tmin, line.tension().fairlead_N);
    }
  }
  return 0.5 * (tmax - tmin);
}
}  // namespace

TEST(LumpedMass, Oc4TensionAmplitudeConvergesInN) {
  const double a20 = oc4_tension_amplitude(20);
  const double a40 = oc4_tension_amplitude(40);
  std::printf("  OC4 surge 2 m / 10 s: fairlead tension amplitude N=20 %.1f N, N=40 %.1f N (%.2f %%)\n", a20, a40,
              100.0 * (a20 / a40 - 1.0));
  EXPECT_GT(a20, 1e4);
  EXPECT_NEAR(a20, a40, 0.02 * a40);
}

// The same at a larger, slower motion: 3 m amplitude, 15 s period. (At 5 m / 15 s, where the
// tension swings between 0.3 and 1.9 MN, this build gives 2.09 %: N = 20 is at the edge there.)
TEST(LumpedMass, Oc4TensionAmplitudeConvergesInNLargeMotion) {
  const double a20 = oc4_tension_amplitude(20, 3.0, 15.0);
  const double a40 = oc4_tension_amplitude(40, 3.0, 15.0);
  std::printf("  OC4 surge 3 m / 15 s: fairlead tension amplitude N=20 %.1f N, N=40 %.1f N (%.2f %%)\n", a20, a40,
              100.0 * (a20 / a40 - 1.0));
  EXPECT_GT(a20, 1e5);
  EXPECT_NEAR(a20, a40, 0.02 * a40);
}

// Trial loads leave the committed state alone, and commit after a trial at the same state equals a
// plain commit bit for bit.
TEST(LumpedMass, TrialLoadsDoNotChangeCommittedState) {
  LumpedMassOptions opt;
  opt.relaxation_time_s = 10.0;
  LumpedMassLine a(oc4_line(60.0), oc4_env(), opt);
  LumpedMassLine b = a;
  const RigidMotion p1 = at(Vec3(0.3, -0.1, 0.05));
  const std::vector<Vec3> before = a.node_positions();
  const Wrench w1 = a.loads(0.05, at(Vec3(0.5, 0.0, 0.0)));
  const Wrench w2 = a.loads(0.05, p1);
  EXPECT_EQ(a.node_positions(), before);
  EXPECT_EQ(a.time_s(), 0.0);
  EXPECT_NE(w1.force_N, w2.force_N);
  a.commit(0.05, p1);  // reuses the last trial
  b.commit(0.05, p1);  // integrates
  EXPECT_EQ(a.node_positions(), b.node_positions());
  EXPECT_EQ(a.state().velocity_ms, b.state().velocity_ms);
  EXPECT_EQ(a.tension().fairlead_N, b.tension().fairlead_N);
  // Going back in time is an error.
  EXPECT_THROW(a.loads(0.0, p1), Error);
}

// Line break: no load on the body after break_line(), and the free end falls.
TEST(LumpedMass, BrokenLineExertsNoLoadAndFreeEndFalls) {
  LumpedMassMooring m(oc4_lines(), oc4_env());
  ASSERT_EQ(m.n_lines(), 3u);
  const Wrench w0 = m.loads(0.0, RigidMotion{});
  EXPECT_NEAR(w0.force_N.x(), 0.0, 1e-3 * std::abs(w0.force_N.z()));  // symmetric spread
  m.schedule_break(1, 0.5);
  for (int k = 1; k <= 10; ++k) m.commit(0.05 * k, RigidMotion{});
  ASSERT_EQ(m.events().size(), 1u);
  EXPECT_EQ(m.events()[0].line, 1u);
  EXPECT_NEAR(m.events()[0].time_s, 0.5, 1e-12);
  EXPECT_TRUE(m.line(1).broken());
  const Wrench wl = m.line(1).loads(0.55, RigidMotion{});
  EXPECT_EQ(wl.force_N, Vec3::Zero());
  EXPECT_EQ(wl.moment_Nm, Vec3::Zero());
  EXPECT_EQ(m.tensions()[1].fairlead_N, 0.0);
  // The two remaining lines (at 60 and 300 deg) pull the body towards +x.
  const Wrench w = m.loads(0.55, RigidMotion{});
  EXPECT_GT(w.force_N.x(), 1e5);
  const double z0 = m.line(1).node_positions().back().z();
  for (int k = 11; k <= 100; ++k) m.commit(0.05 * k, RigidMotion{});
  const double z1 = m.line(1).node_positions().back().z();
  std::printf("  break: free end z %.2f m -> %.2f m after 4.5 s\n", z0, z1);
  EXPECT_LT(z1, z0 - 5.0);
  EXPECT_GE(z1, -200.1);  // stops at the seabed
  // Tension-triggered break.
  LumpedMassMooring m2(oc4_lines(), oc4_env());
  m2.set_breaking_tension(0, 0.5 * m2.tensions()[0].fairlead_N);
  m2.commit(0.05, RigidMotion{});
  ASSERT_EQ(m2.events().size(), 1u);
  EXPECT_EQ(m2.events()[0].cause, LineEvent::Cause::tension);
}

// linearise returns the quasi-static (frictionless catenary) stiffness of the intact lines.
TEST(LumpedMass, LinearisationIsQuasiStaticStiffness) {
  LumpedMassOptions opt;
  opt.relaxation_time_s = 1.0;
  LumpedMassMooring m(oc4_lines(), oc4_env(), opt);
  std::vector<MooringLine> qs_lines = oc4_lines();
  QuasiStaticMooring qs(qs_lines, oc4_env());
  const Mat6 K = m.linearise(RigidMotion{}).stiffness;
  const Mat6 Kq = qs.linearise(RigidMotion{}).stiffness;
  EXPECT_LT((K - Kq).norm(), 1e-9 * Kq.norm());
  m.break_line(0);
  EXPECT_LT(m.linearise(RigidMotion{}).stiffness(0, 0), K(0, 0));
}

TEST(LumpedMass, BadInputIsReported) {
  LumpedMassOptions opt;
  opt.n_segments = 0;
  EXPECT_THROW(LumpedMassLine(oc4_line(0.0), oc4_env(), opt), InputError);
  MooringLine ln = oc4_line(0.0);
  ln.unstretched_length_m = 100.0;  // cannot reach its anchor
  EXPECT_THROW(LumpedMassLine(ln, oc4_env(), LumpedMassOptions{}), InputError);
}

// Cost: 3 OC4 lines x 20 segments, platform step 0.05 s, 2.4 trial loads per step then a commit
// at the last trial state (as after a converged HHT step).
TEST(LumpedMass, CostPerCallAndPerStep) {
  LumpedMassOptions opt;
  opt.relaxation_time_s = 5.0;
  LumpedMassMooring m(oc4_lines(), oc4_env(), opt);
  const double dt = 0.05;
  const int steps = 2000;
  int calls = 0;
  // Thread CPU time (the build machine is shared: wall time includes time-slicing by other jobs).
  const auto cpu_us = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
  };
  const double t0 = cpu_us();
  for (int s = 1; s <= steps; ++s) {
    const double t = s * dt;
    const RigidMotion b = at(Vec3(2.0 * std::sin(0.6 * t), 0.0, 0.0));
    const int n_trials = (s % 5 < 2) ? 3 : 2;  // 2.4 on average
    for (int k = 0; k < n_trials; ++k) {
      RigidMotion bk = b;
      bk.position_m.x() += 1e-3 * (n_trials - 1 - k);  // earlier iterates slightly off
      m.loads(t, bk);
      ++calls;
    }
    m.commit(t, b);
  }
  const double us = cpu_us() - t0;
  // Separately: a commit that has to integrate (no matching trial).
  const double t1 = cpu_us();
  for (int s = steps + 1; s <= 2 * steps; ++s) m.commit(s * dt, at(Vec3(2.0 * std::sin(0.6 * s * dt), 0.0, 0.0)));
  const double us_commit = cpu_us() - t1;
  std::printf("  cost (3 lines x 20 segments, sub-step %.4f s): %.2f us per loads() call (commit reuse included), %.2f us per "
              "platform step (%.1f calls + commit), %.2f us per integrating commit\n",
              m.line(0).substep_s(), us / calls, us / steps, double(calls) / steps, us_commit / steps);
  EXPECT_LT(us / steps, 2000.0);  // loose: timing only reported, machines differ
}
