#pragma once
/// \file The wind heeling moment of the stability analysis, from the platform's windage (the same
/// definition and coefficients as the wind loads on the hull in the time domain).
#include "analysis/coupling_types.hpp"
#include "analysis/stability.hpp"
#include "coupling/system_definition.hpp"

namespace fowt::analysis {

/// Whether the case defines wind areas on the platform (`platform.windage`).
bool has_wind_heeling(const SystemDefinition& sys);

/// The heeling moment of a uniform wind of `speed_ms` blowing across the heel axis (towards
/// a x z, so that it heels the hull further), about the heel axis through the centre of lateral
/// resistance of the underwater hull (MODU Code 3.2.2: "the vertical distance from the centre of
/// pressure of all surfaces exposed to the wind to the centre of lateral resistance of the
/// underwater body, the unit floating free of mooring restraint").
HeelingMoment wind_heeling_moment(const SystemDefinition& sys, const FloatingPlatform& p, double speed_ms);

}  // namespace fowt::analysis
