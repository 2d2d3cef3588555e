#pragma once
/// \file The steady operating point of a controlled rotor in a steady wind: rotor speed, collective
/// pitch and generator torque such that the aerodynamic torque balances the generator's and the
/// controller is at rest (below rated: pitch at its minimum, speed where the torque law meets the
/// aerodynamic torque; above: speed at the pitch controller's set point, pitch where the
/// aerodynamic torque equals the region-3 generator torque). Both are one-dimensional root finds
/// by bisection on the BEM torque (bracketed, so they always end), the rotor in its rest pose.
/// Used to start a run from equilibrium and by `fowtsim curve`.
///
/// The minimum pitch is the law's `min_pitch_at_wind` of the hub-height wind speed when it has one
/// (a minimum-pitch schedule), else `min_pitch_rad`. With `optimal_min_speed_pitch`, where the
/// balance at that minimum pitch leaves the generator below `min_speed_gen_rads` (torque regions 1 and
/// 1.5: the rotor held at its minimum speed), the pitch is the one that maximises the aerodynamic
/// power at the minimum speed (HAWCStab2's operational data, Bak et al. 2013 Table 3.5: a scan in
/// 0.5 deg steps over 20 deg above the minimum pitch, refined by golden section to 1e-6 rad), and the
/// speed is balanced again at that pitch.
#include "analysis/coupling_types.hpp"
#include <functional>

#include "aero/rotor_aero.hpp"
#include "aero/steady_wind.hpp"
#include "aero/wind_field.hpp"
#include "control/baseline_controller.hpp"

namespace fowt::analysis {

/// What the steady state needs of the controller (HSS quantities).
struct SteadyControlLaw {
  /// Generator torque law at a pitch, with the minimum pitch in force (its region-3 pitch switch counts
  /// from it).
  std::function<double(double gen_speed_rads, double pitch_rad, double min_pitch_rad)> torque_Nm;
  double pitch_reference_speed_rads = 0.0;  ///< speed the pitch controller holds above rated
  double min_pitch_rad = 0.0;
  /// Minimum pitch against the hub-height wind speed [rad] (empty: `min_pitch_rad`).
  std::function<double(double wind_ms)> min_pitch_at_wind;
  bool optimal_min_speed_pitch = false;  ///< the power-maximising pitch at the minimum speed
  double min_speed_gen_rads = 0.0;       ///< minimum (region-2 start) generator speed, HSS [rad/s]
  double max_pitch_rad = 1.5707963;
  double gearbox_ratio = 1.0;
  double max_rotor_speed_rads = 3.0;        ///< search bound [rad/s]
};

/// The steady law of the baseline controller (its torque law capped at VS_MaxTq, its pitch set
/// point and limits) for a drivetrain of `gearbox_ratio`. The controller must outlive the law.
SteadyControlLaw steady_control_law(const control::BaselineController& c, double gearbox_ratio);

struct SteadyOperatingPoint {
  double rotor_speed_rads = 0.0;
  double pitch_rad = 0.0;
  double gen_torque_Nm = 0.0;   ///< HSS
  double aero_torque_Nm = 0.0;  ///< LSS
  double thrust_N = 0.0;
  double aero_power_W = 0.0;
  double cp = 0.0, ct = 0.0;
  bool region3 = false;
};

/// The steady operating point with the rotor at `kin` (its speed and pitch are replaced) in `wind`
/// at time `t_s`. Throws NumericalError if the torque cannot be balanced (no speed or pitch in the
/// bounds gives it).
SteadyOperatingPoint steady_operating_point(const aero::RotorAero& rotor, aero::RotorKinematics kin,
                                            const aero::WindField& wind, double t_s, const SteadyControlLaw& law);

/// The law's power-maximising minimum-speed pitch (`optimal_min_speed_pitch`) tabulated against the
/// hub-height wind speed, for the controller in a run: steady points of `wind` scaled to 3, 3.5, 4 ...
/// m/s, up to and including the first that is not in the minimum-speed region (its pitch is the
/// minimum pitch, which the table then holds).
control::MinPitchSchedule optimal_min_pitch_schedule(const aero::RotorAero& rotor, const aero::RotorKinematics& kin,
                                                     const aero::SteadyWindParams& wind, const SteadyControlLaw& law);

}  // namespace fowt::analysis
