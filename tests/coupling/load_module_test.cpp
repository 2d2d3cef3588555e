// The load-module contract (coupling/load_module.hpp), shown with a module the code base does not
// have: a linear surge spring with a dashpot, added to a free rigid body by one line, as
// docs/architecture.md describes. Checked against the closed-form damped oscillator.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/channels.hpp"
#include "coupling/floating_platform.hpp"
#include "coupling/hht_integrator.hpp"
#include "coupling/load_module.hpp"
#include "coupling/module_additional.hpp"

using namespace fowt;
using namespace fowt::coupling;

namespace {

constexpr double kMass = 2.0e6;       // kg
constexpr double kStiffness = 8.0e4;  // N/m
constexpr double kDamping = 4.0e4;    // N s/m

/// F_x = -k x - c v on the reference point, with its own channel and a count of accepted steps.
class SurgeSpring final : public LoadModule {
 public:
  LoadStage stage() const override { return LoadStage::mooring; }
  std::string name() const override { return "surge_spring"; }
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override {
    (void)M;
    (void)out;
    force_N_ = -kStiffness * s.body.position_m.x() - kDamping * s.body.velocity_ms.x();
    F(0) += force_N_;
  }
  void add_tangent(const LoadState& s, MatX& C, MatX& K) const override {
    (void)s;
    K(0, 0) += kStiffness;
    C(0, 0) += kDamping;
  }
  void add_linearisation(const RigidMotion& pose, LinearContribution& lc) override {
    (void)pose;
    lc.stiffness(0, 0) += kStiffness;
    lc.damping(0, 0) += kDamping;
  }
  void accept_step(const LoadState& s, PlatformSnapshot& out) override {
    (void)s;
    (void)out;
    ++accepted_;
  }
  void add_channels(std::vector<Channel>& c) const override {
    c.push_back({{"SpringFx", "N"}, [this](const PlatformSnapshot&, const VecX&) { return force_N_; }});
  }
  void add_default_channels(std::vector<std::string>& names) const override { names.push_back("SpringFx"); }
  long accepted() const { return accepted_; }

 private:
  double force_N_ = 0.0;
  long accepted_ = 0;
};

std::unique_ptr<FloatingPlatform> free_body() {
  structure::MassProperties p;
  p.mass_kg = kMass;
  p.cog_m = Vec3::Zero();
  p.inertia_cog_kgm2 = Vec3(1e9, 1e9, 1e9).asDiagonal();
  return std::make_unique<FloatingPlatform>(structure::RigidBody(p, 0.0), nullptr, Ramp(),
                                            std::array<bool, 6>{true, false, false, false, false, false});
}

}  // namespace

TEST(LoadModule, AddedByOneLineItsLoadsTangentLinearisationAndChannelsReachThePlatform) {
  auto p = free_body();
  auto& spring = static_cast<SurgeSpring&>(p->add(std::make_unique<SurgeSpring>()));  // the one line
  VecX q = FloatingPlatform::pack_position(Vec3(0.5, 0, 0), Mat3::Identity()), v = VecX::Zero(6);
  v(0) = 0.1;
  MatX M, C, K;
  VecX F;
  p->evaluate(0.0, q, v, M, F);
  EXPECT_DOUBLE_EQ(F(0), -kStiffness * 0.5 - kDamping * 0.1);
  EXPECT_DOUBLE_EQ(M(0, 0), kMass);
  p->tangent(0.0, q, v, C, K);
  EXPECT_DOUBLE_EQ(K(0, 0), kStiffness);
  EXPECT_DOUBLE_EQ(C(0, 0), kDamping);
  const LinearContribution lc = p->linearise(FloatingPlatform::unpack(q, v));
  EXPECT_DOUBLE_EQ(lc.stiffness(0, 0), kStiffness);
  const auto names = default_channel_names(*p);
  EXPECT_NE(std::find(names.begin(), names.end(), "SpringFx"), names.end());
  bool found = false;
  for (const Channel& c : available_channels(*p))
    if (c.info.name == "SpringFx") {
      found = true;
      EXPECT_DOUBLE_EQ(c.value(p->snapshot(), VecX::Zero(6)), F(0));
    }
  EXPECT_TRUE(found);
  (void)spring;
}

// Closed form: x(t) = x0 e^{-zeta w t} cos(w_d t) + ... with w = sqrt(k/m), zeta = c / (2 sqrt(k m)),
// w_d = w sqrt(1 - zeta^2); released from rest at x0 the response is
// x0 e^{-zeta w t} (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t).
TEST(LoadModule, IntegratedLikeAnyOtherLoadTheDampedOscillatorMatchesItsClosedForm) {
  auto p = free_body();
  auto& spring = static_cast<SurgeSpring&>(p->add(std::make_unique<SurgeSpring>()));
  HhtOptions o;
  o.alpha = 0.0;  // trapezoidal: no numerical damping
  o.newton_tol = 1e-12;
  HhtIntegrator hht(*p, o);
  DynamicState s;
  const double x0 = 1.0;
  s.q = FloatingPlatform::pack_position(Vec3(x0, 0, 0), Mat3::Identity());
  s.v = VecX::Zero(6);
  hht.initialise(s);
  p->begin_run(0.0, s.q, s.v);
  const double w = std::sqrt(kStiffness / kMass), zeta = kDamping / (2.0 * std::sqrt(kStiffness * kMass));
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  const double h = 0.01;
  const int n = 6000;  // 60 s, about 1.2 periods (T = 2 pi sqrt(m/k) = 31.4 s)
  double worst = 0.0;
  for (int i = 1; i <= n; ++i) {
    hht.step(s, h);
    p->accept_step(s.t_s, s.q, s.v);
    const double t = i * h;
    const double x = x0 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
    worst = std::max(worst, std::abs(s.q(0) - x));
  }
  // The trapezoidal rule's period error is (w h)^2 / 12 = 3.3e-7 relative: about 4e-6 rad of phase
  // over 60 s, 2e-6 m at x0 = 1 m (measured 2.1e-6).
  EXPECT_LT(worst, 5e-6 * x0);
  EXPECT_EQ(spring.accepted(), n);
}

// The stage, not the order of adding, fixes where a module's loads are summed: two platforms built
// in opposite orders give bit-identical forces.
TEST(LoadModule, SummationOrderIsFixedByTheStagesNotByTheOrderOfAdding) {
  AdditionalLoads extra;
  extra.preload << 1.0 / 3.0, 0, 0, 0, 0, 0;
  extra.stiffness(0, 0) = 7.0e3 / 3.0;
  auto a = free_body(), b = free_body();
  a->add(std::make_unique<SurgeSpring>());
  a->add(std::make_unique<AdditionalLoadsModule>(extra));
  b->add(std::make_unique<AdditionalLoadsModule>(extra));
  b->add(std::make_unique<SurgeSpring>());
  ASSERT_EQ(a->modules().front()->name(), "surge_spring");
  ASSERT_EQ(b->modules().front()->name(), "surge_spring");
  VecX q = FloatingPlatform::pack_position(Vec3(0.123456789, 0, 0), Mat3::Identity()), v = VecX::Zero(6);
  v(0) = 0.0987654321;
  MatX M;
  VecX Fa, Fb;
  a->evaluate(0.0, q, v, M, Fa);
  b->evaluate(0.0, q, v, M, Fb);
  EXPECT_EQ(Fa(0), Fb(0));
}
