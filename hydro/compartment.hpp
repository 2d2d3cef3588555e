#pragma once
/// \file A compartment: a closed prism inside the hull (a height range of a column, a box in a
/// pontoon, any member section) that holds water. The water's free surface is a horizontal plane in
/// the global frame whatever the hull's attitude, so the water's centre of gravity moves as the hull
/// heels and the free-surface effect on stability comes out of the geometry.
#include <cmath>
#include <string>

#include "core/rigid_motion.hpp"
#include "core/types.hpp"
#include "hydro/hull_definition.hpp"
#include "hydro/member_geometry.hpp"

namespace fowt::hydro {

/// A compartment as data: a prism in the body frame (same geometry keys as a member) and its
/// permeability (the fraction of its volume water can occupy: 1 for an empty tank, ~0.95 for
/// accommodation, ~0.85 for machinery spaces, as in SOLAS II-1/7-3).
struct CompartmentDefinition {
  std::string name;
  MemberShape shape = MemberShape::circular;
  Vec3 end_a_m = Vec3::Zero();  ///< prism axis ends, body frame [m]
  Vec3 end_b_m = Vec3::Zero();
  double diameter_m = 0.0;      ///< circular
  double width_m = 0.0;         ///< rectangular, along the section's local y
  double height_m = 0.0;        ///< rectangular, along the section's local z
  double spin_rad = 0.0;        ///< section spin about the axis (member convention)
  double permeability = 1.0;    ///< (0, 1]
  double initial_volume_m3 = 0.0;  ///< water at t = 0 (ballast) [m^3], <= capacity
  bool operator==(const CompartmentDefinition&) const = default;
};

/// The water in a compartment at a pose: where its free surface is and where its weight acts.
struct InternalWater {
  double volume_m3 = 0.0;          ///< water volume (permeability included) [m^3]
  double level_m = 0.0;            ///< free-surface height, global z [m]
  Vec3 centroid_m = Vec3::Zero();  ///< centre of the water, global [m]
  double surface_area_m2 = 0.0;    ///< free-surface area x permeability [m^2]
  /// Second moment of the free surface about its centroid (global axes), x permeability [m^4]:
  /// the free-surface correction to the restoring, rho g i (Biran, Ship Hydrostatics, ch. 6).
  Mat3 surface_second_moment_m4 = Mat3::Zero();
  bool full = false, empty = true;
  bool operator==(const InternalWater&) const = default;
};

class Compartment {
 public:
  /// Builds the prism (the definition is validated by the caller, see validate_flooding).
  explicit Compartment(const CompartmentDefinition& def);

  const CompartmentDefinition& definition() const { return def_; }
  /// Water it can hold: permeability x prism volume [m^3].
  double capacity_m3() const { return capacity_m3_; }
  /// The prism placed at `pose` (global frame).
  MemberGeometry placed(const RigidMotion& pose) const;
  /// Lowest and highest global z of the prism at `pose` [m].
  void z_extent(const RigidMotion& pose, double& z_min, double& z_max) const;
  /// Water volume below the horizontal plane z = level at `pose` (permeability included) [m^3].
  double volume_below(const RigidMotion& pose, double level_m) const;
  /// The water of volume `volume_m3` at `pose`: its level solved from V(level) = volume by a
  /// safeguarded Newton iteration (dV/dz = the free-surface area), started at `level_hint_m` when
  /// that lies inside the prism's extent (the previous level: 1-3 iterations during a run).
  InternalWater water(const RigidMotion& pose, double volume_m3, double level_hint_m = NAN) const;
  /// Whether a body-frame point lies inside the prism, with a tolerance [m].
  bool contains(const Vec3& p_body_m, double tol_m) const;
  /// Distance of a body-frame point from the prism's surface (walls and end caps) [m].
  double distance_to_boundary(const Vec3& p_body_m) const;

 private:
  CompartmentDefinition def_;
  MemberGeometry body_;  ///< the prism in the body frame
  double capacity_m3_ = 0.0;
};

/// The prism of a member-like definition in the body frame (axis, section axes, size).
MemberGeometry body_geometry(MemberShape shape, const Vec3& a_m, const Vec3& b_m, double diameter_m, double width_m,
                             double height_m, double spin_rad);

/// Whether a body-frame point lies inside the prism `g` (body frame), within `tol_m`.
bool prism_contains(const MemberGeometry& g, const Vec3& p_m, double tol_m);

}  // namespace fowt::hydro
