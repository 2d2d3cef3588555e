#pragma once
/// \file The water: density, gravity, depth and still-water level.

namespace fowt::hydro {

/// Global frame (docs/conventions.md): z up, origin on the mean sea level (MSL) at the platform's
/// reference point. The still-water level (SWL) is at z = mean_level_m (tide / surge offset);
/// the seabed at z = -depth_m, so the water column is depth_m + mean_level_m thick.
struct SeaEnvironment {
  double density_kgm3 = 1025.0;  ///< sea water density [kg/m^3]
  double gravity_ms2 = 9.80665;  ///< gravitational acceleration [m/s^2]
  double depth_m = 200.0;        ///< water depth below MSL [m], > 0
  double mean_level_m = 0.0;     ///< still-water level above MSL (tide) [m]

  /// Water column thickness [m].
  double column_m() const { return depth_m + mean_level_m; }
  bool operator==(const SeaEnvironment&) const = default;
};

}  // namespace fowt::hydro
