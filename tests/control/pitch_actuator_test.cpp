// Pitch actuator: exact step responses of the linear models (closed forms of the first- and
// second-order lag), and the rate and position limits.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "control/pitch_actuator.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

using namespace fowt;
using namespace fowt::control;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

TEST(PitchActuator, SecondOrderStepMatchesTheClosedForm) {
  // theta(t) = 1 - e^(-zeta wn t) (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t), wd = wn sqrt(1 - zeta^2)
  // (unit step of an underdamped second-order system); critically and over-damped forms likewise.
  for (double zeta : {0.3, 0.7, 1.0, 1.6}) {
    PitchActuatorParams p;
    p.model = PitchActuatorParams::Model::second_order;
    p.natural_freq_rads = 5.0;
    p.damping_ratio = zeta;
    p.max_rate_rads = kInf;
    p.max_pitch_rad = 10.0;
    PitchActuator a(p);
    a.reset({0.0, 0.0, 0.0});
    const double wn = 5.0;
    double t = 0.0;
    for (int k = 0; k < 200; ++k) {
      a.advance(0.0125, {1.0, 1.0, 1.0});
      t += 0.0125;
      double exact;
      if (zeta < 1.0) {
        const double wd = wn * std::sqrt(1.0 - zeta * zeta);
        exact = 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
      } else if (zeta == 1.0) {
        exact = 1.0 - std::exp(-wn * t) * (1.0 + wn * t);
      } else {
        const double q = wn * std::sqrt(zeta * zeta - 1.0);
        const double r1 = -zeta * wn + q, r2 = -zeta * wn - q;
        exact = 1.0 + (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r1 - r2);
      }
      ASSERT_NEAR(a.state().pitch_rad[1], exact, 1e-10) << "zeta " << zeta << " t " << t;
    }
  }
}

TEST(PitchActuator, FirstOrderStepAndRateAndPositionLimits) {
  PitchActuatorParams p;
  p.model = PitchActuatorParams::Model::first_order;
  p.time_constant_s = 0.2;
  p.max_rate_rads = kInf;
  PitchActuator a(p);
  a.reset({0.0, 0.0, 0.0});
  a.advance(0.5, {0.4, 0.4, 0.4});
  EXPECT_NEAR(a.state().pitch_rad[0], 0.4 * (1.0 - std::exp(-0.5 / 0.2)), 1e-12);  // exp(-t/tau)

  // Rate limit 8 deg/s (Jonkman 2009 ch. 7) for every model; position limit 90 deg.
  for (auto model : {PitchActuatorParams::Model::ideal, PitchActuatorParams::Model::first_order,
                     PitchActuatorParams::Model::second_order}) {
    PitchActuatorParams q;
    q.model = model;
    q.natural_freq_rads = 20.0;
    PitchActuator b(q);
    b.reset({0.0, 0.0, 0.0});
    double prev = 0.0;
    for (int k = 0; k < 1600; ++k) {
      b.advance(0.0125, {3.0, 3.0, 3.0});  // beyond the 90 deg stop
      const double th = b.state().pitch_rad[2];
      ASSERT_LE(th - prev, 0.1396263 * 0.0125 * (1.0 + 1e-9));
      ASSERT_LE(th, 1.570796);
      ASSERT_LE(std::abs(b.state().rate_rads[2]), 0.1396263 * (1.0 + 1e-9));
      prev = th;
    }
    EXPECT_EQ(prev, 1.570796);  // 20 s at 8 deg/s reaches the stop
  }
  PitchActuatorParams bad;
  bad.model = PitchActuatorParams::Model::second_order;
  bad.damping_ratio = -1.0;
  EXPECT_THROW(PitchActuator x(bad), InputError);
}

TEST(PitchActuator, DerivativeIsTheLinearModel) {
  PitchActuatorParams p;
  p.model = PitchActuatorParams::Model::second_order;
  p.natural_freq_rads = 4.0;
  p.damping_ratio = 0.5;
  PitchActuator a(p);
  PitchActuatorState x;
  x.pitch_rad = {0.1, 0.2, 0.3};
  x.rate_rads = {0.01, 0.0, -0.02};
  const PitchActuatorState d = a.derivative(x, {0.2, 0.2, 0.2});
  EXPECT_DOUBLE_EQ(d.pitch_rad[0], 0.01);
  EXPECT_DOUBLE_EQ(d.rate_rads[0], 16.0 * 0.1 - 2.0 * 0.5 * 4.0 * 0.01);
  EXPECT_DOUBLE_EQ(d.rate_rads[2], 16.0 * -0.1 - 2.0 * 0.5 * 4.0 * -0.02);
}

// One actuator per blade: three different commands (a cyclic pitch, one blade into its rate
// limit) move each blade as that command alone would move all three (the same bits), for every
// model.
TEST(PitchActuator, EachBladeFollowsItsOwnCommand) {
  for (auto model : {PitchActuatorParams::Model::ideal, PitchActuatorParams::Model::first_order,
                     PitchActuatorParams::Model::second_order}) {
    PitchActuatorParams p;
    p.model = model;
    p.natural_freq_rads = 20.0;
    p.min_pitch_rad = -0.2;
    PitchActuator all(p);
    all.reset({0.05, 0.05, 0.05});
    PitchActuator one[3] = {PitchActuator(p), PitchActuator(p), PitchActuator(p)};
    for (auto& a : one) a.reset({0.05, 0.05, 0.05});
    for (int k = 0; k < 400; ++k) {
      const double t = 0.0125 * k;
      const std::array<double, 3> cmd = {0.05 + 0.035 * std::sin(1.3 * t), 0.05 + 0.035 * std::sin(1.3 * t + 2.0944),
                                         t < 1.0 ? 0.05 : 0.9};  // blade 3: a step the rate limit spreads
      all.advance(0.0125, cmd);
      for (std::size_t b = 0; b < 3; ++b) {
        one[b].advance(0.0125, {cmd[b], cmd[b], cmd[b]});
        ASSERT_EQ(all.state().pitch_rad[b], one[b].state().pitch_rad[0]) << "blade " << b + 1 << " t " << t;
        ASSERT_EQ(all.state().rate_rads[b], one[b].state().rate_rads[0]) << "blade " << b + 1 << " t " << t;
      }
    }
    EXPECT_NE(all.state().pitch_rad[0], all.state().pitch_rad[1]);
    EXPECT_LT(all.state().pitch_rad[2], 0.9);  // still rate-limited on its way
    EXPECT_GT(all.state().pitch_rad[2], 0.3);
  }
}
