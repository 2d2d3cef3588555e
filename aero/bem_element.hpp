#pragma once
/// \file The induction solve of one blade element: blade-element/momentum theory written as one
/// residual equation in the inflow angle phi (Ning 2014), bracketed and solved with Brent's method,
/// so it converges for every inflow — normal operation, parked and feathered, zero rotor speed,
/// reversed axial flow, the propeller-brake region. Quasi-steady (dynamic inflow and dynamic stall
/// wrap this solve in RotorAero); optionally warm-started from a previous root.
///
/// Sources: S. A. Ning, "A simple solution method for the blade element momentum equations with
/// guaranteed convergence", Wind Energy 17 (2014) 1327-1345 (residual, regions, brackets);
/// M. L. Buhl, "A new empirical relationship between thrust coefficient and induction factor for the
/// turbulent windmill state", NREL/TP-500-36834 (2005) (high-induction correction, AeroDyn's); the
/// HAWC2 relation a = k3 CT^3 + k2 CT^2 + k1 CT, k1 = 0.2460, k2 = 0.0586, k3 = 0.0883 (H. A. Madsen,
/// T. J. Larsen, G. R. Pirrung, A. Li, F. Zahle, "Implementation of the blade element momentum model on
/// a polar grid and its aeroelastic load impact", Wind Energ. Sci. 5 (2020) 1-27) as the alternative;
/// Prandtl tip and
/// hub loss as in Burton et al., Wind Energy Handbook, 2nd ed. (2011), sec. 3.8; skewed-wake
/// correction of Pitt & Peters (1981) / Glauert, K = 15 pi / 32, wake angle chi = (1 + 0.6 a) chi0
/// (Burton et al. sec. 4.2.5), as AeroDyn v15 applies it with Skew_Mod = 1.
#include <optional>

#include "aero/airfoil_polar.hpp"
#include "core/types.hpp"

namespace fowt::aero {

/// How the axial induction follows from the element's thrust in the windmill states (0 <= a < 1).
enum class InductionRelation {
  buhl,    ///< momentum CT = 4 a (1 - a) F up to a = 0.4, Buhl's parabola above (AeroDyn v15)
  madsen,  ///< CT / F = C(a), C the inverse of HAWC2's cubic a(CT) (Madsen et al. 2020), for every a
};

/// Options of the BEM solve (AeroDyn v15 names in brackets; defaults as the NREL 5 MW AeroDyn file).
struct BemOptions {
  bool tip_loss = true;                   ///< Prandtl tip loss (TipLoss)
  bool hub_loss = true;                   ///< Prandtl hub loss (HubLoss)
  bool tangential_induction = true;       ///< solve a'; false: a' = 0 (TanInd)
  bool drag_in_axial = false;             ///< Cd in the axial-induction equation (AIDrag)
  bool drag_in_tangential = false;        ///< Cd in the tangential-induction equation (TIDrag)
  bool high_induction_correction = true;  ///< the induction relation below; false: momentum throughout
  InductionRelation induction_relation = InductionRelation::buhl;  ///< (no AeroDyn equivalent: AeroDyn is Buhl)
  bool skew_correction = true;            ///< Pitt-Peters redistribution of a over the azimuth (Skew_Mod 1)
  double skew_factor = 15.0 * kPi / 32.0; ///< K of the skew correction (SkewRedistrFactor), [-]
  double tolerance_rad = 1e-10;           ///< convergence tolerance on phi [rad], > 0
  int max_iterations = 100;               ///< Brent iterations per element (MaxIter), >= 1
  /// Warm start (no AeroDyn equivalent): RotorAero passes each element's root of the previous
  /// evaluation held in the output as the guess of solve_element, which then takes the root
  /// nearest the guess. Continuous loads between nearby states where R(phi) has several roots
  /// (stall), and fewer residual evaluations. Identical results (to tolerance_rad) where the root
  /// is unique. false: every solve is cold (Ning's brackets only), whatever the output holds.
  bool warm_start = true;
  double warm_start_step_rad = 1e-3;      ///< first half-width of the search around the guess [rad], > 0
  double warm_start_max_rad = 0.25;       ///< widest half-width; no sign change within it: cold solve [rad]

  /// Throws InputError naming `where` unless the tolerance and iteration count are positive.
  void validate(const char* where = "bem") const;
  bool operator==(const BemOptions&) const = default;
};

/// Geometry of one element at this instant.
struct ElementGeometry {
  double r_m = 0.0;        ///< local radius: distance from the shaft axis [m], > 0
  double r_tip_m = 0.0;    ///< local radius of the blade tip [m] (tip loss)
  double r_hub_m = 0.0;    ///< local radius of the blade root [m] (hub loss)
  double chord_m = 0.0;    ///< [m]
  double theta_rad = 0.0;  ///< twist + pitch [rad]: alpha = phi - theta
  int n_blades = 3;
  bool operator==(const ElementGeometry&) const = default;
};

/// Relative wind at the element, in the coned blade frame, without induction.
struct ElementInflow {
  double vx_ms = 0.0;  ///< normal to the coned rotor plane, + downwind (through the disc the usual way) [m/s]
  double vy_ms = 0.0;  ///< in the plane, + against the blade's motion (= Omega r in still air) [m/s]
  double skew_rad = 0.0;          ///< chi0: angle of the disc-averaged relative wind from the shaft axis [rad]
  double skew_azimuth_rad = 0.0;  ///< angle of the element's radial direction from the in-plane skew direction
                                  ///< (where the skewed wake lies, induction largest) [rad]
  bool operator==(const ElementInflow&) const = default;
};

/// The regime the converged phi lies in.
enum class BemRegion {
  no_induction,     ///< |Vx| or |Vy| negligible: phi = atan2(Vx, Vy), a = a' = 0 (as AeroDyn)
  momentum,         ///< a <= 0.4 (or any a with the correction off): a = k / (1 + k) (madsen: its relation)
  high_induction,   ///< 0.4 < a < 1: Buhl's empirical relation (madsen: its relation)
  propeller_brake,  ///< a > 1: a = k / (k - 1)
  not_converged     ///< no bracket found (should not happen): no induction, as the fallback
};

/// Result of the solve. Cl, Cd, Cm are at the final alpha; cn, ct are the full force coefficients
/// (with drag) normal to the plane (+ downwind) and along the blade's motion (+ driving).
struct ElementSolution {
  double phi_rad = 0.0;    ///< inflow angle from the rotor plane [rad], in (-pi, pi]
  double phi_root_rad = 0.0;     ///< the root of R(phi), before the skew correction [rad]
  double phi_root_q1_rad = 0.0;  ///< phi_root_rad mirrored into the first quadrant of (Vx, Vy) (mirror_phi) [rad]:
                                 ///< the next warm start's guess
  double alpha_rad = 0.0;  ///< angle of attack [rad]
  double a = 0.0;          ///< axial induction (after the skew correction) [-]
  double ap = 0.0;         ///< tangential induction [-]
  double w_ms = 0.0;       ///< relative speed including induction [m/s]
  double cl = 0.0, cd = 0.0, cm = 0.0;
  double cn = 0.0;         ///< Cl cos(phi) + Cd sin(phi)
  double ct = 0.0;         ///< Cl sin(phi) - Cd cos(phi)
  double loss = 1.0;       ///< Prandtl factor F = F_tip F_hub at the solution [-]
  double residual = 0.0;   ///< |R(phi)| at the solution (R normalised by |V|) [-]
  int iterations = 0;      ///< Brent iterations (residual evaluations of the bracketing not counted)
  bool warm_started = false;  ///< the root was bracketed around the guess
  bool induction_limited = false;  ///< a or a' was held to AeroDyn's limits (-1 <= a <= 1.5, |a'| <= 1)
                                   ///< and phi re-formed from them
  BemRegion region = BemRegion::no_induction;
  bool converged() const { return region != BemRegion::not_converged; }
  bool operator==(const ElementSolution&) const = default;
};

/// Prandtl's factor F = F_tip F_hub, F_tip = 2/pi acos(exp(-B (R - r) / (2 r |sin phi|))), F_hub the
/// same with (r - R_hub) / R_hub; each factor held >= 1e-4 (F = 0 at the tip and root nodes would
/// make the induction equations singular; the loads there still tend to zero).
double prandtl_loss(const ElementGeometry& g, double phi_rad, const BemOptions& opt);

/// phi mirrored between the quadrant of (Vx, Vy) and the first quadrant, as Ning's brackets are:
/// Vy < 0 maps phi to pi - phi, then Vx < 0 maps it to -phi (result in [-pi, pi]). Applied twice
/// with the same signs it is the identity. Both maps are continuous where the component they
/// mirror changes sign (phi = pi/2 for Vy, 0 for Vx), so a guess carried in the first-quadrant
/// frame follows its branch when the inflow turns.
double mirror_phi(double phi_rad, bool vx_neg, bool vy_neg);

/// Ning's residual R(phi) = [Vy sin(phi) / (1 - a) - Vx cos(phi) / (1 + a')] / |V|, with a and a' the
/// momentum (or Buhl, or propeller-brake) induction implied by phi (written without 1/(1 - a)
/// singularities, as Ning does). A root is a converged BEM state. Exposed for the tests.
double bem_residual(double phi_rad, const ElementGeometry& g, const ElementInflow& v, const AirfoilPolar& af,
                    const BemOptions& opt);

/// Solves one element. Never throws for finite inputs and always returns finite values.
///
/// Without a guess (cold): Ning's three brackets in order, then a scan of the circle. With a guess
/// `phi_guess_rad`, given in the first-quadrant frame (a previous solution's phi_root_q1_rad; it is
/// mirrored into the quadrant of (Vx, Vy), then ignored unless finite and more than 1e-3 rad from
/// 0 and +-pi): first a search outwards from the guess for a sign change of R, over
/// [g - d, g + d] with d = warm_start_step_rad, 4 d, 16 d, ... up to warm_start_max_rad, clipped
/// to the guess's open half-circle (0, pi) or (-pi, 0), where R is continuous, less 1e-3 rad at
/// each end (R is steepest there); the first interval
/// with a sign change (the nearer of the two sides) is solved with Brent's method. Without a sign
/// change there the cold search follows, so convergence is guaranteed as before. A unique root is
/// found either way (to tolerance_rad); with several, the warm start keeps the one nearest the
/// guess (the branch the previous state was on), and states far apart get the cold choice.
ElementSolution solve_element(const ElementGeometry& g, const ElementInflow& v, const AirfoilPolar& af,
                              const BemOptions& opt, std::optional<double> phi_guess_rad = std::nullopt);

}  // namespace fowt::aero
