#pragma once
/// \file Steady-state curves of a case's rotor (`fowtsim curve`): the operating point at each wind
/// speed (steady_operating_point.hpp with the case's baseline controller law: power, thrust, rotor
/// speed, pitch), and the aero map Cp(TSR, pitch), Ct(TSR, pitch) at a fixed rotor speed.
/// The rotor stands at rest on its tower (platform and tower undeflected); the wind is the case's
/// steady wind profile (shear, direction) scaled to each speed, or uniform if the case's wind is not
/// steady. Loads are averaged over three azimuths a third of a blade passage apart.
#include "analysis/coupling_types.hpp"
#include <vector>

#include "analysis/steady_operating_point.hpp"
#include "coupling/system_definition.hpp"

namespace fowt::analysis {

struct CurvePoint {
  double wind_ms = 0.0;
  SteadyOperatingPoint op;
  double gen_power_W = 0.0;   ///< generator torque x speed x efficiency
};

/// One point per wind speed. Throws InputError without a rotor or without a baseline controller
/// (the steady law comes from it), NumericalError where no balance exists.
std::vector<CurvePoint> power_curve(const SystemDefinition& sys, const std::vector<double>& winds_ms);

struct AeroMapPoint {
  double tsr = 0.0, pitch_rad = 0.0, wind_ms = 0.0;
  double cp = 0.0, ct = 0.0;
  double power_W = 0.0, thrust_N = 0.0;
};

/// Cp and Ct over the grid (TSR from the tip radius and the hub-height speed), rotor speed fixed.
std::vector<AeroMapPoint> aero_map(const SystemDefinition& sys, double rotor_speed_rads, const std::vector<double>& tsr,
                                   const std::vector<double>& pitch_rad);

}  // namespace fowt::analysis
