/// \file NREL 5 MW baseline controller (Jonkman et al. 2009, NREL/TP-500-38060, ch. 7).
#include "control/baseline_controller.hpp"

#include <algorithm>
#include <cmath>

#include "control/low_pass_filter.hpp"
#include "core/error.hpp"
#include "core/types.hpp"

namespace fowt::control {

namespace {

constexpr std::size_t kStateSize = 8;

// A call at a time not later than the previous sample holds the output (zero-order hold).
bool later(double t, double t_prev) { return t > t_prev; }

}  // namespace

BaselineControllerParams BaselineControllerParams::nrel5mw_land() { return BaselineControllerParams{}; }

BaselineControllerParams BaselineControllerParams::nrel5mw_oc3_floating() {
  BaselineControllerParams p;
  p.kp_s = 0.006275604;  // data/nrel5mw/README.md, Controller table
  p.ki = 0.0008965149;
  p.region3_mode = Region3Mode::constant_torque;
  p.region3_torque_Nm = p.rated_power_W / p.pitch_reference_speed_rads;  // 43,093.55 N m
  return p;
}

BaselineControllerParams BaselineControllerParams::dtu10mw_land() {
  // HSS quantities; N = 50 (ElastoDyn GBRatio). Sources: turbines/dtu10mw/README.md.
  constexpr double kN = 50.0;
  constexpr double kRpm = kPi / 30.0;  // rpm -> rad/s
  BaselineControllerParams p;
  p.speed_filter_corner_rads = 2.0 * kPi * 0.2;  // DTU WE generatorFreq 0.2 Hz
  // Minimum rotor speed 6 rpm (DTU WE minRPM; [NAU] controller_input 0.6283 rad/s): a steep
  // region 1.5 from 5.95 rpm holds the speed within 1 % under 6 rpm at low wind (Bak et al. 2013
  // Table 3.5: 6.000 rpm from 4 to 7 m/s; the DTU WE controller holds it with a torque PI).
  p.cut_in_speed_rads = 5.95 * kRpm * kN;
  p.region2_start_speed_rads = 6.0 * kRpm * kN;           // 31.416 rad/s
  p.region2_gain_Nm_rads2 = 88.18387;                     // ROSCO VS_Rgn2K [B8] DISCON.IN
  p.rated_speed_rads = 47.92601;                          // ROSCO VS_RefSpd [B8] (9.153 rpm)
  p.rated_slip_percent = 1.0;                             // a near-vertical region 2.5
  p.rated_power_W = 10.0e6 / 0.94;                        // 10 MW electrical / 94 % (Bak 2013)
  p.pitch_reference_speed_rads = 50.26548;                // ROSCO PC_RefSpd [B8], 9.6 rpm
  p.region3_mode = Region3Mode::constant_power;
  p.region3_torque_Nm = p.rated_power_W / p.pitch_reference_speed_rads;
  p.region3_min_pitch_rad = 0.01745;                      // ROSCO PC_Switch [B8], 1 deg
  p.max_torque_Nm = 1.1 * p.rated_power_W / p.pitch_reference_speed_rads;  // 10 % over rated, as NREL
  p.max_torque_rate_Nms = 1.5e6;                          // ROSCO VS_MaxRat [B8]
  // DTU WE controller, land-based DTU 10 MW: Kp 0.524485 rad/(rad/s), Ki 0.141233 rad/rad on the
  // rotor speed, KK1 198.32888 deg, KK2 693.22213 deg^2 (DTUBasicControllerVT defaults of DTU's
  // HAWC2Wrapper, src/hawc2_wrapper/hawc2_vartrees.py). On the HSS: divided by N.
  p.kp_s = 0.524485 / kN;
  p.ki = 0.141233 / kN;
  p.gain_schedule_pitch_rad = 198.32888 * kPi / 180.0;
  p.gain_schedule_quadratic_rad2 = 693.22213 * (kPi / 180.0) * (kPi / 180.0);
  p.min_pitch_rad = 0.0;
  p.max_pitch_rad = 1.570796;
  p.max_pitch_rate_rads = 10.0 * kPi / 180.0;  // 10 deg/s (ROSCO PC_MaxRat, DTU WE)
  // Minimum pitch at the minimum speed (4-7 m/s): the DTU WE controller's table for the DTU 10 MW,
  // wpdata.100 of the LIFES50+ model ([NAU] 3_operational1/Control/wpdata.100: the partial-load pitch
  // of the most power at 6 rpm, from HAWCStab2 as Bak et al. 2013 Table 3.5). Wind filter: DTU WE
  // constant 36, 2 rotor periods at rated speed: tau = 2 x 2 pi / 1.005 rad/s = 12.5 s
  // (BasicDTUController init_regulation: wspfirstordervar%tau = array1(36) 2 pi / GenSpeedRefMax).
  p.min_pitch_schedule.wind_speed_ms = {0.0, 4.0, 5.0, 6.0, 7.0, 8.0, 50.0};
  for (double deg : {2.680706, 2.680706, 1.896366, 0.862669, 0.000078, 0.000048, 0.000048})
    p.min_pitch_schedule.pitch_rad.push_back(deg * kPi / 180.0);
  p.min_pitch_wind_filter_s = 2.0 * 2.0 * kPi / (9.6 * kRpm);
  return p;
}

BaselineControllerParams BaselineControllerParams::dtu10mw_nautilus_floating() {
  // The land preset's torque law, with the floating tune of the DTU Wind Energy controller for the
  // DTU 10 MW on the NAUTILUS-10 semi (TECNALIA; LIFES50+ D4.2 Table 23; the FAST deck's
  // 3_operational1/Control/controller_input.dat, data/dtu10mw/platform/): pitch PI
  // Kp 0.208004 rad/(rad/s), Ki 0.041415 rad/rad on the rotor speed (on the HSS: / N), quadratic
  // schedule KK1 5.498310 deg, KK2 386.005941 deg^2, constant torque above rated ("Generator control
  // switch 2"), speed filter 0.4 Hz (first order here; the deck's is second order, damping 0.7).
  constexpr double kN = 50.0;
  BaselineControllerParams p = dtu10mw_land();
  p.speed_filter_corner_rads = 2.0 * kPi * 0.4;
  p.kp_s = 0.208004 / kN;
  p.ki = 0.041415 / kN;
  p.gain_schedule_pitch_rad = 5.498310 * kPi / 180.0;
  p.gain_schedule_quadratic_rad2 = 386.005941 * (kPi / 180.0) * (kPi / 180.0);
  p.region3_mode = Region3Mode::constant_torque;
  p.region3_torque_Nm = p.rated_power_W / p.pitch_reference_speed_rads;  // 211,640 N m HSS (10.58 MN m LSS)
  return p;
}

void BaselineControllerParams::validate(ErrorList& errs, const std::string& where) const {
  auto pos = [&](double v, const char* key) {
    errs.check(std::isfinite(v) && v > 0.0, where, key, v, "a finite value > 0");
  };
  pos(sample_interval_s, "sample_interval_s");
  pos(speed_filter_corner_rads, "speed_filter_corner_rads");
  pos(cut_in_speed_rads, "cut_in_speed_rads");
  pos(region2_start_speed_rads, "region2_start_speed_rads");
  pos(rated_speed_rads, "rated_speed_rads");
  errs.check(std::isfinite(region2_gain_Nm_rads2) && region2_gain_Nm_rads2 >= 0.0, where,
             "region2_gain_Nm_rads2", region2_gain_Nm_rads2, "a finite value >= 0");
  pos(rated_slip_percent, "rated_slip_percent");
  pos(rated_power_W, "rated_power_W");
  errs.check(std::isfinite(region3_torque_Nm) && region3_torque_Nm >= 0.0, where, "region3_torque_Nm",
             region3_torque_Nm, "a finite value >= 0");
  errs.check(std::isfinite(region3_min_pitch_rad), where, "region3_min_pitch_rad", region3_min_pitch_rad,
             "a finite value");
  pos(max_torque_Nm, "max_torque_Nm");
  pos(max_torque_rate_Nms, "max_torque_rate_Nms");
  pos(pitch_reference_speed_rads, "pitch_reference_speed_rads");
  errs.check(std::isfinite(kp_s) && kp_s >= 0.0, where, "kp_s", kp_s, "a finite value >= 0");
  pos(ki, "ki");
  pos(gain_schedule_pitch_rad, "gain_schedule_pitch_rad");
  errs.check(!std::isnan(gain_schedule_quadratic_rad2) && gain_schedule_quadratic_rad2 > 0.0, where,
             "gain_schedule_quadratic_rad2", gain_schedule_quadratic_rad2, "a value > 0 (infinity: no quadratic term)");
  errs.check(std::isfinite(min_pitch_rad) && min_pitch_rad >= 0.0, where, "min_pitch_rad", min_pitch_rad,
             "a finite value >= 0 (the gain schedule 1/(1 + theta/theta_K) needs theta >= 0)");
  errs.check(std::isfinite(max_pitch_rad) && max_pitch_rad > min_pitch_rad, where, "max_pitch_rad",
             max_pitch_rad, "a finite value > min_pitch_rad");
  pos(max_pitch_rate_rads, "max_pitch_rate_rads");
  pos(min_pitch_wind_filter_s, "min_pitch_wind_filter_s");
  if (!min_pitch_schedule.empty()) min_pitch_schedule.validate(errs, where + ".min_pitch_schedule");
  if (cut_in_speed_rads > 0.0 && region2_start_speed_rads > 0.0 && rated_speed_rads > 0.0) {
    errs.check(region2_start_speed_rads > cut_in_speed_rads, where, "region2_start_speed_rads",
               region2_start_speed_rads, "> cut_in_speed_rads");
    errs.check(rated_speed_rads > region2_start_speed_rads, where, "rated_speed_rads", rated_speed_rads,
               "> region2_start_speed_rads");
    const double sync = rated_speed_rads / (1.0 + 0.01 * rated_slip_percent);
    const double s25 = rated_power_W / rated_speed_rads / (rated_speed_rads - sync);
    const double disc = s25 * (s25 - 4.0 * region2_gain_Nm_rads2 * sync);
    errs.check(disc >= 0.0, where, "region2_gain_Nm_rads2", region2_gain_Nm_rads2,
               "small enough for the region-2 parabola to meet the region-2.5 line "
               "(k <= s25 / (4 w_sync))");
    if (disc >= 0.0 && region2_gain_Nm_rads2 > 0.0) {
      const double wt = (s25 - std::sqrt(disc)) / (2.0 * region2_gain_Nm_rads2);
      errs.check(wt >= region2_start_speed_rads && wt <= rated_speed_rads, where, "region2_gain_Nm_rads2",
                 region2_gain_Nm_rads2,
                 "a region-2 -> 2.5 transition speed between region2_start_speed_rads and rated_speed_rads");
    }
  }
}

BaselineController::BaselineController(const BaselineControllerParams& params) : p_(params) {
  ErrorList errs;
  p_.validate(errs, "control.baseline");
  errs.throw_if_any();
  d_.sync_speed_rads = p_.rated_speed_rads / (1.0 + 0.01 * p_.rated_slip_percent);
  d_.region15_slope_Nms = p_.region2_gain_Nm_rads2 * p_.region2_start_speed_rads *
                          p_.region2_start_speed_rads / (p_.region2_start_speed_rads - p_.cut_in_speed_rads);
  d_.region25_slope_Nms = p_.rated_power_W / p_.rated_speed_rads / (p_.rated_speed_rads - d_.sync_speed_rads);
  if (p_.region2_gain_Nm_rads2 == 0.0) {
    d_.region2_end_speed_rads = d_.sync_speed_rads;
  } else {
    const double s = d_.region25_slope_Nms;
    d_.region2_end_speed_rads =
        (s - std::sqrt(s * (s - 4.0 * p_.region2_gain_Nm_rads2 * d_.sync_speed_rads))) /
        (2.0 * p_.region2_gain_Nm_rads2);
  }
}

double BaselineController::gain_correction(double pitch_rad) const {
  if (std::isinf(p_.gain_schedule_quadratic_rad2)) return 1.0 / (1.0 + pitch_rad / p_.gain_schedule_pitch_rad);
  return 1.0 / (1.0 + pitch_rad / p_.gain_schedule_pitch_rad + pitch_rad * pitch_rad / p_.gain_schedule_quadratic_rad2);
}

double BaselineController::min_pitch_at_wind(double wind_ms) const {
  if (p_.min_pitch_schedule.empty()) return p_.min_pitch_rad;
  return std::max(p_.min_pitch_rad, p_.min_pitch_schedule.at(wind_ms));
}

TorqueRegion BaselineController::torque_region(double w, double previous_pitch_rad) const {
  return torque_region(w, previous_pitch_rad, p_.min_pitch_rad);
}

TorqueRegion BaselineController::torque_region(double w, double previous_pitch_rad, double min_pitch_rad) const {
  // The region-3 pitch counts from the scheduled minimum (exactly VS_Rgn3MP without a schedule).
  const double switch_pitch = min_pitch_rad > p_.min_pitch_rad
                                  ? p_.region3_min_pitch_rad + (min_pitch_rad - p_.min_pitch_rad)
                                  : p_.region3_min_pitch_rad;
  if (w >= p_.rated_speed_rads || previous_pitch_rad >= switch_pitch) return TorqueRegion::region3;
  if (w <= p_.cut_in_speed_rads) return TorqueRegion::region1;
  if (w < p_.region2_start_speed_rads) return TorqueRegion::region1_5;
  if (w < d_.region2_end_speed_rads) return TorqueRegion::region2;
  return TorqueRegion::region2_5;
}

double BaselineController::torque_law(double w, double previous_pitch_rad) const {
  return torque_law(w, previous_pitch_rad, p_.min_pitch_rad);
}

double BaselineController::torque_law(double w, double previous_pitch_rad, double min_pitch_rad) const {
  switch (torque_region(w, previous_pitch_rad, min_pitch_rad)) {
    case TorqueRegion::region3:
      return p_.region3_mode == Region3Mode::constant_power ? p_.rated_power_W / w : p_.region3_torque_Nm;
    case TorqueRegion::region1:
      return 0.0;
    case TorqueRegion::region1_5:
      return d_.region15_slope_Nms * (w - p_.cut_in_speed_rads);
    case TorqueRegion::region2:
      return p_.region2_gain_Nm_rads2 * w * w;
    case TorqueRegion::region2_5:
      return d_.region25_slope_Nms * (w - d_.sync_speed_rads);
  }
  return 0.0;
}

void BaselineController::set_output_from_state() {
  out_.gen_torque_Nm = x_.gen_torque_Nm;
  out_.pitch_demand_rad = x_.pitch_command_rad;
  out_.brake_on = false;
  out_.generator_on = true;
  out_.mode = ControllerMode::operating;
}

void BaselineController::reset(const ControllerInput& at_start) {
  x_.time_s = at_start.time_s;
  x_.gen_speed_filtered_rads = at_start.gen_speed_rads;
  x_.wind_filtered_ms = at_start.hub_wind_speed_ms;
  for (std::size_t k = 0; k < 3; ++k) {
    x_.pitch_command_rad[k] = std::clamp(at_start.blade_pitch_rad[k], p_.min_pitch_rad, p_.max_pitch_rad);
  }
  // Integral state that reproduces the measured pitch with zero speed error (Jonkman 2009 ch. 7:
  // IntSpdErr = PitCom / (GK KI) on the first call).
  const double gk = gain_correction(x_.pitch_command_rad[0]);
  x_.speed_error_integral_rad = x_.pitch_command_rad[0] / (gk * p_.ki);
  // Torque at the operating point without a rate-limited ramp from zero, so a run that starts
  // in equilibrium stays there.
  x_.gen_torque_Nm = std::min(
      torque_law(x_.gen_speed_filtered_rads, x_.pitch_command_rad[0], min_pitch_at_wind(x_.wind_filtered_ms)),
      p_.max_torque_Nm);
  set_output_from_state();
  initialised_ = true;
}

ControllerOutput BaselineController::update(const ControllerInput& in) {
  if (!initialised_) throw Error("control.baseline: update() called before reset()");
  if (!later(in.time_s, x_.time_s)) return out_;
  const double dt = in.time_s - x_.time_s;

  // 1. Generator-speed filter.
  LowPassFilter filter{p_.speed_filter_corner_rads, x_.gen_speed_filtered_rads};
  x_.gen_speed_filtered_rads = filter.step(in.gen_speed_rads, dt);
  const double w = x_.gen_speed_filtered_rads;
  const double pitch_prev = x_.pitch_command_rad[0];
  // Minimum pitch from the filtered hub-height wind (the fixed limit without a schedule).
  LowPassFilter wind_filter{1.0 / p_.min_pitch_wind_filter_s, x_.wind_filtered_ms};
  x_.wind_filtered_ms = wind_filter.step(in.hub_wind_speed_ms, dt);
  const double pitch_min = min_pitch_at_wind(x_.wind_filtered_ms);

  // 2. Torque: law, saturation, rate limit.
  double q = std::min(torque_law(w, pitch_prev, pitch_min), p_.max_torque_Nm);
  const double dq_max = p_.max_torque_rate_Nms * dt;
  q = x_.gen_torque_Nm + std::clamp(q - x_.gen_torque_Nm, -dq_max, dq_max);
  x_.gen_torque_Nm = q;

  // 3. Gain-scheduled PI on the filtered speed error, with the previous pitch command.
  const double gk = gain_correction(pitch_prev);
  const double err = w - p_.pitch_reference_speed_rads;
  x_.speed_error_integral_rad += err * dt;
  x_.speed_error_integral_rad =
      std::clamp(x_.speed_error_integral_rad, pitch_min / (gk * p_.ki), p_.max_pitch_rad / (gk * p_.ki));
  const double pitch_total =
      std::clamp(gk * p_.kp_s * err + gk * p_.ki * x_.speed_error_integral_rad, pitch_min, p_.max_pitch_rad);
  const double dpitch_max = p_.max_pitch_rate_rads * dt;
  for (std::size_t k = 0; k < 3; ++k) {
    const double from = p_.rate_limit_from_measured_pitch ? in.blade_pitch_rad[k] : x_.pitch_command_rad[k];
    const double cmd = from + std::clamp(pitch_total - from, -dpitch_max, dpitch_max);
    x_.pitch_command_rad[k] = std::clamp(cmd, p_.min_pitch_rad, p_.max_pitch_rad);
  }

  x_.time_s = in.time_s;
  set_output_from_state();
  return out_;
}

void BaselineController::set_state(const BaselineControllerState& x) {
  x_ = x;
  set_output_from_state();
  initialised_ = true;
}

std::vector<double> BaselineController::save_state() const {
  if (!initialised_) throw Error("control.baseline: save_state() called before reset()");
  return {x_.time_s,
          x_.gen_speed_filtered_rads,
          x_.speed_error_integral_rad,
          x_.gen_torque_Nm,
          x_.pitch_command_rad[0],
          x_.pitch_command_rad[1],
          x_.pitch_command_rad[2],
          x_.wind_filtered_ms};
}

void BaselineController::restore_state(const std::vector<double>& s) {
  if (s.size() != kStateSize) {
    throw Error("control.baseline: restore_state() got " + std::to_string(s.size()) + " values, expected " +
                std::to_string(kStateSize));
  }
  BaselineControllerState x;
  x.time_s = s[0];
  x.gen_speed_filtered_rads = s[1];
  x.speed_error_integral_rad = s[2];
  x.gen_torque_Nm = s[3];
  x.pitch_command_rad = {s[4], s[5], s[6]};
  x.wind_filtered_ms = s[7];
  set_state(x);
}

}  // namespace fowt::control
