#pragma once
/// \file The tower's influence on the blade inflow, as AeroDyn v15 (OpenFAST AeroDyn theory manual,
/// "Tower influence models"; TwrPotent = 1 and TwrShadow = 1):
///
/// Local tower frame at the point p of the axis nearest the blade node x (the projection of x on
/// the axis, or the end beyond an end): z along the axis, x along the wind relative to the tower
/// there with its axial part removed, V_perp = V_wind(p) - V_tower(p) - (. e_z) e_z, W = |V_perp|;
/// y = z cross x. With R = D(p)/2 the local radius: xbar = (x - p).e_x / R, ybar = (x - p).e_y / R,
/// rbar = sqrt(xbar^2 + ybar^2), and zbar the axial distance beyond an end / R (0 alongside).
///
/// - Potential flow round a cylinder (a 2-D doublet; TwrPotent = 1; e.g. Batchelor, An
///   Introduction to Fluid Dynamics, 1967, sec. 6.6):
///     u = (-xbar^2 + ybar^2) / rbar^4,   v = -2 xbar ybar / rbar^4   (fractions of W),
///   so the total velocity along x is W (1 - (xbar^2 - ybar^2) / rbar^4): zero at the stagnation
///   point xbar = -1, 2 W at the sides ybar = +-1.
/// - Powles' downwind shadow (TwrShadow = 1; S. R. J. Powles, "The effects of tower shadow on the
///   dynamics of a horizontal-axis wind turbine", Wind Engineering 7 (1983) 26-42):
///     u_s = -Cd / sqrt(rbar) cos^2(pi/2 ybar / sqrt(rbar))   for xbar > 0 and |ybar| < sqrt(rbar), else 0,
///   limited to u_s >= -0.5 (AeroDyn, against flow reversal just behind the tower).
/// - Disturbance added to the inflow: W [(u + u_s) e_x + v e_y].
/// - Ends and exclusions (AeroDyn): for 0 < |zbar| < 1 xbar and ybar are divided by
///   cos(pi/2 zbar) (a cos^2 taper of the potential flow), none for |zbar| >= 1; none where the
///   clearance |x - p| - R is <= 0.01 D (inside or on the surface) or > 20 D.
#include "aero/tower_aero_definition.hpp"
#include "aero/wind_field.hpp"
#include "core/types.hpp"

namespace fowt::aero {

/// Disturbance fractions (of W) along the local x (downwind) and y.
struct TowerFlowFractions {
  double u = 0.0;
  double v = 0.0;
  bool operator==(const TowerFlowFractions&) const = default;
};

/// Potential flow round the cylinder at (xbar, ybar) (normalised by the radius). rbar > 0.
TowerFlowFractions tower_potential_flow(double xbar, double ybar);

/// Powles' shadow deficit fraction at (xbar, ybar) for drag coefficient `cd` (<= 0; 0 upwind and
/// outside the wake), limited to >= -0.5.
double powles_shadow(double xbar, double ybar, double cd);

/// The disturbance velocity added to the undisturbed wind at `x_m` (global) by the tower along
/// `axis` at time `t_s`, with the influences `tower` has on [m/s]. Evaluates the wind once, at the
/// nearest point of the axis. Zero if both influences are off. No allocation.
Vec3 tower_inflow_disturbance(const TowerAeroDefinition& tower, const TowerAxis& axis, const Vec3& x_m,
                              const WindField& wind, double t_s);

}  // namespace fowt::aero
