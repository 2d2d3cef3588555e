#pragma once
/// \file The NREL 5 MW baseline controller: variable-speed generator-torque law and gain-scheduled
/// PI collective pitch, as described in Jonkman, Butterfield, Musial & Scott (2009), "Definition of
/// a 5-MW Reference Wind Turbine for Offshore System Development", NREL/TP-500-38060, ch. 7, and
/// its floating variant with detuned pitch gains and constant region-3 torque (Jonkman 2010,
/// NREL/TP-500-47535, OC3-Hywind; the controller of the OC4 DeepCwind semi r-test case, see
/// data/nrel5mw/README.md "Controller (no DISCON.IN)").
///
/// One sample at time t, dt = t - t_prev (the logic of the DISCON source described in ch. 7):
///  1. generator-speed filter: w_f = (1 - a) w + a w_f, a = exp(-dt omega_c);
///  2. torque, with theta_prev the previous pitch command of blade 1:
///     region 3 if w_f >= w_rated or theta_prev >= theta_rgn3:  Q = P_rated / w_f (constant power)
///                                                          or  Q = Q_3       (constant torque);
///     else region 1   (w_f <= w_cutin):                    Q = 0;
///          region 1.5 (w_f <  w_rgn2):                     Q = s15 (w_f - w_cutin);
///          region 2   (w_f <  w_trans):                    Q = k w_f^2;
///          region 2.5:                                     Q = s25 (w_f - w_sync),
///     with w_sync = w_rated / (1 + slip/100), s15 = k w_rgn2^2 / (w_rgn2 - w_cutin),
///     s25 = (P_rated / w_rated) / (w_rated - w_sync), and w_trans the lower intersection of the
///     region-2 parabola with the region-2.5 line, (s25 - sqrt(s25 (s25 - 4 k w_sync))) / (2 k);
///     then Q = min(Q, Q_max) and |dQ/dt| <= Qdot_max against the previous torque command;
///  3. pitch: GK = 1 / (1 + theta_prev / theta_K + theta_prev^2 / KK2) (KK2 = infinity, the
///     NREL 5 MW's linear schedule, unless set; the DTU Wind Energy controller's schedule is
///     quadratic, Hansen & Henriksen 2013); e = w_f - w_ref; I += e dt, with I clamped to
///     [theta_min, theta_max] / (GK KI) (anti-windup); theta = clamp(GK (KP e + KI I));
///     per blade: |theta_cmd - theta_measured| <= thetadot_max dt (or against the previous demand,
///     see `rate_limit_from_measured_pitch`), theta_cmd in [theta_min, theta_max].
///
/// Minimum-pitch schedule (optional, off in the NREL 5 MW presets, which stay bit-identical): with a
/// `min_pitch_schedule`, theta_min in step 3 becomes theta_min(V_f) = max(min_pitch_rad, table(V_f)),
/// V_f the hub-height wind speed of the measurements through a first-order low-pass filter of time
/// constant `min_pitch_wind_filter_s` (the DTU Wind Energy controller's filter on the free hub-height
/// wind; ROSCO's WE_Mode 0). It bounds the PI output and its integral; the rate-limited command is
/// then clamped to the physical [min_pitch_rad, max_pitch_rad] only, so a rising theta_min(V_f) is
/// followed at the rate limit. The pitch that forces region 3 of the torque law is counted above
/// the scheduled minimum: theta_prev >= theta_rgn3 + (theta_min(V_f) - min_pitch_rad) (ROSCO PC_Switch,
/// DTU WE "angle above lowest minimum pitch angle for switch").
///
/// The land-based and the floating variants differ only in parameter values (two presets). Two more,
/// `dtu10mw_land` and `dtu10mw_nautilus_floating`, fit the DTU 10 MW RWT into the same law
/// (turbines/dtu10mw/README.md).
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "control/min_pitch_schedule.hpp"

namespace fowt {
class ErrorList;
}

namespace fowt::control {

/// What the generator torque does in region 3.
enum class Region3Mode {
  constant_power,   ///< Q = rated_power_W / filtered speed (land-based NREL 5 MW)
  constant_torque,  ///< Q = region3_torque_Nm (OC3-Hywind / OC4 floating variant)
};

/// Parameters of the baseline controller. HSS speeds [rad/s]; defaults are the land-based preset.
/// The DISCON source names (Jonkman 2009 ch. 7) are given in brackets.
struct BaselineControllerParams {
  double sample_interval_s = 0.00125;         ///< requested call interval [PC_DT = VS_DT] [s]
  double speed_filter_corner_rads = 1.570796; ///< generator-speed low-pass corner [CornerFreq] [rad/s]

  // Generator torque (variable-speed) controller.
  double cut_in_speed_rads = 70.16224;         ///< region 1 -> 1.5 [VS_CtInSp] [rad/s]
  double region2_start_speed_rads = 91.21091;  ///< region 1.5 -> 2 [VS_Rgn2Sp] [rad/s]
  double rated_speed_rads = 121.6805;          ///< rated speed of the torque law [VS_RtGnSp] [rad/s]
  double region2_gain_Nm_rads2 = 2.332287;     ///< k of Q = k w^2 [VS_Rgn2K] [N m/(rad/s)^2]
  double rated_slip_percent = 10.0;            ///< slip of the region-2.5 line [VS_SlPc] [%], > 0
  double rated_power_W = 5296610.0;            ///< rated mechanical power [VS_RtPwr] [W]
  Region3Mode region3_mode = Region3Mode::constant_power;
  double region3_torque_Nm = 5296610.0 / 122.9096;  ///< Q_3, used with constant_torque [N m]
  double region3_min_pitch_rad = 0.01745329;   ///< pitch that forces region 3 [VS_Rgn3MP] [rad]
  double max_torque_Nm = 47402.91;             ///< [VS_MaxTq] [N m]
  double max_torque_rate_Nms = 15000.0;        ///< [VS_MaxRat] [N m/s]

  // Collective pitch controller.
  double pitch_reference_speed_rads = 122.9096;  ///< PI set point [PC_RefSpd] [rad/s]
  double kp_s = 0.01882681;                      ///< proportional gain at zero pitch [PC_KP] [s]
  double ki = 0.008068634;                       ///< integral gain at zero pitch [PC_KI] [-]
  double gain_schedule_pitch_rad = 0.1099965;    ///< theta_K, where GK = 1/2 [PC_KK] [rad]
  /// KK2 of the quadratic term theta^2 / KK2 of the gain schedule [rad^2], > 0; infinity (the default,
  /// the NREL 5 MW presets) leaves the linear schedule 1/(1 + theta/theta_K) unchanged, bit for bit.
  double gain_schedule_quadratic_rad2 = std::numeric_limits<double>::infinity();
  double min_pitch_rad = 0.0;                    ///< [PC_MinPit] [rad]
  double max_pitch_rad = 1.570796;               ///< [PC_MaxPit] [rad]
  double max_pitch_rate_rads = 0.1396263;        ///< [PC_MaxRat] (8 deg/s) [rad/s]
  /// true (the DISCON source): the rate limit applies to the step from the *measured* blade
  /// pitch; with an ideal actuator (measured = last demand, as OpenFAST with PitchDOF off) this is
  /// a limit on the demand rate. With a lagging actuator model it also slows the demand to the
  /// actuator's pace; false applies it to the step from the previous demand instead.
  bool rate_limit_from_measured_pitch = true;

  // Minimum pitch below rated (off by default).
  /// Minimum pitch against the filtered hub-height wind speed (ROSCO PS_WindSpeeds / PS_BldPitchMin,
  /// DTU WE `wpdata`); empty: theta_min = min_pitch_rad at every wind speed.
  MinPitchSchedule min_pitch_schedule;
  /// Time constant of the first-order low-pass filter on the hub-height wind speed that the
  /// schedule reads [s]. Default 12.5 s: the DTU WE controller's 2 rotor periods at rated speed
  /// (constant 36 = 2 [1/1P], tau = 2 x 2 pi / 1.005 rad/s; BasicDTUController init_regulation).
  double min_pitch_wind_filter_s = 12.5;
  /// In the steady state (`fowtsim curve`, the steady start), the operating pitch in the minimum-speed
  /// region (torque region 1 or 1.5 at the minimum pitch) is the one that maximises the aerodynamic
  /// power at the minimum rotor speed (region2_start_speed_rads), as HAWCStab2's operational data
  /// (Bak et al. 2013 Table 3.5). The controller itself does not use it: the coupling, which has the
  /// rotor model, tabulates that pitch against the wind speed into `min_pitch_schedule` for a run.
  bool min_speed_pitch_optimal = false;

  /// Land-based NREL 5 MW (Jonkman 2009 ch. 7): constant power in region 3.
  static BaselineControllerParams nrel5mw_land();
  /// Floating variant (OC3-Hywind, used by OC4; data/nrel5mw/README.md): KP 0.006275604 s,
  /// KI 0.0008965149, constant torque 5,296,610 W / 122.9096 rad/s = 43,093.55 N m in region 3.
  static BaselineControllerParams nrel5mw_oc3_floating();
  /// DTU 10 MW RWT on land (values and sources in the .cpp and turbines/dtu10mw/README.md): torque
  /// law from the ROSCO tuning of the OpenFAST model, rated 10 MW electrical at 94 % generator
  /// efficiency, minimum rotor speed 6 rpm, pitch PI and quadratic schedule of the DTU Wind Energy
  /// controller (land-based release) converted to the high-speed shaft (gearbox 50); at the minimum
  /// speed the DTU WE controller's minimum-pitch table (wpdata.100) on the hub wind filtered with 12.5 s.
  static BaselineControllerParams dtu10mw_land();
  /// DTU 10 MW floating (turbines/dtu10mw/README.md): `dtu10mw_land`'s torque law, the pitch PI,
  /// gain schedule, speed filter and constant region-3 torque of the DTU Wind Energy controller's
  /// tune for the NAUTILUS-10 semi (LIFES50+; data/dtu10mw/README.md).
  static BaselineControllerParams dtu10mw_nautilus_floating();

  /// Adds one message per bad field to `errs`, each naming `where`.field.
  void validate(ErrorList& errs, const std::string& where) const;
  bool operator==(const BaselineControllerParams&) const = default;
};

/// Constants derived once from the parameters (see the file comment).
struct BaselineDerived {
  double sync_speed_rads = 0.0;         ///< w_sync, zero-torque speed of the 2.5 line [rad/s]
  double region15_slope_Nms = 0.0;      ///< s15 [N m/(rad/s)]
  double region25_slope_Nms = 0.0;      ///< s25 [N m/(rad/s)]
  double region2_end_speed_rads = 0.0;  ///< w_trans, region 2 -> 2.5 [rad/s]
  bool operator==(const BaselineDerived&) const = default;
};

/// Region of the torque law.
enum class TorqueRegion { region1, region1_5, region2, region2_5, region3 };

/// The internal states (everything needed to restart exactly).
struct BaselineControllerState {
  double time_s = 0.0;                      ///< time of the last sample [s]
  double gen_speed_filtered_rads = 0.0;     ///< low-pass-filtered generator speed [rad/s]
  double speed_error_integral_rad = 0.0;    ///< integral of the speed error [rad/s * s]
  double gen_torque_Nm = 0.0;               ///< last torque command [N m]
  std::array<double, 3> pitch_command_rad{};///< last pitch command per blade [rad]
  double wind_filtered_ms = 0.0;            ///< low-pass-filtered hub-height wind speed [m/s]
  bool operator==(const BaselineControllerState&) const = default;
};

class BaselineController final : public Controller {
 public:
  /// Validates `params` (throws InputError listing every bad field).
  explicit BaselineController(const BaselineControllerParams& params);

  void reset(const ControllerInput& at_start) override;
  ControllerOutput update(const ControllerInput& in) override;
  const ControllerOutput& output() const override { return out_; }
  double sample_interval_s() const override { return p_.sample_interval_s; }
  std::vector<double> save_state() const override;
  void restore_state(const std::vector<double>& saved) override;

  const BaselineControllerParams& params() const { return p_; }
  const BaselineDerived& derived() const { return d_; }
  const BaselineControllerState& state() const { return x_; }
  /// Sets the states; the output becomes the one these states hold.
  void set_state(const BaselineControllerState& x);

  /// The torque law of step 2 before the max-torque and rate limits [N m], with the minimum pitch
  /// `min_pitch_rad` (default: the fixed min_pitch_rad) for the region-3 pitch switch.
  double torque_law(double gen_speed_filtered_rads, double previous_pitch_rad) const;
  double torque_law(double gen_speed_filtered_rads, double previous_pitch_rad, double min_pitch_rad) const;
  TorqueRegion torque_region(double gen_speed_filtered_rads, double previous_pitch_rad) const;
  TorqueRegion torque_region(double gen_speed_filtered_rads, double previous_pitch_rad, double min_pitch_rad) const;
  /// theta_min(V) = max(min_pitch_rad, schedule(V)), or min_pitch_rad without a schedule [rad].
  double min_pitch_at_wind(double wind_ms) const;
  /// GK = 1 / (1 + theta / theta_K + theta^2 / KK2).
  double gain_correction(double pitch_rad) const;

 private:
  void set_output_from_state();

  BaselineControllerParams p_;
  BaselineDerived d_;
  BaselineControllerState x_;
  ControllerOutput out_;
  bool initialised_ = false;
};

}  // namespace fowt::control
