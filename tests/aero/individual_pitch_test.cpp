// RotorAero with a pitch per blade (individual pitch control): blade k's elements use blade k's
// pitch and nothing else, equal pitches are the collective rotor bit for bit, and a cyclic pitch
// gives the hub moment its phase says.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/rotor_aero.hpp"
#include "aero_test_support.hpp"
#include "core/types.hpp"

using namespace fowt;
using namespace fowt::aero;

namespace {

// Every figure of a node that the loads come from, compared exactly.
void expect_same_node(const BladeNodeOutput& a, const BladeNodeOutput& b, const char* what) {
  EXPECT_EQ(a.alpha_rad, b.alpha_rad) << what;
  EXPECT_EQ(a.phi_rad, b.phi_rad) << what;
  EXPECT_EQ(a.a, b.a) << what;
  EXPECT_EQ(a.ap, b.ap) << what;
  EXPECT_EQ(a.vrel_ms, b.vrel_ms) << what;
  EXPECT_EQ(a.cl, b.cl) << what;
  EXPECT_EQ(a.cd, b.cd) << what;
  EXPECT_EQ(a.fn_Nm, b.fn_Nm) << what;
  EXPECT_EQ(a.ft_Nm, b.ft_Nm) << what;
  EXPECT_EQ(a.mp_Nmm, b.mp_Nmm) << what;
  EXPECT_EQ(a.position_m, b.position_m) << what;
  EXPECT_EQ(a.unsteady.w_ms, b.unsteady.w_ms) << what;
  EXPECT_EQ(a.unsteady.f, b.unsteady.f) << what;
}

void expect_same_rotor(const RotorAeroOutput& a, const RotorAeroOutput& b) {
  EXPECT_EQ(a.hub_wrench.force_N, b.hub_wrench.force_N);
  EXPECT_EQ(a.hub_wrench.moment_Nm, b.hub_wrench.moment_Nm);
  EXPECT_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_Nm, b.torque_Nm);
  EXPECT_EQ(a.v_avg_xh_ms, b.v_avg_xh_ms);
  EXPECT_EQ(a.skew_rad, b.skew_rad);
  EXPECT_EQ(a.tau1_s, b.tau1_s);
  EXPECT_EQ(a.root_oop_moment_Nm, b.root_oop_moment_Nm);
  EXPECT_EQ(a.root_ip_moment_Nm, b.root_ip_moment_Nm);
  for (std::size_t i = 0; i < a.nodes.size(); ++i) expect_same_node(a.nodes[i], b.nodes[i], "node");
}

// A tilted, yawed, moving rotor in a skewed wind: nothing symmetric for the exact comparisons.
RotorKinematics general_kinematics() {
  RotorKinematics k;
  k.hub_position_m = Vec3(0.0, 0.0, 90.0);
  k.shaft_orientation = shaft_orientation(0.1, 5.0 * kDegToRad);
  k.hub_velocity_ms = Vec3(0.3, -0.1, 0.05);
  k.hub_omega_rads = Vec3(0.002, 0.01, -0.003);
  k.azimuth_rad = 0.7;
  k.rotor_speed_rads = 12.1 * kPi / 30.0;
  return k;
}

const double kTheta0 = 3.0 * kDegToRad;

}  // namespace

// Three equal pitches set one by one are the collective pitch: the same arithmetic per blade, so
// the same bits, quasi-steady and with the unsteady models (dynamic inflow and stall) on; the
// entries past the rotor's blades are not read.
TEST(IndividualPitch, EqualPitchesGiveTheCollectiveResultExactly) {
  RotorDefinition def = test::generic_rotor(true);  // with a swept aerodynamic centre: pitch moves the nodes
  def.dynamic_inflow.model = DynamicInflowModel::oye;
  def.dynamic_stall.model = DynamicStallModel::oye;
  const RotorAero rotor(def);
  const test::UniformWind wind(Vec3(11.0, 1.5, 0.3));
  RotorKinematics collective = general_kinematics();
  collective.set_collective_pitch(kTheta0);
  RotorKinematics each = general_kinematics();
  each.pitch_rad.fill(0.25);  // blades 4 .. 8 of the array: not the rotor's
  for (int b = 0; b < def.n_blades; ++b) each.pitch_rad[static_cast<std::size_t>(b)] = kTheta0;

  RotorAeroOutput a = rotor.make_output(), b = rotor.make_output();
  rotor.evaluate(collective, wind, 0.0, a);
  rotor.evaluate(each, wind, 0.0, b);
  expect_same_rotor(a, b);

  // Unsteady: from a state at equilibrium, then a step later at another pitch.
  UnsteadyAeroState sa = rotor.make_state(), sb = rotor.make_state();
  rotor.evaluate(collective, wind, 0.0, sa, a);
  rotor.evaluate(each, wind, 0.0, sb, b);
  rotor.advance(sa, a);
  rotor.advance(sb, b);
  collective.set_collective_pitch(kTheta0 + 0.02);
  for (int k = 0; k < def.n_blades; ++k) each.pitch_rad[static_cast<std::size_t>(k)] = kTheta0 + 0.02;
  rotor.evaluate(collective, wind, 0.05, sa, a);
  rotor.evaluate(each, wind, 0.05, sb, b);
  expect_same_rotor(a, b);
}

// Pitching blade 2 alone changes blade 2's loads only. Without aerodynamic-centre offsets the pitch
// moves no node, so the disc-averaged wind (the skew correction's input) is unchanged and blades 1
// and 3 see exactly what they saw: their elements are the same bits. Blade 2's are those of blade 2
// of a collective rotor at its pitch (each element's BEM solve depends on its own blade only), and
// pitching to feather lowers its angle of attack and so its out-of-plane load.
TEST(IndividualPitch, PitchingOneBladeChangesOnlyThatBlade) {
  const RotorAero rotor(test::generic_rotor(false));
  const test::UniformWind wind(Vec3(10.0, 1.0, 0.0));
  const int N = static_cast<int>(rotor.definition().blade.nodes.size());
  const double dtheta = 2.0 * kDegToRad;
  RotorKinematics k0 = general_kinematics(), k1 = k0, kc = k0;
  k0.set_collective_pitch(kTheta0);
  k1.set_collective_pitch(kTheta0);
  k1.pitch_rad[1] = kTheta0 + dtheta;
  kc.set_collective_pitch(kTheta0 + dtheta);
  RotorAeroOutput o0 = rotor.make_output(), o1 = rotor.make_output(), oc = rotor.make_output();
  rotor.evaluate(k0, wind, 0.0, o0);
  rotor.evaluate(k1, wind, 0.0, o1);
  rotor.evaluate(kc, wind, 0.0, oc);
  ASSERT_EQ(o1.n_not_converged, 0);
  EXPECT_EQ(o1.v_avg_xh_ms, o0.v_avg_xh_ms);
  EXPECT_EQ(o1.skew_rad, o0.skew_rad);
  for (int b : {0, 2}) {
    for (int j = 0; j < N; ++j) expect_same_node(o1.node(b, j), o0.node(b, j), b == 0 ? "blade 1" : "blade 3");
    EXPECT_EQ(o1.root_oop_moment_Nm[static_cast<std::size_t>(b)], o0.root_oop_moment_Nm[static_cast<std::size_t>(b)]);
    EXPECT_EQ(o1.root_ip_moment_Nm[static_cast<std::size_t>(b)], o0.root_ip_moment_Nm[static_cast<std::size_t>(b)]);
  }
  for (int j = 0; j < N; ++j) {
    expect_same_node(o1.node(1, j), oc.node(1, j), "blade 2 against the collective rotor at its pitch");
    // Less incidence, by less than the pitch: the lighter-loaded element induces less.
    EXPECT_LT(o1.node(1, j).alpha_rad, o0.node(1, j).alpha_rad) << j;
    EXPECT_GT(o1.node(1, j).alpha_rad, o0.node(1, j).alpha_rad - dtheta) << j;
  }
  EXPECT_EQ(o1.root_oop_moment_Nm[1], oc.root_oop_moment_Nm[1]);
  EXPECT_LT(o1.root_oop_moment_Nm[1], 0.95 * o0.root_oop_moment_Nm[1]);
  EXPECT_GT(o0.root_oop_moment_Nm[1], 0.0);
}

// A cyclic pitch theta_k = theta0 + A sin(psi_k), psi_k blade k's azimuth, on an axisymmetric
// inflow (untilted shaft along the wind). Blade k at azimuth psi_k points along
// e_r = cos(psi_k) z_s - sin(psi_k) y_s, and its out-of-plane moment about the apex M_k (along -e_t,
// e_t = x_s x e_r = -cos(psi_k) y_s - sin(psi_k) z_s) adds M_k (cos(psi_k) y_s + sin(psi_k) z_s) to
// the hub moment. Feathering lowers the load, M_k = M0 - G A sin(psi_k) with G > 0 to first order,
// so over the three blades (sum of sin^2 = 3/2, of sin cos = 0):
//   M . z_s = -3/2 G A  (the blades passing the -y_s side, feathered, push less than those at +y_s),
//   M . y_s = 0         (no up-down asymmetry),
// at every azimuth. The part odd in A (the moments at +A and -A, halved) is that first-order
// moment; the even part (second order, seen 3 % of it) varies as 3 psi. G also comes from the root
// moments of the same evaluation: sum_k M_k^root sin(psi_k), a few per cent below the apex's sum
// (the root, 1.5 m out on a 63 m blade, leaves out r_hub x force).
TEST(IndividualPitch, CyclicPitchGivesTheHubMomentOfItsPhase) {
  const RotorAero rotor(test::generic_rotor(false));
  const test::UniformWind wind(Vec3(10.0, 0.0, 0.0));
  const double A = 2.0 * kDegToRad;
  double first = 0.0;  // the first-order M . z_s at the first azimuth
  for (double psi : {0.0, 0.4, 1.3}) {
    double m_z[2], m_y[2], root_z[2], root_y[2];
    for (int i = 0; i < 2; ++i) {
      const double a = i == 0 ? A : -A;
      RotorKinematics k;
      k.azimuth_rad = psi;
      k.rotor_speed_rads = 12.1 * kPi / 30.0;
      for (int b = 0; b < 3; ++b)
        k.pitch_rad[static_cast<std::size_t>(b)] = kTheta0 + a * std::sin(psi + 2.0 * kPi * b / 3.0);
      RotorAeroOutput o = rotor.make_output();
      rotor.evaluate(k, wind, 0.0, o);
      ASSERT_EQ(o.n_not_converged, 0);
      const Mat3 S = k.shaft_orientation;
      m_z[i] = o.hub_wrench.moment_Nm.dot(S.col(2));
      m_y[i] = o.hub_wrench.moment_Nm.dot(S.col(1));
      root_z[i] = root_y[i] = 0.0;
      for (int b = 0; b < 3; ++b) {
        const double psi_k = psi + 2.0 * kPi * b / 3.0;
        root_z[i] += o.root_oop_moment_Nm[static_cast<std::size_t>(b)] * std::sin(psi_k);
        root_y[i] += o.root_oop_moment_Nm[static_cast<std::size_t>(b)] * std::cos(psi_k);
      }
      std::printf("psi %.1f A %+.0f deg: hub M.z_s %.1f kN m, M.y_s %.2f kN m, roots' sum %.1f kN m\n", psi,
                  a * kRadToDeg, 1e-3 * m_z[i], 1e-3 * m_y[i], 1e-3 * root_z[i]);
    }
    const double mz1 = 0.5 * (m_z[0] - m_z[1]), my1 = 0.5 * (m_y[0] - m_y[1]);
    const double rz1 = 0.5 * (root_z[0] - root_z[1]), ry1 = 0.5 * (root_y[0] - root_y[1]);
    EXPECT_LT(mz1, 0.0) << psi;  // feathered on the -y_s side: the moment about z_s is negative
    EXPECT_LT(m_z[0], 0.0) << psi;
    EXPECT_GT(m_z[1], 0.0) << psi;
    EXPECT_GT(mz1 / rz1, 1.0) << psi;
    EXPECT_LT(mz1 / rz1, 1.1) << psi;
    EXPECT_LT(std::abs(my1), 0.01 * std::abs(mz1)) << psi;
    EXPECT_LT(std::abs(ry1), 0.01 * std::abs(rz1)) << psi;
    EXPECT_LT(std::abs(0.5 * (m_z[0] + m_z[1])), 0.1 * std::abs(mz1)) << psi;  // second order: small
    if (psi == 0.0) first = mz1;
    EXPECT_NEAR(mz1, first, 0.01 * std::abs(first)) << psi;  // the same at every azimuth
  }
}
