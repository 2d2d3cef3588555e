#pragma once
/// \file Geometry of one prismatic member (circular or rectangular section) cut by a horizontal
/// water plane: submerged cross-section (circular segment / clipped rectangle), submerged volume
/// and its first moment, and the waterplane cut. Pure functions on fixed-size data, no allocation.
#include "core/types.hpp"
#include "hydro/hull_definition.hpp"

namespace fowt::hydro {

/// A member placed in the global frame: axis from `a_m` along the unit vector `t` for `length_m`;
/// the section's orthonormal axes `e1` (local y) and `e2` (local z), both normal to `t`.
struct MemberGeometry {
  MemberShape shape = MemberShape::circular;
  Vec3 a_m = Vec3::Zero();
  Vec3 t = Vec3::UnitX();
  Vec3 e1 = Vec3::UnitY();
  Vec3 e2 = Vec3::UnitZ();
  double length_m = 0.0;
  double radius_m = 0.0;  ///< circular
  double width_m = 0.0;   ///< rectangular, along e1
  double height_m = 0.0;  ///< rectangular, along e2

  double section_area_m2() const;
  /// Half of the section's vertical extent: the section centre may sit this far above / below
  /// the plane before the section becomes partly dry / wet [m].
  double vertical_half_extent_m() const;
  bool operator==(const MemberGeometry&) const = default;
};

/// The submerged part of one cross-section (the part with global z < level).
struct SectionCut {
  double area_m2 = 0.0;
  Vec3 first_moment_m3 = Vec3::Zero();  ///< integral of the offset from the section centre over the wet area [m^3]
  bool operator==(const SectionCut&) const = default;
};

/// Cross-section of `g` whose centre is `h_m` below the plane (h = level - z_centre; h < 0: above).
/// Circular: circular segment, area R^2 (phi - sin phi cos phi) with d = -R cos phi the signed
/// distance of the chord from the centre. Rectangular: the rectangle clipped by the half-plane
/// (Sutherland-Hodgman, <= 5 vertices), area and centroid by the shoelace formula.
SectionCut cut_section(const MemberGeometry& g, double h_m);

/// Submerged volume of a member and its first moment about the global origin.
struct SubmergedVolume {
  double volume_m3 = 0.0;
  Vec3 first_moment_m4 = Vec3::Zero();  ///< integral of x dV [m^4]; centre of buoyancy = this / volume
  bool operator==(const SubmergedVolume&) const = default;
};

/// Exact volume of the prism below the plane z = level_m (slices normal to the axis, Cavalieri):
/// fully wet / dry axial intervals in closed form; the partly wet interval by Gauss-Legendre:
/// circular sections in the segment angle phi (smooth integrand, 12 points, error < 1e-12 rel.),
/// rectangular sections piecewise between the corner crossings (piecewise polynomial, 3 points
/// per piece, exact).
SubmergedVolume submerged_volume(const MemberGeometry& g, double level_m);

/// The cut of a member by the plane z = level_m, as an area with its centroid and second moment.
struct WaterplaneCut {
  double area_m2 = 0.0;
  Vec3 centroid_m = Vec3::Zero();    ///< global, z = level
  Mat3 second_moment_m4 = Mat3::Zero();  ///< integral of (x - c)(x - c)^T dA about the centroid
  bool operator==(const WaterplaneCut&) const = default;
};

/// Waterplane cut. Circular member: the union of its sections' chords at the surface, clipped by
/// the end planes — the ellipse of area pi R^2 / |t_z| when the cut lies within the member, part of
/// it near an end, the rectangle L x chord on a level member, and the chords of a nearly level one
/// whose axis meets the plane far beyond its ends (closed form; it is the derivative of
/// submerged_volume with the level, so the hydrostatic stiffness is the tangent of the buoyancy).
/// Rectangular member: likewise its sections' chords, clipped by the ends (the parallelogram of
/// the section projected along t when the cut lies within the member; Gauss-Legendre on the pieces
/// between the corners' crossings, exact); a vertical one: its section. No crossing: empty.
WaterplaneCut waterplane_cut(const MemberGeometry& g, double level_m);

/// Section axes of a member from its axis `t` (unit, body frame) and spin (hull_definition.hpp):
/// e2 = body z projected normal to t (body x if t is vertical), e1 = e2 x t, then both spun
/// about t by `spin_rad`.
void section_axes(const Vec3& t, double spin_rad, Vec3& e1, Vec3& e2);

}  // namespace fowt::hydro
