#pragma once
/// \file Current: a velocity profile over depth with a direction.
#include <cmath>

#include "core/types.hpp"
#include "hydro/sea_environment.hpp"

namespace fowt::hydro {

enum class CurrentKind { none, uniform, power_law };

/// Horizontal current U(z) in direction `direction_rad` (travels towards, docs/conventions.md).
/// uniform: U = surface speed at every depth; power law: U(z) = U0 ((z + h)/h)^exponent, h the
/// water column (DNV-RP-C205 4.1.4, 1/7 for tidal currents). Zero above the SWL.
struct CurrentProfile {
  CurrentKind kind = CurrentKind::none;
  double surface_speed_ms = 0.0;
  double direction_rad = 0.0;
  double exponent = 1.0 / 7.0;

  /// Current velocity [m/s] (global frame, horizontal) at height z_m (global, from MSL). The
  /// profile coordinate is z - env.mean_level_m (from SWL); zero above the SWL and below the seabed.
  Vec3 velocity(double z_m, const SeaEnvironment& env) const;
  /// The speed alone [m/s] at height z_m: velocity = speed * direction().
  double speed(double z_m, const SeaEnvironment& env) const;
  /// Unit horizontal vector the current flows towards (global).
  Vec3 direction() const { return Vec3(std::cos(direction_rad), std::sin(direction_rad), 0.0); }
  /// Throws InputError unless speed >= 0, direction finite, and (power law) exponent > 0.
  void validate() const;
  bool operator==(const CurrentProfile&) const = default;
};

}  // namespace fowt::hydro
