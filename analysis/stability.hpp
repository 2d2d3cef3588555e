#pragma once
/// \file Static stability of a free-floating hull, intact and damaged: the hydrostatic equilibrium
/// (heave, heel and trim free), the righting-arm (GZ) curve about any horizontal axis with the
/// hull free to trim, the wind heeling-moment curve, and the classification measures taken from
/// them (equilibrium heel, range of stability, downflooding angles, the area-ratio criterion).
/// The same hull, masses and compartments as the time domain; no mooring (the unit "floats free of
/// mooring restraint", MODU Code 3.2.2); still water.
#include "analysis/coupling_types.hpp"
#include <functional>
#include <string>
#include <vector>

#include "coupling/floating_platform.hpp"
#include "coupling/stability_options.hpp"

namespace fowt::analysis {

/// A loading condition: water in each compartment. Compartments `open_to_sea` are flooded to the
/// outside water level at every attitude (a damaged compartment); the others hold `volumes_m3`
/// with a level free surface (ballast, prescribed flooding).
struct StabilityCondition {
  std::string name;
  std::vector<double> volumes_m3;
  std::vector<bool> open_to_sea;
  double water_scale = 1.0;  ///< scales every compartment's water (the continuation of the equilibrium solver)
};

/// The intact condition (initial fills) and, when the case defines damage, the damaged one: every
/// compartment with an opening to the sea open to the sea, every prescribed flooding complete.
std::vector<StabilityCondition> stability_conditions(const FloatingPlatform& p);

/// Hydrostatic loads at a pose in still water: buoyancy of the hull, weight of the structure and of
/// the compartments' water (open compartments: their water to the outside level, the added-weight
/// view; the lost-buoyancy view gives the same wrench). About the reference point, global.
struct HydrostaticLoads {
  Wrench total;
  double weight_N = 0.0;       ///< structure + fixed water (the displacement of the lost-buoyancy view)
  double open_water_N = 0.0;   ///< the water in open compartments at this pose
};
HydrostaticLoads hydrostatic_loads(const FloatingPlatform& p, const StabilityCondition& c, const RigidMotion& pose);

/// The free-floating equilibrium: heave, and the rotations about global x and y, solved by Newton
/// with finite-difference slopes from `start` (yaw and the horizontal position kept), continued
/// from the hull without its water in up to 16 steps of the water's amount. Throws NumericalError
/// if it does not converge (the condition has no equilibrium: it sinks or capsizes).
RigidMotion free_floating_equilibrium(const FloatingPlatform& p, const StabilityCondition& c, RigidMotion start = {});

/// Optional heeling moment: the wind's moment about the heel axis at a pose [N m] (> 0 heels further).
using HeelingMoment = std::function<double(const RigidMotion& pose, const Vec3& heel_axis)>;

struct GzPoint {
  double heel_rad = 0.0;
  double gz_m = 0.0;                 ///< righting moment / (g x displacement of the lost-buoyancy view)
  double righting_moment_Nm = 0.0;   ///< moment opposing the heel (> 0 rights the hull)
  double heeling_moment_Nm = 0.0;    ///< the wind's, at this heel
  double heave_m = 0.0, trim_rad = 0.0;
  double downflooding_freeboard_m = NAN;  ///< lowest downflooding point above the water (< 0: under)
};

struct GzSummary {
  std::string condition;
  double axis_rad = 0.0;
  double displacement_kg = 0.0;
  double gm_m = NAN;                 ///< slope of GZ at the equilibrium heel
  double equilibrium_heel_rad = NAN; ///< no wind
  double wind_heel_rad = NAN;        ///< first intercept with the heeling curve
  double second_intercept_rad = NAN;
  double vanishing_rad = NAN;        ///< angle of vanishing stability (GZ back to 0)
  double range_rad = NAN;            ///< vanishing - equilibrium
  double downflooding_rad = NAN;     ///< first downflooding point under water
  double curve_end_rad = NAN;        ///< largest heel with a trim equilibrium (< max: the hull capsizes in trim)
  double area_righting = NAN, area_heeling = NAN, area_ratio = NAN;  ///< [N m rad], to the limit angle
  bool criterion_met = false;
};

struct GzCurve {
  GzSummary summary;
  std::vector<GzPoint> points;  ///< heel from -max to +max
};

/// GZ curve about the horizontal axis at `axis_rad` from global x, free to trim, with the summary.
GzCurve gz_curve(const FloatingPlatform& p, const StabilityCondition& c, double axis_rad, const StabilityOptions& o,
                 const HeelingMoment& wind = {});

}  // namespace fowt::analysis
