// The elastic blades' coupling terms (coupling/elastic_blades.hpp) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/elastic_blades.hpp"

using namespace fowt;
using coupling::ElasticBlades;

namespace {

// A uniform blade, L = 60 m from the root (hub radius 0), m = 300 kg/m, EI_flap = 1e10, EI_edge =
// 3e10 N m^2, no twist. Flap 1 and edge 1: the uniform cantilever's static deflection under a
// uniform load, w(x)/w(L) = (6 x^2 - 4 x^3 + x^4) / 3 (x = r/L), exactly a polynomial of the blade
// file's form (coefficients of x^2 .. x^6: 2, -4/3, 1/3, 0, 0, sum 1); flap 2: x^6.
constexpr double kL = 60.0, kM = 300.0, kEIf = 1e10, kEIe = 3e10;

coupling::ElasticBladesDefinition uniform_blade(int n_nodes) {
  coupling::ElasticBladesDefinition d;
  structure::BladeModalInput& in = d.modal;
  in.source = "uniform blade";
  in.span_fraction = {0.0, 1.0};
  in.twist_deg = {0.0, 0.0};
  in.mass_per_length_kgm = {kM, kM};
  in.flap_stiffness_Nm2 = {kEIf, kEIf};
  in.edge_stiffness_Nm2 = {kEIe, kEIe};
  in.flap1_shape = {2.0, -4.0 / 3.0, 1.0 / 3.0, 0.0, 0.0};
  in.flap2_shape = {0.0, 0.0, 0.0, 0.0, 1.0};
  in.edge1_shape = in.flap1_shape;
  in.damping_ratio = {0.01, 0.01, 0.01};
  in.hub_radius_m = 0.0;
  in.tip_radius_m = kL;
  in.n_nodes = n_nodes;
  return d;
}

aero::RotorDefinition one_blade_rotor(int n_aero) {
  aero::RotorDefinition r;
  r.n_blades = 1;
  r.hub_radius_m = 0.0;
  for (int j = 0; j < n_aero; ++j) {
    aero::BladeNode n;
    n.span_m = kL * j / (n_aero - 1);
    n.chord_m = 1.0;
    r.blade.nodes.push_back(n);
  }
  return r;
}

// The BEM's output with a uniform load per length, fn along e_n (out of plane) and ft along e_t.
aero::RotorAeroOutput uniform_load(int n_aero, double fn, double ft) {
  aero::RotorAeroOutput o;
  o.n_blades = 1;
  o.n_nodes = n_aero;
  o.nodes.assign(static_cast<std::size_t>(n_aero), aero::BladeNodeOutput{});
  for (auto& n : o.nodes) {
    n.fn_Nm = fn;
    n.ft_Nm = ft;
  }
  return o;
}

// The Ritz (modal) closed form on the two flap polynomials: Q_i = w L sum_p c_p / (p + 1),
// K_ij = EI / L^3 sum_p sum_r c_p c_r p (p - 1) r (r - 1) / (p + r - 3); tip = q_1 + q_2.
double ritz_tip(double w, double EI) {
  const std::array<double, 5> c1 = {2.0, -4.0 / 3.0, 1.0 / 3.0, 0.0, 0.0}, c2 = {0.0, 0.0, 0.0, 0.0, 1.0};
  const std::array<double, 5>* c[2] = {&c1, &c2};
  Eigen::Matrix2d K;
  Eigen::Vector2d Q;
  for (int i = 0; i < 2; ++i) {
    Q(i) = 0.0;
    for (int p = 2; p <= 6; ++p) Q(i) += w * kL * (*c[i])[static_cast<std::size_t>(p - 2)] / (p + 1);
    for (int k = 0; k < 2; ++k) {
      double s = 0.0;
      for (int p = 2; p <= 6; ++p)
        for (int r = 2; r <= 6; ++r)
          s += (*c[i])[static_cast<std::size_t>(p - 2)] * (*c[k])[static_cast<std::size_t>(r - 2)] * p * (p - 1) * r * (r - 1) /
               (p + r - 3.0);
      K(i, k) = EI / (kL * kL * kL) * s;
    }
  }
  const Eigen::Vector2d q = K.partialPivLu().solve(Q);
  return q.sum();
}

struct Static {
  double oop = 0.0, ip = 0.0, residual = 0.0;
};

// The static deflection K_eff q = F_b(0) at rest (no rotation, no gravity), and the blade rows'
// residual there.
Static static_deflection(double pitch_rad, double fn, double ft) {
  const int n_aero = 61;
  const ElasticBlades b(uniform_blade(400), one_blade_rotor(n_aero), 0.0);
  aero::RotorKinematics kin;
  kin.set_collective_pitch(pitch_rad);
  const aero::RotorAeroOutput load = uniform_load(n_aero, fn, ft);
  coupling::ElasticBladeTerms t = b.make_terms();
  coupling::ElasticBladeSnapshot snap;
  const VecX zero = VecX::Zero(3);
  b.evaluate(kin, load, zero, zero, t, snap);
  const VecX q = b.stiffness(kin, 0).partialPivLu().solve(t.F_b);
  b.evaluate(kin, load, q, zero, t, snap);
  return {snap.oop_tip_m[0], snap.ip_tip_m[0], t.F_b.norm()};
}

}  // namespace

TEST(ElasticBlades, StaticTipDeflectionUnderUniformLoadMatchesTheModalClosedForm) {
  // 1 kN/m out of plane at zero pitch: the flap modes. Euler-Bernoulli uniform cantilever,
  // w(L) = q L^4 / (8 EI) = 1000 * 60^4 / 8e10 = 0.162 m; the Ritz solution on the two flap
  // shapes is the same (flap 1 is the exact static shape: no truncation error); fowtsim's sums
  // (ElastoDyn's 400 midpoint nodes, the BEM's 61 trapezoidal load nodes, shapes interpolated
  // linearly between the structural nodes) within 0.2 %.
  const double w = 1000.0, eb = w * std::pow(kL, 4) / (8.0 * kEIf);
  EXPECT_NEAR(ritz_tip(w, kEIf) / eb, 1.0, 1e-12);
  const Static s = static_deflection(0.0, w, 0.0);
  std::printf("  tip %.6f m, q L^4 / 8 EI %.6f m (%+.4f %%)\n", s.oop, eb, 100.0 * (s.oop / eb - 1.0));
  EXPECT_NEAR(s.oop / eb, 1.0, 2e-3) << s.oop;
  EXPECT_NEAR(s.ip, 0.0, 1e-9);
  EXPECT_LT(s.residual, 1e-6 * w * kL);  // the blade rows balance at that deflection
}

TEST(ElasticBlades, PitchTurnsTheLoadOntoTheEdgeMode) {
  // Pitched 90 deg, an out-of-plane load is edgewise for the blade: w(L) = q L^4 / (8 EI_edge)
  // = 0.054 m; a driving in-plane load at 90 deg is flapwise, against y_c (towards the leading
  // edge): IPDefl = -q L^4 / (8 EI_flap).
  const double w = 1000.0;
  const Static s = static_deflection(0.5 * kPi, w, 0.0);
  EXPECT_NEAR(s.oop / (w * std::pow(kL, 4) / (8.0 * kEIe)), 1.0, 2e-3) << s.oop;
  const Static t = static_deflection(0.5 * kPi, 0.0, w);
  EXPECT_NEAR(t.ip / (-w * std::pow(kL, 4) / (8.0 * kEIf)), 1.0, 2e-3) << t.ip;
  // At zero pitch a driving load bends the edge mode towards the leading edge, -y_c.
  const Static u = static_deflection(0.0, 0.0, w);
  EXPECT_NEAR(u.ip / (-w * std::pow(kL, 4) / (8.0 * kEIe)), 1.0, 2e-3) << u.ip;
}

TEST(ElasticBlades, RootMomentOfTheBladesWeightIsTheCantileversClosedForm) {
  // The root moments add the gravity (and centrifugal) loads of the blade to the BEM's
  // aerodynamic root moments (none in this output): a horizontal blade's weight.
  const ElasticBlades b(uniform_blade(400), one_blade_rotor(61), 9.81);
  aero::RotorKinematics kin;
  kin.azimuth_rad = 0.5 * kPi;  // blade 1 horizontal (towards -y): its weight is edgewise at zero pitch
  const aero::RotorAeroOutput none = uniform_load(61, 0.0, 0.0);
  coupling::ElasticBladeTerms t = b.make_terms();
  coupling::ElasticBladeSnapshot snap;
  const VecX zero = VecX::Zero(3);
  b.evaluate(kin, none, zero, zero, t, snap);
  // The weight m g L at L/2: root moment m g L^2 / 2 = 300 * 9.81 * 3600 / 2 = 5.297e6 N m, in
  // plane (about x_c); e_t = x_s x e_r with e_r = -y is -z (down): the weight is along +e_t, as
  // a driving force, RootMxc > 0. The midpoint sum of m r is exact for the uniform blade.
  EXPECT_NEAR(snap.root_mxc_Nm[0] / (kM * 9.81 * kL * kL / 2.0), 1.0, 1e-6) << snap.root_mxc_Nm[0];
  EXPECT_NEAR(snap.root_myc_Nm[0], 0.0, 1e-6);
}
