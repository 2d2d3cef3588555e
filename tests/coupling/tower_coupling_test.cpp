// The flexible tower coupled with the moving platform (coupling/tower_coupling.hpp) against closed
// forms of two-body mechanics and against the full finite-element model it is reduced from.
#include <gtest/gtest.h>

#include <cmath>

#include "core/eigenproblems.hpp"

#include "coupling/floating_platform.hpp"
#include "coupling/module_tower.hpp"
#include "coupling/hht_integrator.hpp"
#include "structure/flexible_tower.hpp"

using namespace fowt;
using namespace fowt::coupling;
using namespace fowt::structure;

namespace {

constexpr double kL = 80.0, kEI = 5.0e11, kMb = 10.0, kTip = 3.5e5;

FlexibleTowerInput tower_input(double g, double m_per_length = kMb) {
  FlexibleTowerInput in;
  BeamSection s;
  s.mass_per_length_kgm = m_per_length;
  s.ei_x_Nm2 = kEI;
  s.ei_y_Nm2 = kEI;
  s.gj_Nm2 = 4e11;
  s.ea_N = 1e11;
  s.polar_inertia_per_length_kgm = 10.0;
  in.beam.source = "test tower";
  in.beam.stations = {{0.0, s}, {kL, s}};
  in.beam.base_z_m = 0.0;
  in.beam.top_z_m = kL;
  in.beam.n_elements = 20;
  in.beam.tip.mass_kg = kTip;
  in.beam.gravity_ms2 = g;
  in.base_m = Vec3(0.0, 0.0, 10.0);
  in.n_fore_aft = 2;
  in.n_side_side = 2;
  in.damping_ratio = {0.0};
  return in;
}

std::unique_ptr<FloatingPlatform> platform_with_tower(double base_mass, double g, std::array<bool, 6> free,
                                                      AdditionalLoads extra = {}, double m_per_length = kMb) {
  auto tc = std::make_shared<const TowerCoupling>(FlexibleTower::create(tower_input(g, m_per_length)), g);
  std::vector<RigidMass> masses = {{"base", base_mass, Vec3::Zero(), Vec3(1e8, 1e8, 1e8).asDiagonal()}};
  for (const auto& m : tc->tower().rigid_masses()) masses.push_back(m);
  RigidBody body(MassProperties::combine(masses), g);
  auto p = std::make_unique<FloatingPlatform>(std::move(body), nullptr, Ramp(), free);
  p->add(std::make_unique<AdditionalLoadsModule>(extra));
  p->add(std::make_unique<TowerModule>(tc));
  return p;
}

// Linear natural frequencies [rad/s] of the free DOFs about the rest state, from the system's own
// mass matrix and tangent stiffness.
std::vector<double> frequencies(FloatingPlatform& p) {
  const int n = p.n_vel();
  VecX q = VecX::Zero(p.n_pos());
  q.head<7>() = FloatingPlatform::pack_position(Vec3::Zero(), Mat3::Identity());
  const VecX v = VecX::Zero(n);
  MatX M, C, K;
  VecX F;
  p.evaluate(0.0, q, v, M, F);
  p.tangent(0.0, q, v, C, K);
  std::vector<int> idx;
  for (int i = 0; i < n; ++i)
    if (p.dof_free(i)) idx.push_back(i);
  const int m = static_cast<int>(idx.size());
  MatX Mr(m, m), Kr(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      Mr(i, j) = M(idx[i], idx[j]);
      Kr(i, j) = K(idx[i], idx[j]);
    }
  const SymmetricEigenDecomposition es =
      generalized_symmetric_eigen(0.5 * (Kr + Kr.transpose()), 0.5 * (Mr + Mr.transpose()), false);
  std::vector<double> w;
  for (int i = 0; i < m; ++i) w.push_back(std::sqrt(std::max(0.0, es.values(i))));
  return w;
}

}  // namespace

// A tip mass m on a light cantilever of stiffness k = 3EI/L^3 (Euler-Bernoulli, Gere & Timoshenko,
// Mechanics of Materials, cantilever with end load), standing on a base of mass M_b free to
// translate: the two-body oscillator has omega^2 = k (1/m + 1/M_b), against k/m on a fixed base.
// The beam's own mass enters as 33/140 of it at the tip (Rayleigh's classic correction).
TEST(TowerCoupling, TipMassOnAFreeTranslatingBaseFollowsTheTwoBodyFrequency) {
  const double k = 3.0 * kEI / std::pow(kL, 3);
  const double m = kTip + 33.0 / 140.0 * kMb * kL;
  for (double Mbase : {1e5, 1e6, 1e7}) {
    auto p = platform_with_tower(Mbase, 0.0, {true, false, false, false, false, false});
    const double Mtot = Mbase + kTip + kMb * kL;  // everything that moves with the base in surge
    const double m_base_side = Mtot - m;
    const double expected = std::sqrt(k * (1.0 / m + 1.0 / m_base_side));
    const auto w = frequencies(*p);
    // DOFs: surge, FA1, FA2, SS1, SS2 -> zero-frequency free translation, then SS1/FA1 pairs
    // (SS modes do not couple with surge and stay at the fixed-base value).
    const double w_ss = std::sqrt(k / m);
    bool found_fa = false, found_ss = false;
    for (double wi : w) {
      if (std::abs(wi - expected) < 0.005 * expected) found_fa = true;
      if (std::abs(wi - w_ss) < 0.005 * w_ss) found_ss = true;
    }
    EXPECT_TRUE(found_fa) << "M_b " << Mbase << ": expected " << expected << " rad/s, lowest " << w[1];
    EXPECT_TRUE(found_ss) << "M_b " << Mbase;
  }
}

// With no external force the centre of mass of base + tower cannot move (Newton's second law for
// the whole system): a free vibration started from a tower-top deflection keeps it fixed, which
// holds only if the coupling mass terms are right and symmetric.
TEST(TowerCoupling, FreeVibrationKeepsTheCentreOfMassAtRest) {
  const double Mbase = 1e6;
  auto p = platform_with_tower(Mbase, 0.0, {true, false, false, false, false, false});
  HhtOptions o;
  o.alpha = 0.0;
  o.newton_tol = 1e-10;
  HhtIntegrator hht(*p, o);
  DynamicState s;
  s.q = VecX::Zero(p->n_pos());
  s.q.head<7>() = FloatingPlatform::pack_position(Vec3::Zero(), Mat3::Identity());
  s.q(7) = 0.5;  // FA1: 0.5 m at the tower top
  s.v = VecX::Zero(p->n_vel());
  s.a = VecX::Zero(p->n_vel());
  hht.initialise(s);
  const FlexibleTower& tw = p->tower()->tower();
  auto x_cm = [&](const DynamicState& st) {
    // m_total x_cm = M_total x_base + sum m_j u_j (the deflection's first moment).
    const double Mt = Mbase + kTip + kMb * kL;
    return (Mt * st.q(0) + tw.deflection_first_moment(st.q.tail(tw.n_modes())).x()) / Mt;
  };
  const double x0 = x_cm(s);
  double max_dev = 0.0, max_surge = 0.0;
  for (int i = 0; i < 2000; ++i) {
    hht.step(s, 0.01);
    max_dev = std::max(max_dev, std::abs(x_cm(s) - x0));
    max_surge = std::max(max_surge, std::abs(s.q(0)));
  }
  EXPECT_GT(max_surge, 0.05);                 // the base does move, opposite to the tower
  EXPECT_LT(max_dev, 1e-3 * max_surge);       // and the centre of mass does not
}

// A tilted base loads the tower sideways with the gravity component g sin(theta). The reduced
// model's static tower-top deflection, eta = K_modal^-1 B_t R^T g, must equal the full
// finite-element model's static deflection under the same gravity load (BeamModel, all DOFs):
// two fore-aft modes capture a distributed-plus-tip load to well under 1 %.
TEST(TowerCoupling, StaticDeflectionOfATiltedTowerMatchesTheFullBeamModel) {
  const double g = 9.80665, theta = 5.0 * kDegToRad;
  const FlexibleTower tw = FlexibleTower::create(tower_input(g, 5000.0));
  const BeamModel& b = tw.beam();
  // Full model: nodal gravity loads M T [g_b; 0] with g_b = R^T g, R = pitch by theta.
  const Vec3 g_b(g * std::sin(theta), 0.0, -g * std::cos(theta));  // R^T (0, 0, -g): the tower leans to +x
  Vec6 g6;
  g6 << g_b, Vec3::Zero();
  const VecX f = b.mass() * (b.rigid_body_influence() * g6);
  const VecX u = b.static_deflection_fixed_base(f, true);
  const double top_full = u(b.top_dof(0));
  // Reduced model.
  TowerCoupling tc(tw, g);
  RigidMotion body;
  body.orientation = Eigen::AngleAxisd(theta, Vec3::UnitY()).toRotationMatrix();
  VecX F = VecX::Zero(6 + tw.n_modes());
  TowerSnapshot snap;
  const VecX eta0 = VecX::Zero(tw.n_modes());
  tc.add_forces(body, eta0, eta0, F, 6, snap);
  VecX eta(tw.n_modes());
  for (int k = 0; k < tw.n_modes(); ++k) eta(k) = F(6 + k) / tw.modal_stiffness()(k);
  const double top_reduced = tw.node_deflection(tw.top_node(), eta)(0);
  EXPECT_GT(top_full, 0.0);  // bends further the way it leans
  EXPECT_NEAR(top_reduced, top_full, 0.005 * std::abs(top_full));
}

// A rigid tower (huge EI) on a base with a pitch spring k_theta and no gravity pitches at
// omega^2 = k_theta / I_O, I_O the rigid inertia about the pivot: the base's own plus the tower's
// and tip's (m_tip (h + L)^2 + m' L ((h + L)^3 - h^3)/(3 L) for a line mass from h to h + L).
TEST(TowerCoupling, StiffTowerPitchesLikeOneRigidBody) {
  AdditionalLoads extra;
  const double k_theta = 1e10;
  extra.stiffness(4, 4) = k_theta;
  const double mpl = 2000.0;
  auto tc = std::make_shared<const TowerCoupling>(
      [&] {
        FlexibleTowerInput in = tower_input(0.0, mpl);
        for (auto& st : in.beam.stations) st.section.ei_x_Nm2 = st.section.ei_y_Nm2 = 1e16;
        return FlexibleTower::create(in);
      }(),
      0.0);
  std::vector<RigidMass> masses = {{"base", 1e6, Vec3::Zero(), Vec3(1e8, 1e8, 1e8).asDiagonal()}};
  for (const auto& m : tc->tower().rigid_masses()) masses.push_back(m);
  RigidBody body(MassProperties::combine(masses), 0.0);
  FloatingPlatform p(std::move(body), nullptr, Ramp(), {false, false, false, false, true, false});
  p.add(std::make_unique<AdditionalLoadsModule>(extra));
  p.add(std::make_unique<TowerModule>(tc));
  const double h = 10.0;
  const double I_O = 1e8 + kTip * (h + kL) * (h + kL) + mpl * (std::pow(h + kL, 3) - std::pow(h, 3)) / 3.0;
  const double expected = std::sqrt(k_theta / I_O);
  const auto w = frequencies(p);
  EXPECT_NEAR(w[0], expected, 0.002 * expected);
}
