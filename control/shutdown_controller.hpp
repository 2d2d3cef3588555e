#pragma once
/// \file Shutdown: wraps the operating controller and, once triggered, pitches every blade to
/// feather at a given rate from its last demand, takes the generator torque off (at once, or at a
/// given rate) and optionally applies the shaft brake after a delay; then reports `parked`.
///
/// Triggers, checked at every `update` (the first that holds wins, and is reported once through
/// `event()` on that update): the time reaches `shutdown_time_s`; the measured generator speed
/// reaches `overspeed_gen_speed_rads`; a fault reported by the coupling with `trigger_fault`.
/// After the trigger the wrapped controller is no longer called.
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "control/controller.hpp"

namespace fowt {
class ErrorList;
}

namespace fowt::control {

struct ShutdownParams {
  double shutdown_time_s = std::numeric_limits<double>::infinity();          ///< [s]; inf = never
  double overspeed_gen_speed_rads = std::numeric_limits<double>::infinity(); ///< HSS [rad/s]; inf = off
  double feather_pitch_rad = 1.570796;      ///< final pitch [rad] (90 deg)
  double pitch_rate_rads = 0.1396263;       ///< feathering rate [rad/s] (8 deg/s), > 0
  double torque_rate_Nms = std::numeric_limits<double>::infinity();  ///< [N m/s]; inf = off at once
  double brake_delay_s = std::numeric_limits<double>::infinity();    ///< brake after trigger [s]; inf = idle

  void validate(ErrorList& errs, const std::string& where) const;
  bool operator==(const ShutdownParams&) const = default;
};

class ShutdownController final : public Controller {
 public:
  /// `operating` is the controller used until the trigger (not null). Throws InputError on bad params.
  ShutdownController(std::unique_ptr<Controller> operating, const ShutdownParams& params);

  void reset(const ControllerInput& at_start) override;
  ControllerOutput update(const ControllerInput& in) override;
  const ControllerOutput& output() const override { return out_; }
  double sample_interval_s() const override { return inner_->sample_interval_s(); }
  void finish(const ControllerInput& last) override { inner_->finish(last); }
  std::optional<ControlEvent> event() const override;
  /// Operating-controller states followed by the shutdown states (throws if the operating
  /// controller cannot save its states).
  std::vector<double> save_state() const override;
  void restore_state(const std::vector<double>& saved) override;

  /// A fault reported by the coupling (e.g. a broken line, a grid loss): the shutdown starts at the
  /// next `update`. `why` goes into the event message.
  void trigger_fault(const std::string& why);

  bool triggered() const { return triggered_; }
  /// The shutdown event, kept after the update that reported it.
  const std::optional<ControlEvent>& shutdown_event() const { return event_; }
  const Controller& operating_controller() const { return *inner_; }

 private:
  std::unique_ptr<Controller> inner_;
  ShutdownParams p_;
  ControllerOutput out_;
  double last_time_s_ = 0.0;
  bool triggered_ = false;
  double trigger_time_s_ = 0.0;
  bool event_now_ = false;
  std::optional<ControlEvent> event_;
  std::optional<std::string> pending_fault_;
};

}  // namespace fowt::control
