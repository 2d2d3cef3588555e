#include "coupling/load_module.hpp"

namespace fowt::coupling {

LoadModule::~LoadModule() = default;  // anchors the vtable

}  // namespace fowt::coupling
