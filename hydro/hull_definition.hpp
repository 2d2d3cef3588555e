#pragma once
/// \file A hull as data: a list of members (circular cylinders, rectangular prisms), validated input.
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "hydro/potential_flow_definition.hpp"

namespace fowt::hydro {

enum class MemberShape { circular, rectangular };

/// Properties of one end of a member: the closing cap, optionally a heave plate larger than the
/// member, and the axial (end) drag and added mass that act there.
struct MemberEnd {
  double plate_diameter_m = 0.0;  ///< circular heave plate diameter; 0 = the member's own section
  double cd_axial = 0.0;          ///< axial drag coefficient on the end area [-]
  double ca_axial = 0.0;          ///< axial added mass coefficient; added mass = ca_axial rho (2/3) pi R^3
                                  ///< with R the end (plate) radius, as HydroDyn's AxCa [-]
  bool operator==(const MemberEnd&) const = default;
};

/// One member. Geometry in the body frame, relative to the platform reference point [m].
/// Circular: `diameter_m`. Rectangular: side `width_m` along the section's local y axis and
/// `height_m` along its local z axis; the section's local axes: x along a->b, local z the
/// projection of the body z axis normal to x (or body x for a vertical member), then spun by `spin_rad`.
struct MemberDefinition {
  std::string name;
  MemberShape shape = MemberShape::circular;
  Vec3 end_a_m = Vec3::Zero();
  Vec3 end_b_m = Vec3::Zero();
  double diameter_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;
  double spin_rad = 0.0;
  double cd = 0.0;    ///< transverse drag coefficient (rectangular: in local y)
  double cd_z = 0.0;  ///< rectangular: transverse drag coefficient in local z
  double ca = 0.0;    ///< transverse added mass coefficient (rectangular: in local y)
  double ca_z = 0.0;  ///< rectangular: transverse added mass coefficient in local z
  double cp = 1.0;    ///< dynamic-pressure (Froude-Krylov) coefficient [-]
  MemberEnd end_a, end_b;
  double strip_length_m = 1.0;  ///< maximum strip length [m]
  bool maccamy_fuchs = false;   ///< MacCamy-Fuchs correction of the transverse inertia (circular)
  bool flooded = false;         ///< free-flooding: no buoyancy, no Froude-Krylov on its volume
  /// Covered by the hull's potential flow (HydroDyn's PropPot): its buoyancy, Froude-Krylov,
  /// diffraction and added mass come from the panel code, so the strips keep the viscous drag only
  /// (transverse and axial).
  bool potential_flow = false;
  bool operator==(const MemberDefinition&) const = default;
};

enum class HydrostaticsModel { nonlinear, linear };

struct HullDefinition {
  std::vector<MemberDefinition> members;
  HydrostaticsModel hydrostatics = HydrostaticsModel::nonlinear;
  /// Potential flow from a panel code beside the members (hydro/potential_flow_definition.hpp).
  std::optional<PotentialFlowDefinition> potential_flow;
  bool operator==(const HullDefinition&) const = default;
};

}  // namespace fowt::hydro
