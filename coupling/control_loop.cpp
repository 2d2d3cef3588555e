#include "coupling/control_loop.hpp"

#include "core/error.hpp"

namespace fowt::coupling {

ControlLoop::ControlLoop(std::unique_ptr<control::Controller> controller, RotorCoupling& rotor)
    : ctrl_(std::move(controller)), rotor_(rotor) {}

control::ControllerInput ControlLoop::measure(double t, double omega, double wind, double azimuth) const {
  const DrivetrainDefinition& d = rotor_.drivetrain();
  control::ControllerInput in;
  in.time_s = t;
  in.rotor_speed_rads = omega;
  in.gen_speed_rads = d.gearbox_ratio * omega;
  in.blade_pitch_rad = rotor_.pitch_rad();  // the blades are at the held demands (ideal actuator)
  in.gen_torque_Nm = rotor_.gen_torque_Nm();
  in.shaft_power_W = rotor_.gen_torque_Nm() * in.gen_speed_rads;
  in.elec_power_W = d.generator_efficiency * in.shaft_power_W;
  in.hub_wind_speed_ms = wind;
  in.azimuth_rad = azimuth;
  return in;
}

void ControlLoop::hold(const control::ControllerOutput& out) {
  rotor_.set_demands(out.generator_on ? out.gen_torque_Nm : 0.0, out.pitch_demand_rad, out.brake_on);
}

void ControlLoop::start(double t, double omega, double wind) {
  ctrl_->reset(measure(t, omega, wind, 0.0));
  hold(ctrl_->output());
  next_sample_s_ = t + ctrl_->sample_interval_s();
}

std::optional<std::string> ControlLoop::after_step(double t, double omega, double wind, double azimuth) {
  // A controller asking for a shorter interval than the step is called every step (it integrates
  // over the elapsed time itself).
  if (t + 1e-9 < next_sample_s_) return std::nullopt;
  hold(ctrl_->update(measure(t, omega, wind, azimuth)));
  const double dt = ctrl_->sample_interval_s();
  while (next_sample_s_ <= t + 1e-9) next_sample_s_ += dt;
  if (const auto e = ctrl_->event()) return "t = " + std::to_string(t) + " s: controller: " + e->message;
  return std::nullopt;
}

void ControlLoop::finish(double t, double omega, double wind) { ctrl_->finish(measure(t, omega, wind, 0.0)); }

void ControlLoop::checkpoint(StateArchive& a) {
  a.section("controller");
  a.io(next_sample_s_);
  std::vector<double> x;
  if (a.saving()) x = ctrl_->save_state();
  a.io(x);
  if (a.saving()) return;
  try {
    ctrl_->restore_state(x);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {  // the controller's own check of what it is given
    throw InputError("checkpoint: " + std::string(e.what()) + ": the file is corrupt or not from this case");
  }
}

}  // namespace fowt::coupling
