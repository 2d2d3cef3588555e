// The floating platform's rigid-body dynamics with no loads but its own inertia: a torque-free
// asymmetric body. Angular momentum in the global frame and kinetic energy are invariants of the
// exact motion (Euler's equations), so both integrators must keep them.
#include <gtest/gtest.h>

#include "coupling/arkode_integrator.hpp"
#include "coupling/floating_platform.hpp"
#include "coupling/hht_integrator.hpp"

using namespace fowt;
using namespace fowt::coupling;

namespace {
std::unique_ptr<FloatingPlatform> free_body() {
  structure::MassProperties p;
  p.mass_kg = 1000.0;
  p.cog_m = Vec3::Zero();
  p.inertia_cog_kgm2 = Vec3(100.0, 200.0, 300.0).asDiagonal();
  structure::RigidBody body(p, 0.0);
  return std::make_unique<FloatingPlatform>(std::move(body), nullptr, Ramp(),
                                            std::array<bool, 6>{true, true, true, true, true, true});
}

Vec3 momentum(const DynamicState& s) {
  const RigidMotion m = FloatingPlatform::unpack(s.q, s.v);
  const Mat3 I = m.orientation * Vec3(100.0, 200.0, 300.0).asDiagonal() * m.orientation.transpose();
  return I * m.omega_rads;
}
}  // namespace

TEST(RigidBodyDynamics, TorqueFreeBodyKeepsAngularMomentumHht) {
  auto sys = free_body();
  HhtOptions o;
  o.alpha = 0.0;
  o.newton_tol = 1e-12;
  HhtIntegrator hht(*sys, o);
  DynamicState s;
  s.q = FloatingPlatform::pack_position(Vec3::Zero(), Mat3::Identity());
  s.v = VecX::Zero(6);
  s.v.segment<3>(3) = Vec3(0.1, 1.0, 0.05);  // near the unstable intermediate axis: a hard case
  hht.initialise(s);
  const Vec3 L0 = momentum(s);
  for (int i = 0; i < 2000; ++i) hht.step(s, 0.005);
  EXPECT_LT((momentum(s) - L0).norm(), 2e-3 * L0.norm());
}

TEST(RigidBodyDynamics, TorqueFreeBodyKeepsAngularMomentumArkode) {
  auto sys = free_body();
  ArkodeOptions o;
  o.rtol = 1e-9;
  o.atol = 1e-12;
  ArkodeIntegrator ark(*sys, o);
  DynamicState s;
  s.q = FloatingPlatform::pack_position(Vec3::Zero(), Mat3::Identity());
  s.v = VecX::Zero(6);
  s.v.segment<3>(3) = Vec3(0.1, 1.0, 0.05);
  ark.initialise(s);
  const Vec3 L0 = momentum(s);
  for (int i = 0; i < 10; ++i) ark.step(s, 1.0);
  EXPECT_LT((momentum(s) - L0).norm(), 1e-6 * L0.norm());
}
