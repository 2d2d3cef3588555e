#pragma once
/// \file The tower as the aerodynamics sees it: diameter and drag coefficient against the height
/// along its axis (AeroDyn's tower table TwrElev, TwrDiam, TwrCd; the NREL 5 MW deck
/// NRELOffshrBsline5MW_OC3Hywind_AeroDyn.dat: 6.5 m at 10 m to 3.87 m at 87.6 m above MSL, Cd = 1),
/// and which of its influences on the blade inflow are on (AeroDyn TwrPotent, TwrShadow). The axis
/// itself moves with the platform and the tower's deflection, so the caller supplies it per
/// evaluation (TowerAxis).
#include <vector>

#include "core/types.hpp"

namespace fowt::aero {

struct TowerAeroDefinition {
  bool potential_flow = false;  ///< potential flow round the tower on the blade inflow (TwrPotent = 1); default off
  bool shadow = false;          ///< Powles' downwind shadow on the blade inflow (TwrShadow = 1); default off
  bool drag = false;            ///< the wind's drag on the tower, applied by the coupling (TwrAero); default off
  std::vector<double> height_m;    ///< stations: distance from the tower base along its axis [m], strictly increasing, >= 0
  std::vector<double> diameter_m;  ///< outer diameter at the stations [m], > 0
  std::vector<double> cd;          ///< drag coefficient at the stations [-], >= 0

  bool influences_inflow() const { return potential_flow || shadow; }
  bool needs_table() const { return potential_flow || shadow || drag; }
  bool has_table() const { return !height_m.empty(); }
  /// Throws InputError naming `where` and the station unless the table is consistent (same
  /// lengths, increasing heights, positive diameters, Cd >= 0); a table is required when an
  /// influence is on.
  void validate(const char* where = "tower_aero") const;
  /// Diameter and Cd at `h_m` along the axis: linear interpolation, held constant beyond the ends.
  double diameter_at(double h_m) const;
  double cd_at(double h_m) const;
  bool operator==(const TowerAeroDefinition&) const = default;
};

/// The tower's axis now, global frame (it moves and deflects): a straight line base -> top, with
/// the velocities of its ends (linear in between) for the wind relative to the tower.
struct TowerAxis {
  Vec3 base_m = Vec3::Zero();             ///< tower base (height 0 of TowerAeroDefinition) [m]
  Vec3 top_m = Vec3::Zero();              ///< tower top [m]
  Vec3 base_velocity_ms = Vec3::Zero();   ///< [m/s]
  Vec3 top_velocity_ms = Vec3::Zero();    ///< [m/s]
  bool operator==(const TowerAxis&) const = default;
};

}  // namespace fowt::aero
