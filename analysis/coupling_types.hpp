#pragma once
/// \file The analyses work on the assembled system: its types are coupling's (FloatingPlatform,
/// SystemDefinition, DynamicState, the load modules ...), named in analysis/ without a prefix.
namespace fowt::coupling {}

namespace fowt::analysis {
using namespace fowt::coupling;
}  // namespace fowt::analysis
