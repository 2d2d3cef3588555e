#pragma once
/// \file Stages that need a built model before the system itself is built: their results become
/// data of the definition, so the builder (coupling/assembly.hpp) never builds a model to build one.
#include "analysis/coupling_types.hpp"
#include "coupling/system_definition.hpp"

namespace fowt::analysis {

/// The definition with the stages that need a built model resolved into data: the slender-body
/// drift (`platform.wave_drift: {source: slender_body}`) computed from the linear model of the
/// system without it, into mean-drift coefficients for the sea's headings. A definition without
/// such a stage comes back unchanged.
SystemDefinition resolve_model_stages(const SystemDefinition& def);

}  // namespace fowt::analysis
