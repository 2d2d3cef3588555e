#pragma once
/// \file Dynamic inflow: Øye's model as AeroDyn's DBEMT (Snel & Schepers 1995, ECN-C--94-107; the
/// form of Bladed and of the OpenFAST AeroDyn theory manual, section "DBEMT"). Per blade element,
/// the induced velocity W = (W_x, W_y) (W_x = -a V_x normal to the coned plane, W_y = a' V_y in
/// the plane, BEM_Mod 1 components) follows the quasi-steady BEM value W_qs through two
/// first-order stages (first_order_lag.hpp):
///   tau1 W_int' + W_int = W_qs + k tau1 W_qs',   tau2 W' + W = W_int,   k = 0.6,
///   tau1 = 1.1 / (1 - 1.3 min(a_disc, 0.5)) R / U0,   tau2 = (0.39 - 0.26 (r/R)^2) tau1,
/// with a_disc the disc-averaged quasi-steady axial induction, U0 the disc-averaged relative wind
/// along the shaft (RtVAvgxh), R the tip radius, r the element's radius. The loads then use the
/// filtered induction: phi = atan2(V_x + W_x, V_y + W_y).
///
/// Options as AeroDyn's DBEMT_Mod: none = 0 (quasi-steady, the default), oye with tau1_const_s > 0
/// = 1 (constant tau1 = tau1_const), oye with tau1_const_s = 0 = 2 (tau1 from the formula above
/// at every evaluation, the default of `oye`). The states live in UnsteadyAeroState.
namespace fowt::aero {

enum class DynamicInflowModel { none, oye };

struct DynamicInflowOptions {
  DynamicInflowModel model = DynamicInflowModel::none;  ///< (DBEMT_Mod 0; oye = 1 or 2)
  double k = 0.6;              ///< Øye's coupling constant, [0, 1]
  double tau1_const_s = 0.0;   ///< > 0: constant tau1 (DBEMT_Mod 1, AeroDyn tau1_const) [s]; 0: varying (DBEMT_Mod 2)

  bool on() const { return model != DynamicInflowModel::none; }
  /// Throws InputError naming `where` unless k in [0, 1] and tau1_const_s >= 0 (finite).
  void validate(const char* where = "rotor.bem.dynamic_inflow") const;
  bool operator==(const DynamicInflowOptions&) const = default;
};

/// tau1 = 1.1 / (1 - 1.3 min(a_disc, 0.5)) R / U0 [s]; a_disc is clipped to >= 0 and |U0| to >= 0.1 m/s
/// (so that tau1 stays finite in still air: the induction then barely changes).
double oye_tau1_s(double a_disc, double tip_radius_m, double u0_ms);

/// tau2 = (0.39 - 0.26 (r/R)^2) tau1 [s], r/R clipped to [0, 1].
double oye_tau2_s(double tau1_s, double r_over_R);

}  // namespace fowt::aero
