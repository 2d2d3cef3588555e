#pragma once
/// \file Flooding as data and its flow laws: compartments, openings (to the sea or between
/// compartments), prescribed flooding rates and downflooding points; the orifice law on the
/// instantaneous heads. No state: the coupling carries the water volumes and integrates them.
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "hydro/compartment.hpp"
#include "hydro/hull_definition.hpp"

namespace fowt::hydro {

/// An opening of area S with discharge coefficient c, on the boundary of `compartment`, to the sea
/// (`other` < 0) or to compartment `other`. Flow Q = c S sqrt(2 g |dh|) from the higher head to the
/// lower (Torricelli with a discharge coefficient), heads measured from the opening: dh = h_out -
/// h_in with h = max(level - z_opening, 0) on each side, i.e. free discharge when one side is below
/// the opening, submerged-orifice flow when both are above it. Compartments are vented (no air
/// cushion).
struct OpeningDefinition {
  std::string name;
  int compartment = 0;
  int other = -1;                  ///< -1: the sea
  Vec3 position_m = Vec3::Zero();  ///< body frame [m]
  double area_m2 = 0.0;
  double discharge_coefficient = 0.6;
  double open_time_s = 0.0;        ///< the damage happens (the opening opens) at this time [s]
  double close_time_s = std::numeric_limits<double>::infinity();  ///< and closes (a valve, a repair) [s]
  bool operator==(const OpeningDefinition&) const = default;
};

/// Published time-domain damage studies prescribe the flooding instead: a constant mass rate R
/// into a compartment from t_start to t_end, M(t) = M0 + R (t - t_start), then the post-flooding mass.
struct PrescribedFlooding {
  int compartment = 0;
  double mass_rate_kgs = 0.0;  ///< R [kg/s] (negative: pumping out)
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  bool operator==(const PrescribedFlooding&) const = default;
};

/// A vent, hatch or door that lets water in once it goes under: an event is logged when the sea
/// surface rises above it.
struct DownfloodingPoint {
  std::string name;
  Vec3 position_m = Vec3::Zero();  ///< body frame [m]
  bool operator==(const DownfloodingPoint&) const = default;
};

struct FloodingDefinition {
  std::vector<CompartmentDefinition> compartments;
  std::vector<OpeningDefinition> openings;
  std::vector<PrescribedFlooding> prescribed;
  std::vector<DownfloodingPoint> downflooding;
  /// A run ends as a capsize when the heel (angle of the body z axis from the vertical) exceeds this.
  double capsize_heel_rad = 60.0 * kDegToRad;
  bool empty() const { return compartments.empty(); }
  bool operator==(const FloodingDefinition&) const = default;
};

/// Checks a flooding definition against the hull it belongs to and appends every problem to
/// `errs` (key paths under `where`): permeability in (0, 1], sizes > 0, initial volumes within the
/// capacity, every compartment inside the hull's members, every opening on its compartment's
/// boundary (and on the other compartment's for an internal opening), indices and times valid.
void validate_flooding(const FloodingDefinition& def, const HullDefinition& hull, const std::string& where,
                       ErrorList& errs);

/// A point of the compartment's surface that lies in no member of `hull` (1 cm tolerance), or
/// nothing when the compartment is inside the hull.
std::optional<Vec3> compartment_point_outside(const CompartmentDefinition& c, const HullDefinition& hull);

/// Tolerance within which an opening counts as on a compartment's boundary: 1 % of the
/// compartment's smallest dimension, at least 1 cm [m].
double boundary_tolerance(const Compartment& c);

/// The orifice law: flow into the compartment [m^3/s] through an opening of area S, discharge
/// coefficient c, at height z_opening, with the outside level z_out and the inside level z_in.
double orifice_inflow(double c, double area_m2, double gravity_ms2, double z_opening_m, double z_out_m, double z_in_m);

/// The net prescribed inflow [m^3/s] into each compartment averaged over [t0, t1] (exact for the
/// piecewise-constant rates), added to `rate`.
void add_prescribed_inflow(std::span<const PrescribedFlooding> p, double density_kgm3, double t0_s, double t1_s,
                           std::span<double> rate_m3s);

}  // namespace fowt::hydro
