#pragma once
/// \file A turbine controller as plain data: which one, and its parameters. make_controller builds
/// it (for each run: a controller has state).
#include <memory>
#include <variant>

#include "control/baseline_controller.hpp"
#include "control/controller.hpp"
#include "control/discon_controller.hpp"
#include "control/parked_controller.hpp"

namespace fowt::control {

/// No controller (monostate: fixed demands), the built-in baseline (NREL 5 MW / DTU 10 MW presets
/// and their floating tunes), a parked rotor, or an external DISCON library.
using ControllerDefinition = std::variant<std::monostate, BaselineControllerParams, ParkedControllerParams, DisconParams>;

/// The controller of `def`; null for none. A DISCON library is loaded here (InputError when its
/// library or entry point is missing).
std::unique_ptr<Controller> make_controller(const ControllerDefinition& def);

}  // namespace fowt::control
