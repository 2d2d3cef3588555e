#pragma once
/// \file Minimum blade pitch against a wind-speed estimate: ROSCO's PS_WindSpeeds / PS_BldPitchMin
/// table, the DTU Wind Energy controller's `wpdata` table (Hansen & Henriksen 2013, DTU Wind Energy
/// E-0028). Below rated, where the rotor is held at its minimum speed, the turbine pitches to the angle
/// that gives the most power at that speed (the "partial-load pitch" of Bak et al. 2013 Table 3.5);
/// the pitch controller's lower limit follows the table as a function of the filtered wind speed.
///
/// The value at `v` is the linear interpolation of the table, held constant beyond its ends (as
/// ROSCO's interp1d and the DTU controller's table look-up).
#include <string>
#include <vector>

namespace fowt {
class ErrorList;
}

namespace fowt::control {

struct MinPitchSchedule {
  std::vector<double> wind_speed_ms;  ///< strictly increasing [m/s]
  std::vector<double> pitch_rad;      ///< minimum pitch at each speed [rad]

  bool empty() const { return wind_speed_ms.empty(); }
  /// The minimum pitch at wind speed `v_ms` [rad] (not empty).
  double at(double v_ms) const;
  /// One message per problem (`where`.wind_speed_ms / .pitch_rad): equal, non-zero lengths, finite
  /// values, speeds >= 0 and strictly increasing.
  void validate(ErrorList& errs, const std::string& where) const;
  bool operator==(const MinPitchSchedule&) const = default;
};

}  // namespace fowt::control
