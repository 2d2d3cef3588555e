#pragma once
/// \file The slender-body mean-drift coefficients of a system (`platform.wave_drift: {source:
/// slender_body}`, docs/second_order.md): hydro::SlenderBodyDrift on the system's hull, with the
/// body's first-order motions from the linear model of `fowtsim linear` (coupling/
/// linear_screening.hpp: the static equilibrium in calm water with the mean wind and current, the
/// viscous drag linearised for the linear section's sea, else environment.waves), or held fixed at
/// the reference pose.
#include "analysis/coupling_types.hpp"
#include <vector>

#include "coupling/system_definition.hpp"
#include "hydro/wave_drift.hpp"

namespace fowt::analysis {

/// The terms to sum: those `terms:` names, or, without it, those the time-domain strip model
/// (hydro/hull.cpp) does not carry already on its instantaneous wetted geometry: all but
/// relative_elevation, waterline_wedge and load_rotation, and, with `exact_kinematics` (the field
/// summed at the strips' displaced positions), motion_gradient (docs/second_order.md).
hydro::SlenderTermSet slender_terms(const hydro::SlenderDriftOptions& o, bool exact_kinematics);

/// Coefficients for each of `headings_rad` (wave travel directions) on def.slender_drift's
/// frequencies, of slender_terms(*def.slender_drift, exact_kinematics). `def.slender_drift` must be set.
hydro::DriftCoefficients slender_body_drift(const SystemDefinition& def, const std::vector<double>& headings_rad,
                                            bool exact_kinematics);

/// The distinct directions of a sea's components (within 1e-9 rad), in first-seen order.
std::vector<double> distinct_headings(const std::vector<hydro::WaveComponent>& components);

}  // namespace fowt::analysis
