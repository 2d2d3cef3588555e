#pragma once
/// \file Wind drag on the above-water parts of a floating platform (columns, deck, topside blocks),
/// in the style of the offshore stability and station-keeping standards: per exposed area A,
///   F = 1/2 rho_air C_s C_h A V^2
/// (IMO MODU Code 2009, ch. 3, 3.2 "wind forces"; the same form in 46 CFR 174.055, API RP 2SK and
/// DNV), C_s a shape coefficient (MODU: cylindrical shapes 0.5, hull/deck house/large flat surface
/// 1.0, clustered deck houses 1.1, derrick 1.25, isolated structural shapes 1.5) and C_h the
/// height coefficient of the MODU table (modu_height_coefficient), optional here because a sheared
/// wind field already gives the height variation of V (use one or the other, not both, unless the
/// field is uniform as the code's single design speed is).
///
/// V is the wind of a WindField (aero/wind_field.hpp: steady with shear and gusts, TurbSim full
/// field) at each strip or block, relative to the body's own motion there, so the drag also damps
/// the platform. The force is along the relative velocity (no lift, no moment of its own).
///
/// Cylinder (columns, legs, braces, the tower's lower part): axis a->b in the body frame, drag on
/// the relative velocity component normal to the axis, f = 1/2 rho C_s C_h D |V_n| V_n per length,
/// integrated over strips (at most strip_length_m long, cut at the waterline and at the height
/// coefficient's band edges, so C_h is integrated exactly and the shear and the body rotation to
/// the strip's midpoint). Block (a deck box, a deck house): projected areas A_x, A_y, A_z normal to
/// the body axes and a centre of pressure; for the relative wind direction w (global, unit) the
/// exposed area is |n_x.w| A_x + |n_y.w| A_y + |n_z.w| A_z with n_i the body axes in the global
/// frame (exact for a box's silhouette), C_h at the centre's height; a block is out of the wind
/// when its centre is at or below the waterline.
#include <string>
#include <vector>

#include "aero/wind_field.hpp"
#include "core/linear_contribution.hpp"
#include "core/rigid_motion.hpp"
#include "core/types.hpp"
#include "core/wrench.hpp"

namespace fowt::aero {

/// One exposed part of the platform. Body frame, relative to the platform reference point [m].
struct WindageItem {
  std::string name;
  enum class Kind { cylinder, block } kind = Kind::cylinder;
  // cylinder
  Vec3 end_a_m = Vec3::Zero();  ///< axis end a, body frame [m]
  Vec3 end_b_m = Vec3::Zero();  ///< axis end b, body frame [m]
  double diameter_m = 0.0;      ///< projected width normal to the axis [m], >= 0
  // block
  Vec3 centre_m = Vec3::Zero();  ///< centre of pressure, body frame [m]
  Vec3 area_m2 = Vec3::Zero();   ///< projected areas normal to body x, y, z [m^2], each >= 0
  double shape_coefficient = 1.0;  ///< C_s [-], > 0
  bool operator==(const WindageItem&) const = default;
};

struct WindageDefinition {
  std::vector<WindageItem> items;
  double air_density = 1.225;     ///< [kg/m^3], > 0 (MODU Code's k = 0.0623 kg s^2/m^4 -> 1.222)
  /// true: the MODU height coefficient on each strip's (block's) instantaneous height above the
  /// still-water level; false: C_h = 1.
  bool height_coefficient = true;
  /// true: only what is above the waterline feels the wind (cylinders cut there); false: all of it.
  bool above_water_only = true;
  double strip_length_m = 1.0;    ///< maximum cylinder strip length [m], > 0
  bool operator==(const WindageDefinition&) const = default;
};

class Windage {
 public:
  /// Validates (throws InputError naming the item): diameters and areas >= 0, C_s > 0,
  /// a cylinder's ends distinct, air density and strip length > 0.
  explicit Windage(WindageDefinition def);

  /// Wind load on the body [N, N m] about its reference point, global frame, at time `t_s`, for
  /// the body motion `body` and the wind `wind` (null = still air: then only the body's own motion
  /// makes a relative wind). Only the parts above global z = `waterline_z_m` (the still-water
  /// level) count unless `above_water_only` is off; heights for C_h are measured from it. No heap
  /// allocation.
  Wrench loads(double t_s, const RigidMotion& body, const WindField* wind, double waterline_z_m = 0.0) const;

  /// Damping and stiffness of loads() about `body` (central differences of the body velocity and
  /// pose, 12 evaluations; the mass term is zero). For the linear and static analyses; the time
  /// stepping does not use it.
  LinearContribution linearise(double t_s, const RigidMotion& body, const WindField* wind,
                               double waterline_z_m = 0.0) const;

  /// MODU Code height coefficient C_h for a height above the still-water level [m]: 1.00 below
  /// 15.3 m, then 1.10, 1.20, 1.30, 1.37, 1.43, 1.48, 1.52, 1.56, 1.60, 1.63, 1.67, 1.70, 1.72,
  /// 1.75, 1.77, 1.79 on the bands starting at 15.3, 30.5, 46.0, 61.0, 76.0, 91.5, 106.5, 122.0,
  /// 137.0, 152.5, 167.5, 183.0, 198.0, 213.5, 228.5, 244.0 m, and 1.80 above 256 m (a band's lower
  /// edge belongs to it). Heights below 0 give 1.00.
  static double modu_height_coefficient(double height_above_swl_m);

  const WindageDefinition& definition() const { return def_; }

 private:
  WindageDefinition def_;
};

}  // namespace fowt::aero
