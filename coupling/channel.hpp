#pragma once
/// \file One output channel: its name and unit, and how its value comes from the state after an
/// evaluation. channels.hpp has the system's list; a load module adds its own (load_module.hpp).
#include <functional>

#include "core/types.hpp"
#include "coupling/output_sink.hpp"

namespace fowt::coupling {

struct PlatformSnapshot;

/// One computable channel. Values in OpenFAST's output units (deg, kN where OpenFAST uses kN).
struct Channel {
  ChannelInfo info;
  std::function<double(const PlatformSnapshot&, const VecX& accel)> value;
};

}  // namespace fowt::coupling
