// NREL 5 MW baseline controller: torque law, generator-speed filter, gain-scheduled PI with
// anti-windup and rate limit, initialisation at an operating point, checkpoints.
// Sources: Jonkman et al. (2009) NREL/TP-500-38060 ch. 7 ("J09"); data/nrel5mw/README.md,
// "Controller (no DISCON.IN)" ("REF") for the floating (OC3-Hywind) values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/baseline_controller.hpp"
#include "control/low_pass_filter.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

using namespace fowt;
using namespace fowt::control;

namespace {

const BaselineControllerParams kLand = BaselineControllerParams::nrel5mw_land();
const BaselineControllerParams kFloat = BaselineControllerParams::nrel5mw_oc3_floating();
constexpr double kDt = 0.0125;  // OpenFAST DT of the OC4 case (REF, .fst)

ControllerInput at(double t, double gen_speed, double pitch) {
  ControllerInput in;
  in.time_s = t;
  in.gen_speed_rads = gen_speed;
  in.rotor_speed_rads = gen_speed / 97.0;
  in.blade_pitch_rad = {pitch, pitch, pitch};
  return in;
}

// Torque on both sides of a speed w, at pitch 0.
double jump_at(const BaselineController& c, double w) {
  const double eps = 1e-7;
  return c.torque_law(w + eps, 0.0) - c.torque_law(w - eps, 0.0);
}

}  // namespace

TEST(BaselineTorqueLaw, PresetValuesFromTheSources) {
  // J09 ch. 7 / REF: the two presets differ only in KP, KI and the region-3 mode.
  EXPECT_DOUBLE_EQ(kLand.kp_s, 0.01882681);
  EXPECT_DOUBLE_EQ(kLand.ki, 0.008068634);
  EXPECT_DOUBLE_EQ(kFloat.kp_s, 0.006275604);
  EXPECT_DOUBLE_EQ(kFloat.ki, 0.0008965149);
  EXPECT_NEAR(kLand.gain_schedule_pitch_rad * kRadToDeg, 6.302336, 1e-5);  // J09: theta_K = 6.302336 deg
  EXPECT_NEAR(kFloat.region3_torque_Nm, 43093.55, 0.01);                   // REF: 5,296,610 W / 122.9096 rad/s
  EXPECT_NEAR(kLand.max_pitch_rate_rads * kRadToDeg, 8.0, 1e-5);          // J09: 8 deg/s
}

TEST(BaselineTorqueLaw, RegionValues) {
  const BaselineController land(kLand), flt(kFloat);
  // Region 2: Q = k w^2, k = 2.332287 N m/(rad/s)^2 (J09 ch. 7; REF).
  for (double w : {92.0, 100.0, 110.0, 118.0}) {
    EXPECT_EQ(land.torque_region(w, 0.0), TorqueRegion::region2) << w;
    EXPECT_NEAR(land.torque_law(w, 0.0), 2.332287 * w * w, 1e-9 * w * w) << w;
    EXPECT_EQ(flt.torque_law(w, 0.0), land.torque_law(w, 0.0)) << w;
  }
  // Region 1 below cut-in (70.16224 rad/s, J09): no torque.
  EXPECT_EQ(land.torque_law(50.0, 0.0), 0.0);
  // Region 3, land: constant mechanical power 5.296610 MW (J09 ch. 7).
  for (double w : {121.6805, 122.9096, 126.0, 130.0}) {
    EXPECT_NEAR(land.torque_law(w, 0.0) * w, 5296610.0, 1e-6) << w;
  }
  // Region 3, floating: constant torque 43,094 N m (REF).
  for (double w : {121.6805, 122.9096, 130.0}) EXPECT_NEAR(flt.torque_law(w, 0.0), 43093.55, 0.01) << w;
  // Region 3 is also entered when the previous pitch command is >= 1 deg (J09 ch. 7; REF).
  EXPECT_EQ(land.torque_region(100.0, 0.01745329), TorqueRegion::region3);
  EXPECT_EQ(land.torque_region(100.0, 0.0174), TorqueRegion::region2);
  EXPECT_NEAR(flt.torque_law(100.0, 0.02), 43093.55, 0.01);
  // Region 2.5: the induction-generator line through rated torque at rated speed with 10 % slip
  // (J09 ch. 7): zero torque at the synchronous speed 121.6805 / 1.1 rad/s.
  EXPECT_NEAR(land.derived().sync_speed_rads, 121.6805 / 1.1, 1e-12);
  EXPECT_NEAR(land.derived().region25_slope_Nms * (121.6805 - land.derived().sync_speed_rads),
              5296610.0 / 121.6805, 1e-6);
}

TEST(BaselineTorqueLaw, ContinuousAtEveryRegionBoundary) {
  const BaselineController land(kLand);
  const BaselineDerived& d = land.derived();
  // The boundaries in order (J09 ch. 7): cut-in < region-2 start < 2 -> 2.5 transition < rated.
  ASSERT_LT(kLand.cut_in_speed_rads, kLand.region2_start_speed_rads);
  ASSERT_LT(kLand.region2_start_speed_rads, d.region2_end_speed_rads);
  ASSERT_LT(d.region2_end_speed_rads, kLand.rated_speed_rads);
  EXPECT_EQ(land.torque_region(kLand.cut_in_speed_rads - 1e-6, 0.0), TorqueRegion::region1);
  EXPECT_EQ(land.torque_region(kLand.cut_in_speed_rads + 1e-6, 0.0), TorqueRegion::region1_5);
  EXPECT_EQ(land.torque_region(kLand.region2_start_speed_rads + 1e-6, 0.0), TorqueRegion::region2);
  EXPECT_EQ(land.torque_region(d.region2_end_speed_rads + 1e-6, 0.0), TorqueRegion::region2_5);
  EXPECT_EQ(land.torque_region(kLand.rated_speed_rads + 1e-6, 0.0), TorqueRegion::region3);
  // Jumps across each boundary: at most slope * 2e-7 rad/s (slopes < 4,000 N m/(rad/s)).
  EXPECT_NEAR(jump_at(land, kLand.cut_in_speed_rads), 0.0, 1e-3);          // 1 -> 1.5
  EXPECT_NEAR(jump_at(land, kLand.region2_start_speed_rads), 0.0, 1e-3);   // 1.5 -> 2
  EXPECT_NEAR(jump_at(land, d.region2_end_speed_rads), 0.0, 1e-3);         // 2 -> 2.5
  EXPECT_NEAR(jump_at(land, kLand.rated_speed_rads), 0.0, 1e-3);           // 2.5 -> 3 (constant power)
  // At the 2 -> 2.5 transition the parabola meets the line (definition of VS_TrGnSp, J09 ch. 7).
  const double wt = d.region2_end_speed_rads;
  EXPECT_NEAR(kLand.region2_gain_Nm_rads2 * wt * wt, d.region25_slope_Nms * (wt - d.sync_speed_rads), 1e-6);

  // Floating preset: continuous up to 2.5; at rated speed the 2.5 line reaches P/w_rated =
  // 43,528.8 N m while region 3 holds P/w_ref = 43,093.6 N m (REF): a published step of 435.3 N m
  // (1 %), which the torque-rate limit (15,000 N m/s) spreads over 29 ms.
  const BaselineController flt(kFloat);
  EXPECT_NEAR(jump_at(flt, kFloat.region2_start_speed_rads), 0.0, 1e-3);
  EXPECT_NEAR(jump_at(flt, flt.derived().region2_end_speed_rads), 0.0, 1e-3);
  EXPECT_NEAR(jump_at(flt, kFloat.rated_speed_rads), 5296610.0 / 122.9096 - 5296610.0 / 121.6805, 1e-3);
}

TEST(BaselineFilter, StepResponseIsExpOfCornerFrequency) {
  // J09 ch. 7 / REF: single-pole low-pass, corner 1.570796 rad/s (0.25 Hz), a = exp(-dt w_c).
  BaselineController c(kLand);
  c.reset(at(0.0, 100.0, 0.0));
  for (int k = 1; k <= 400; ++k) {
    const double t = k * kDt;
    c.update(at(t, 110.0, 0.0));
    EXPECT_NEAR(c.state().gen_speed_filtered_rads, 110.0 - 10.0 * std::exp(-1.570796 * t), 1e-9) << t;
  }
  // The block alone, with an uneven sample interval: exact at the sample times.
  LowPassFilter f{2.0, 0.0};
  double t = 0.0;
  for (double dt : {0.01, 0.3, 0.05, 1.0, 0.001}) {
    t += dt;
    f.step(1.0, dt);
    EXPECT_NEAR(f.y, 1.0 - std::exp(-2.0 * t), 1e-14);
  }
}

TEST(BaselinePitch, GainScheduleHalvesAtThetaK) {
  const BaselineController c(kLand);
  // J09 ch. 7: GK = 1/(1 + theta/theta_K), so GK(theta_K) = 1/2, GK(0) = 1.
  EXPECT_DOUBLE_EQ(c.gain_correction(kLand.gain_schedule_pitch_rad), 0.5);
  EXPECT_DOUBLE_EQ(c.gain_correction(0.0), 1.0);
  // The PI uses GK of the previous pitch command: at theta_prev = theta_K the output is
  // (KP e + KI I) / 2 (J09 ch. 7, DISCON logic).
  for (const auto& p : {kLand, kFloat}) {
    BaselineController pi(p);
    BaselineControllerState x;
    x.time_s = 10.0;
    x.gen_speed_filtered_rads = p.pitch_reference_speed_rads;
    const double thk = p.gain_schedule_pitch_rad;
    x.speed_error_integral_rad = thk / (0.5 * p.ki);  // the I term alone gives theta_K
    x.gen_torque_Nm = 43093.55;
    x.pitch_command_rad = {thk, thk, thk};
    pi.set_state(x);
    const double dw = 0.5;
    pi.update(at(10.0 + kDt, p.pitch_reference_speed_rads + dw, thk));
    const double e = (1.0 - std::exp(-kDt * p.speed_filter_corner_rads)) * dw;
    const double expected = 0.5 * (p.kp_s * e + p.ki * (x.speed_error_integral_rad + e * kDt));
    EXPECT_NEAR(pi.output().pitch_demand_rad[0], expected, 1e-14);
    EXPECT_NEAR(pi.state().speed_error_integral_rad, x.speed_error_integral_rad + e * kDt, 1e-12);
  }
}

TEST(BaselinePitch, RateLimitNeverExceededForASpeedErrorStep) {
  // J09 ch. 7: pitch rate limit 8 deg/s, applied against the measured pitch.
  ASSERT_LE(kLand.max_pitch_rate_rads, 8.0 * kDegToRad);  // 0.1396263 rad/s, rounded down
  const double max_step = kLand.max_pitch_rate_rads * kDt;
  for (double speed : {160.0, 100.0}) {  // a step up (pitch to feather) and down (pitch to fine)
    BaselineController c(kLand);
    const double theta0 = 0.2;
    c.reset(at(0.0, 122.9096, theta0));
    double pitch = theta0;
    int limited = 0;
    for (int k = 1; k <= 2000; ++k) {
      const double before = pitch;
      c.update(at(k * kDt, speed, pitch));  // ideal actuator: measured = last demand
      pitch = c.output().pitch_demand_rad[0];
      EXPECT_LE(std::abs(pitch - before), max_step * (1.0 + 1e-9)) << k;
      if (std::abs(std::abs(pitch - before) - max_step) < 1e-12) ++limited;
      EXPECT_GE(pitch, 0.0);
      EXPECT_LE(pitch, kLand.max_pitch_rad);
    }
    EXPECT_GT(limited, 10) << "the limit was active";
  }
}

TEST(BaselinePitch, IntegralSaturationKeepsPitchInLimitsAndRecoversWithoutWindup) {
  // Below rated for 200 s: the error integral would reach -22.9 rad/s * 200 s without the clamp
  // (J09 ch. 7: integral saturated so that the pitch stays within its limits).
  BaselineController c(kLand);
  c.reset(at(0.0, 100.0, 0.0));
  int k = 1;
  for (; k * kDt <= 200.0; ++k) {
    c.update(at(k * kDt, 100.0, c.output().pitch_demand_rad[0]));
    ASSERT_EQ(c.output().pitch_demand_rad[0], 0.0);
  }
  EXPECT_EQ(c.state().speed_error_integral_rad, 0.0);  // clamped at theta_min / (GK KI) = 0
  // A fresh controller at the same operating point sees the same future: no memory of the wait.
  BaselineController fresh(kLand);
  const double t0 = (k - 1) * kDt;
  fresh.reset(at(t0, c.state().gen_speed_filtered_rads, 0.0));
  EXPECT_NEAR(fresh.state().gen_torque_Nm, c.state().gen_torque_Nm, 1e-6);
  bool crossed = false;
  for (int j = 1; j <= 800; ++j) {
    const double t = t0 + j * kDt;
    c.update(at(t, 135.0, c.output().pitch_demand_rad[0]));
    fresh.update(at(t, 135.0, fresh.output().pitch_demand_rad[0]));
    ASSERT_NEAR(c.output().pitch_demand_rad[0], fresh.output().pitch_demand_rad[0], 1e-12) << t;
    // The pitch leaves fine pitch on the first sample with the filtered speed above the reference.
    if (!crossed && c.state().gen_speed_filtered_rads > kLand.pitch_reference_speed_rads) {
      crossed = true;
      EXPECT_GT(c.output().pitch_demand_rad[0], 0.0) << t;
    }
  }
  EXPECT_TRUE(crossed);

  // Far above rated for 60 s: the pitch climbs to 90 deg and stays there, the integral at its
  // upper clamp theta_max / (GK KI); when the speed falls the pitch leaves 90 deg at once.
  BaselineController h(kLand);
  h.reset(at(0.0, 122.9096, 0.1));
  int n = 1;
  for (; n * kDt <= 60.0; ++n) {
    h.update(at(n * kDt, 200.0, h.output().pitch_demand_rad[0]));
    ASSERT_LE(h.output().pitch_demand_rad[0], kLand.max_pitch_rad);
  }
  EXPECT_EQ(h.output().pitch_demand_rad[0], kLand.max_pitch_rad);
  const double gk = h.gain_correction(kLand.max_pitch_rad);
  EXPECT_NEAR(h.state().speed_error_integral_rad, kLand.max_pitch_rad / (gk * kLand.ki), 1e-9);
  // The filtered speed falls below the reference 1.24 s after the step to 110 rad/s; without the
  // clamp the integral (about 77 rad/s * 60 s) would hold the pitch at 90 deg for minutes.
  for (;; ++n) {
    h.update(at(n * kDt, 110.0, h.output().pitch_demand_rad[0]));
    if (h.state().gen_speed_filtered_rads < kLand.pitch_reference_speed_rads) break;
    ASSERT_EQ(h.output().pitch_demand_rad[0], kLand.max_pitch_rad);
  }
  EXPECT_LT(h.output().pitch_demand_rad[0], kLand.max_pitch_rad);
}

TEST(BaselineInit, StartingInEquilibriumDoesNotKick) {
  // At steady inputs the controller initialised there holds its demands (J09 ch. 7: the integral
  // starts at theta / (GK KI); torque starts on the law, not ramped from zero).
  struct Case { BaselineControllerParams p; double speed, pitch, torque; };
  for (const Case& cs : {Case{kLand, 122.9096, 0.1, 5296610.0 / 122.9096},
                         Case{kFloat, 122.9096, 0.1, 43093.55},
                         Case{kLand, 100.0, 0.0, 2.332287 * 1e4}}) {
    BaselineController c(cs.p);
    c.reset(at(5.0, cs.speed, cs.pitch));
    EXPECT_NEAR(c.output().gen_torque_Nm, cs.torque, 0.01);
    for (int k = 1; k <= 1600; ++k) {
      c.update(at(5.0 + k * kDt, cs.speed, cs.pitch));
      ASSERT_NEAR(c.output().pitch_demand_rad[0], cs.pitch, 1e-12) << k;
      ASSERT_NEAR(c.output().gen_torque_Nm, cs.torque, 0.01) << k;
    }
  }
}

TEST(BaselineInit, HoldsBetweenSamplesAndRestartsExactlyFromSavedStates) {
  BaselineController c(kFloat);
  c.reset(at(0.0, 120.0, 0.05));
  auto input = [](int k) {
    const double t = k * kDt;
    return at(t, 122.0 + 4.0 * std::sin(0.4 * t), 0.05 + 0.02 * std::sin(0.1 * t));
  };
  for (int k = 1; k <= 400; ++k) c.update(input(k));
  const ControllerOutput held = c.output();
  const ControllerOutput again = c.update(input(400));  // same time: zero-order hold
  EXPECT_EQ(again.gen_torque_Nm, held.gen_torque_Nm);
  EXPECT_EQ(again.pitch_demand_rad, held.pitch_demand_rad);

  const std::vector<double> saved = c.save_state();
  std::vector<ControllerOutput> first;
  for (int k = 401; k <= 800; ++k) first.push_back(c.update(input(k)));
  BaselineController d(kFloat);
  d.restore_state(saved);
  EXPECT_EQ(d.output().gen_torque_Nm, held.gen_torque_Nm);
  for (int k = 401; k <= 800; ++k) {
    const ControllerOutput o = d.update(input(k));
    ASSERT_EQ(o.gen_torque_Nm, first[static_cast<std::size_t>(k - 401)].gen_torque_Nm);
    ASSERT_EQ(o.pitch_demand_rad, first[static_cast<std::size_t>(k - 401)].pitch_demand_rad);
  }
  EXPECT_THROW(d.restore_state({1.0, 2.0}), Error);
}

TEST(BaselineInit, TorqueRateAndMaximumLimits) {
  // J09 ch. 7: |dQ/dt| <= 15,000 N m/s and Q <= 47,402.91 N m.
  BaselineController c(kLand);
  c.reset(at(0.0, 100.0, 0.0));
  double q = c.output().gen_torque_Nm;
  for (int k = 1; k <= 800; ++k) {
    c.update(at(k * kDt, 122.5, 0.0));
    EXPECT_LE(std::abs(c.output().gen_torque_Nm - q), 15000.0 * kDt * (1.0 + 1e-12));
    q = c.output().gen_torque_Nm;
  }
  EXPECT_NEAR(q, c.torque_law(c.state().gen_speed_filtered_rads, 0.0), 1e-6);
  // Constant power at a low speed with the pitch above 1 deg asks for P / 80 = 66 kN m: capped.
  BaselineController m(kLand);
  m.reset(at(0.0, 80.0, 0.1));
  EXPECT_DOUBLE_EQ(m.output().gen_torque_Nm, 47402.91);
}

TEST(BaselineParams, ValidationNamesEveryBadField) {
  BaselineControllerParams p = kLand;
  p.ki = -1.0;
  p.max_pitch_rad = -0.5;
  p.region2_start_speed_rads = 60.0;
  try {
    BaselineController c(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("control.baseline.ki"), std::string::npos) << m;
    EXPECT_NE(m.find("control.baseline.max_pitch_rad"), std::string::npos) << m;
    EXPECT_NE(m.find("control.baseline.region2_start_speed_rads"), std::string::npos) << m;
  }
  BaselineController c(kLand);
  EXPECT_THROW(c.update(at(1.0, 100.0, 0.0)), Error);  // before reset
}

// The quadratic gain schedule of the DTU Wind Energy controller, GK = 1/(1 + theta/KK1 + theta^2/KK2)
// (Hansen & Henriksen 2013; DTU 10 MW constants KK1 198.32888 deg, KK2 693.22213 deg^2,
// turbines/dtu10mw/README.md), and the NREL presets unchanged by it (KK2 = infinity).
TEST(BaselinePitch, QuadraticGainScheduleAndNrelPresetsUnchanged) {
  // NREL presets: KK2 is infinite and GK is bit-identical to 1/(1 + theta/theta_K).
  for (const auto& p : {kLand, kFloat}) {
    EXPECT_TRUE(std::isinf(p.gain_schedule_quadratic_rad2));
    const BaselineController c(p);
    for (double th : {0.0, 0.01, 0.05, 0.1099965, 0.3, 0.7, 1.5}) {
      const double linear = 1.0 / (1.0 + th / p.gain_schedule_pitch_rad);
      EXPECT_EQ(c.gain_correction(th), linear) << th;
    }
  }
  // DTU 10 MW preset: the DTU WE controller evaluates the schedule in degrees.
  const BaselineControllerParams dtu = BaselineControllerParams::dtu10mw_land();
  const BaselineController c(dtu);
  for (double th_deg : {0.0, 4.502, 10.0, 15.2, 22.975}) {
    const double expected = 1.0 / (1.0 + th_deg / 198.32888 + th_deg * th_deg / 693.22213);
    EXPECT_NEAR(c.gain_correction(th_deg * kDegToRad), expected, 1e-14) << th_deg;
  }
  // A hand value: at 10 deg, GK = 1/(1 + 0.0504213 + 0.1442539) = 0.8370476.
  EXPECT_NEAR(c.gain_correction(10.0 * kDegToRad), 0.8370476, 1e-6);
  // And the PI uses it: from the I term alone at theta_prev, the output is GK (KP e + KI I).
  BaselineController pi(dtu);
  BaselineControllerState x;
  const double th = 10.0 * kDegToRad;
  const double gk = c.gain_correction(th);
  x.time_s = 10.0;
  x.gen_speed_filtered_rads = dtu.pitch_reference_speed_rads;
  x.speed_error_integral_rad = th / (gk * dtu.ki);
  x.gen_torque_Nm = dtu.rated_power_W / dtu.pitch_reference_speed_rads;
  x.pitch_command_rad = {th, th, th};
  pi.set_state(x);
  const double dw = 0.2;
  pi.update(at(10.0 + kDt, dtu.pitch_reference_speed_rads + dw, th));
  const double e = (1.0 - std::exp(-kDt * dtu.speed_filter_corner_rads)) * dw;
  const double expected = gk * (dtu.kp_s * e + dtu.ki * (x.speed_error_integral_rad + e * kDt));
  EXPECT_NEAR(pi.output().pitch_demand_rad[0], expected, 1e-14);
}

TEST(BaselineParams, QuadraticScheduleMustBePositive) {
  BaselineControllerParams p = BaselineControllerParams::dtu10mw_land();
  p.gain_schedule_quadratic_rad2 = 0.0;
  EXPECT_THROW(BaselineController{p}, InputError);
  p.gain_schedule_quadratic_rad2 = std::nan("");
  EXPECT_THROW(BaselineController{p}, InputError);
}

// The DTU 10 MW preset: values from the sources (turbines/dtu10mw/README.md), on the HSS (N = 50).
TEST(BaselineTorqueLaw, Dtu10mwPresetValuesAndContinuity) {
  const BaselineControllerParams p = BaselineControllerParams::dtu10mw_land();
  EXPECT_DOUBLE_EQ(p.region2_gain_Nm_rads2, 88.18387);        // ROSCO VS_Rgn2K
  EXPECT_DOUBLE_EQ(p.pitch_reference_speed_rads, 50.26548);   // ROSCO PC_RefSpd, 9.6 rpm
  EXPECT_NEAR(p.region2_start_speed_rads / 50.0 * 30.0 / kPi, 6.0, 1e-12);  // minimum 6 rpm
  EXPECT_NEAR(p.rated_power_W * 0.94, 10.0e6, 1e-6);          // 10 MW electrical at 94 %
  EXPECT_NEAR(p.kp_s * 50.0, 0.524485, 1e-15);                 // DTU WE, rotor-speed gains
  EXPECT_NEAR(p.ki * 50.0, 0.141233, 1e-15);
  const BaselineController c(p);
  const BaselineDerived& d = c.derived();
  ASSERT_LT(p.region2_start_speed_rads, d.region2_end_speed_rads);
  ASSERT_LT(d.region2_end_speed_rads, p.rated_speed_rads);
  // Jumps across each boundary: at most the steepest adjacent slope x 2e-7 rad/s (jump_at's +-1e-7);
  // the steep region 1.5 (3.3e5 N m/(rad/s)) and the 1 % slip region 2.5 (4.7e5) set the bound.
  const double bound15 = 1.5 * d.region15_slope_Nms * 2e-7, bound25 = 1.5 * d.region25_slope_Nms * 2e-7;
  EXPECT_NEAR(jump_at(c, p.cut_in_speed_rads), 0.0, bound15);
  EXPECT_NEAR(jump_at(c, p.region2_start_speed_rads), 0.0, bound15);
  EXPECT_NEAR(jump_at(c, d.region2_end_speed_rads), 0.0, bound25);
  EXPECT_NEAR(jump_at(c, p.rated_speed_rads), 0.0, bound25);  // 2.5 -> 3 (constant power)
  // At the 2 -> 2.5 transition the parabola meets the line.
  const double wt = d.region2_end_speed_rads;
  EXPECT_NEAR(p.region2_gain_Nm_rads2 * wt * wt, d.region25_slope_Nms * (wt - d.sync_speed_rads), 1e-4);
}

// The DTU 10 MW floating preset: the land preset's torque law, the DTU Wind Energy controller's
// floating tune for the NAUTILUS-10 semi ([NAU] 3_operational1/Control/controller_input.dat, LIFES50+
// D4.2 Table 23: Kp 0.208004 rad/(rad/s), Ki 0.041415 rad/rad, KK1 5.498310 deg, KK2 386.005941 deg^2,
// "Generator control switch 2 = constant torque", speed filter 0.4 Hz), on the HSS (N = 50).
TEST(BaselineTorqueLaw, Dtu10mwNautilusFloatingPreset) {
  const BaselineControllerParams land = BaselineControllerParams::dtu10mw_land();
  const BaselineControllerParams p = BaselineControllerParams::dtu10mw_nautilus_floating();
  EXPECT_NEAR(p.kp_s * 50.0, 0.208004, 1e-15);
  EXPECT_NEAR(p.ki * 50.0, 0.041415, 1e-15);
  EXPECT_NEAR(p.speed_filter_corner_rads, 2.0 * kPi * 0.4, 1e-12);
  EXPECT_EQ(p.region3_mode, Region3Mode::constant_torque);
  const BaselineController c(p), cl(land);
  // The schedule in degrees, as the DTU WE controller: at 10 deg 1/(1 + 10/5.49831 + 100/386.005941).
  for (double th_deg : {0.0, 2.0, 10.0, 20.0}) {
    const double expected = 1.0 / (1.0 + th_deg / 5.498310 + th_deg * th_deg / 386.005941);
    EXPECT_NEAR(c.gain_correction(th_deg * kDegToRad), expected, 1e-14) << th_deg;
  }
  EXPECT_NEAR(c.gain_correction(10.0 * kDegToRad), 0.3249070, 1e-6);
  // Below rated the torque law is the land preset's; above it the torque is held at rated power /
  // rated speed (10 MW / 0.94 / 50.26548 rad/s = 211,640 N m) instead of following P / w.
  for (double w : {31.0, 35.0, 40.0, 45.0, 47.5})
    EXPECT_DOUBLE_EQ(c.torque_law(w, 0.0), cl.torque_law(w, 0.0)) << w;
  const double q3 = 10.0e6 / 0.94 / 50.26548;
  EXPECT_NEAR(c.torque_law(52.0, 0.1), q3, 1e-6 * q3);
  EXPECT_NEAR(c.torque_law(49.0, 0.1), q3, 1e-6 * q3);  // region 3 by pitch
  EXPECT_NEAR(cl.torque_law(52.0, 0.1), 10.0e6 / 0.94 / 52.0, 1e-6 * q3);  // land: constant power
}
