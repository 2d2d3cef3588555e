#include "control/controller_definition.hpp"

namespace fowt::control {

namespace {
struct Make {
  std::unique_ptr<Controller> operator()(std::monostate) const { return nullptr; }
  std::unique_ptr<Controller> operator()(const BaselineControllerParams& p) const {
    return std::make_unique<BaselineController>(p);
  }
  std::unique_ptr<Controller> operator()(const ParkedControllerParams& p) const {
    return std::make_unique<ParkedController>(p);
  }
  std::unique_ptr<Controller> operator()(const DisconParams& p) const { return std::make_unique<DisconController>(p); }
};
}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerDefinition& def) { return std::visit(Make{}, def); }

}  // namespace fowt::control
