#pragma once
/// \file The aerodynamic description of one blade: nodes along the pitch axis (AeroDyn v15 blade
/// file, BlSpn .. BlAFID), in SI units and radians.
#include <string>
#include <vector>

namespace fowt::aero {

/// One blade node (AeroDyn v15 names in brackets).
struct BladeNode {
  double span_m = 0.0;         ///< distance from the blade root along the pitch axis [m] (BlSpn)
  double crv_ac_m = 0.0;       ///< out-of-plane offset of the aerodynamic centre, + downwind [m] (BlCrvAC)
  double swp_ac_m = 0.0;       ///< in-plane offset of the aerodynamic centre, + opposite to rotation [m] (BlSwpAC)
  double crv_angle_rad = 0.0;  ///< local out-of-plane curvature angle [rad] (BlCrvAng; read, not used by BEM_Mod 1)
  double twist_rad = 0.0;      ///< aerodynamic twist, + towards feather (reduces alpha) [rad] (BlTwist)
  double chord_m = 0.0;        ///< chord [m] (BlChord), > 0
  int airfoil = 0;             ///< index into the rotor's airfoil list, 0-based (BlAFID - 1)
  bool operator==(const BladeNode&) const = default;
};

/// The nodes of one blade, root to tip.
struct BladeDefinition {
  std::vector<BladeNode> nodes;

  /// Throws InputError naming `where` (e.g. the blade file) listing every problem: fewer than 2
  /// nodes; span not starting at >= 0 or not strictly increasing; chord <= 0; twist or offsets not
  /// finite; airfoil index outside [0, n_airfoils).
  void validate(std::size_t n_airfoils, const std::string& where = "blade") const;
  /// Span of the last node [m] (tip radius = hub radius + this, without precone).
  double length_m() const { return nodes.empty() ? 0.0 : nodes.back().span_m; }
  bool operator==(const BladeDefinition&) const = default;
};

}  // namespace fowt::aero
