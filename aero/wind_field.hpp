#pragma once
/// \file The wind a rotor, tower or topside feels: the undisturbed inflow as a function of time and
/// position (global frame, docs/conventions.md: x downwind nominal, z up from the still-water level).
/// Concrete fields (steady with shear and gusts, TurbSim full field) implement this interface; the
/// rotor and the tower-drag models only ever see it.
#include "core/types.hpp"

namespace fowt::aero {

class WindField {
 public:
  virtual ~WindField() = default;
  /// Undisturbed wind velocity [m/s] at time `t_s` and global position `x_m`.
  virtual Vec3 velocity(double t_s, const Vec3& x_m) const = 0;
  /// Mean hub-height wind speed [m/s] (the controller's and the steady-state solver's reference).
  virtual double reference_speed() const = 0;
};

/// No wind (a parked rotor in still air, a free decay).
class StillAir final : public WindField {
 public:
  Vec3 velocity(double, const Vec3&) const override { return Vec3::Zero(); }
  double reference_speed() const override { return 0.0; }
};

}  // namespace fowt::aero
