#pragma once
/// \file A parked turbine: blades feathered, generator torque zero, shaft brake on (braked) or off
/// (rotor idling). No internal states.
#include "control/controller.hpp"

namespace fowt::control {

struct ParkedControllerParams {
  double feather_pitch_rad = 1.570796;  ///< pitch demand of every blade [rad] (90 deg)
  bool brake_on = false;                ///< true: HSS brake applied; false: rotor idling
  double sample_interval_s = 0.0125;    ///< call interval [s] (the demands never change)
  bool operator==(const ParkedControllerParams&) const = default;
};

class ParkedController final : public Controller {
 public:
  /// Throws InputError for a non-finite pitch or a non-positive interval.
  explicit ParkedController(const ParkedControllerParams& params);

  void reset(const ControllerInput& at_start) override;
  ControllerOutput update(const ControllerInput& in) override;
  const ControllerOutput& output() const override { return out_; }
  double sample_interval_s() const override { return p_.sample_interval_s; }
  const ParkedControllerParams& params() const { return p_; }
  std::vector<double> save_state() const override { return {}; }
  void restore_state(const std::vector<double>& saved) override;

 private:
  ParkedControllerParams p_;
  ControllerOutput out_;
};

}  // namespace fowt::control
