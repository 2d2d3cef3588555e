#pragma once
/// \file The sampled controller in the time loop: measurements from the rotor's state after each
/// accepted step, an update at the controller's sample interval (or every step when that is
/// shorter), the demands held on the rotor until the next sample (zero-order hold): the generator
/// torque and each blade's own pitch (individual pitch control when the controller's three differ).
/// An ideal pitch actuator: every blade follows its demand (the baseline controller limits its
/// rate), as OpenFAST with ElastoDyn's PitchDOF off, and the controller measures the three pitches.
#include <memory>
#include <optional>
#include <string>

#include "control/controller.hpp"
#include "core/state_archive.hpp"
#include "coupling/rotor_coupling.hpp"

namespace fowt::coupling {

class ControlLoop {
 public:
  ControlLoop(std::unique_ptr<control::Controller> controller, RotorCoupling& rotor);

  /// First call: the controller initialised at the operating point (t, rotor speed, held demands).
  void start(double t_s, double rotor_speed_rads, double hub_wind_ms);
  /// After an accepted step at time t: samples when due; returns an event line if the controller
  /// reported one (shutdown, fault).
  std::optional<std::string> after_step(double t_s, double rotor_speed_rads, double hub_wind_ms, double azimuth_rad);
  /// The Bladed last call.
  void finish(double t_s, double rotor_speed_rads, double hub_wind_ms);

  const control::Controller& controller() const { return *ctrl_; }

  /// Saves or restores the controller's states (Controller::save_state: a DISCON library cannot,
  /// fowt::Error) and the next sample time (checkpoints), after start().
  void checkpoint(StateArchive& a);

 private:
  control::ControllerInput measure(double t_s, double rotor_speed_rads, double hub_wind_ms, double azimuth_rad) const;
  void hold(const control::ControllerOutput& out);

  std::unique_ptr<control::Controller> ctrl_;
  RotorCoupling& rotor_;
  double next_sample_s_ = 0.0;
};

}  // namespace fowt::coupling
