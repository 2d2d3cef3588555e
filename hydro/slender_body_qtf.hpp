#pragma once
/// \file Slender-body (strip-theory) mean second-order wave loads on a hull of members, for hulls
/// without panel-code data: the mean-drift coefficients T(w) = mean load / a^2 of a regular wave of
/// amplitude a, in the structure the WAMIT reader fills (hydro/wave_drift.hpp: F = Re sum A_i A_j*
/// F_ij, so a regular wave gives a^2 T), for hydro::WaveDrift's Newman approximation.
///
/// The loads are the time-averages of products of first-order quantities (incident Airy wave of
/// unit amplitude and, optionally, the body's first-order motion RAOs): for x = Re(X e^{iwt}),
/// y = Re(Y e^{iwt}), mean(x y) = Re(X conj(Y)) / 2. The terms (docs/second_order.md has the
/// derivations and the checks), with u, a the incident velocity and acceleration on the member
/// axis, G = grad u, p the dynamic pressure, eta the elevation, xi, v, a_b the body's displacement,
/// velocity, acceleration at the point, theta its rotation, Omega = d theta/dt, q the member axis,
/// (.)_n the part normal to q, z_n = z - q_z q, u_r = (u - v)_n, w_r = (u - v).q,
/// P_m = sum_j C_m,j e_j e_j^T (inertia, C_m = Cp + Ca; 2 with MacCamy-Fuchs), P_a = sum_j C_a,j
/// e_j e_j^T (added mass); per unit length on the strips of the wet length below the SWL, point
/// loads at the submerged ends (s = +1 at end a, -1 at end b) and at the SWL crossing:
///  - convective:       rho A P_m (u.grad) u; at the ends the quadratic incident pressure
///                      -rho |u|^2 / 2 on s Cp A q and the end added mass's m_end ((u.grad)u . q) q
///                      [Rainey 1989: the inertia load takes the fluid's total acceleration Du/Dt];
///  - axial_divergence: rho A P_a (q.G.q) u_r   [Rainey 1989, the axial-divergence term];
///  - rainey_rotation:  -2 rho A P_a (Omega x q) w_r, and for sections with unequal Ca in their two
///                      axes rho A [ (V P_a u_r)_n - P_a V u_r ], V = G + [Omega x]   [Rainey 1995,
///                      the body-rotation terms, in the form of RAFT (Carmo et al.)];
///  - end_loads:        s (-rho A/2) (u_r . P_a u_r) q, the cross flow's suction on the end, and
///                      s rho A (P_a u_r) w_r, the added-mass momentum the axial flow carries off the
///                      end (Munk's moment)   [Rainey 1989, the end point loads];
///  - surface_intersection: at an inclined member's SWL crossing (rho A / |q_z|) [ (z . u_r) P_a u_r
///                      - (u_r . P_a u_r) z_n / 2 ]   [Rainey 1989, the free-surface-intersection
///                      load; here derived from the added-mass flow's kinetic energy over the wetted
///                      length (Lagrange), docs/second_order.md; zero on vertical members];
///  - relative_elevation: rho A (P_m a - P_a a_b) times the change of wetted length eta_r / |q_z|,
///                      eta_r = eta - xi_z   [Pinkster 1980 term I in slender form];
///  - waterline_wedge:  the dynamic pressure rho g eta on the wedge between the waterline cut and the
///                      section normal to the axis, rho g eta A z_n / |q_z|: its second-order parts
///                      (turned with the body: -rho g A eta (theta x q) on a vertical member; the
///                      elevation at the displaced crossing)   [the strip form of the pressure on
///                      the instantaneous wetted surface];
///  - motion_gradient:  rho A P_m (xi.grad) a; at the ends s Cp A (xi.grad p) q and m_end
///                      ((xi.grad) a . q) q   [Pinkster 1980 term III];
///  - load_rotation:    the first-order strip and end loads turning with the body (e_j + theta x e_j,
///                      q + theta x q) and their lever arms (theta x r) x F   [Pinkster 1980 term IV
///                      in strip form].
/// MacCamy-Fuchs members (circular) take the complex MacCamy-Fuchs factor on the horizontal incident
/// acceleration wherever the first-order inertia load enters (relative_elevation, motion_gradient,
/// load_rotation), as their first-order load does (hydro/wave_field.hpp); the new second-order terms
/// (convective, axial_divergence) take C_m = 2 without it.
/// Not included: the second-order incident potential (no mean load), second-order diffraction
/// beyond the MacCamy-Fuchs phase (e.g. Kim & Yue 1989's analytical correction), viscous drift,
/// second-order hydrostatics (the nonlinear hydrostatics carry them in the time domain), the
/// centripetal part of the strips' acceleration (its mean with the tangential part is zero).
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "core/rigid_motion.hpp"
#include "core/types.hpp"
#include "hydro/hull_definition.hpp"
#include "hydro/sea_environment.hpp"
#include "hydro/wave_drift.hpp"

namespace fowt::hydro {


/// The slender-body terms (the list above), for selecting and for breakdowns.
enum class SlenderTerm : int {
  convective,
  axial_divergence,
  rainey_rotation,
  end_loads,
  surface_intersection,
  relative_elevation,
  waterline_wedge,
  motion_gradient,
  load_rotation,
};
inline constexpr int kSlenderTermCount = 9;
/// Case-file name of a term (`platform.wave_drift.terms`).
const char* slender_term_name(SlenderTerm t);
/// The term of a name; false if none.
bool slender_term_from_name(const std::string& name, SlenderTerm& t);

/// Which terms to sum (all by default).
struct SlenderTermSet {
  std::array<bool, kSlenderTermCount> on{true, true, true, true, true, true, true, true, true};
  bool has(SlenderTerm t) const { return on[static_cast<std::size_t>(t)]; }
  bool operator==(const SlenderTermSet&) const = default;
};

/// What `platform.wave_drift: {source: slender_body}` asks for (io/ fills it, coupling/ builds the
/// coefficients for the sea's headings).
struct SlenderDriftOptions {
  std::vector<double> omega_rads;  ///< tabulated frequencies, ascending, > 0
  bool body_motion = true;         ///< with the first-order motion RAOs of the linear model; false: fixed body
  SlenderTermSet terms;            ///< when `strip_model_terms` is false
  /// No `terms:` given: only what the time-domain strip model does not already carry (coupling/
  /// slender_drift.hpp), which depends on whether its wave kinematics are cached or exact.
  bool strip_model_terms = true;
  bool operator==(const SlenderDriftOptions&) const = default;
};

/// Mean second-order load of each term [N/m^2, N m/m^2 per unit wave amplitude squared].
using SlenderTermLoads = std::array<Vec6, kSlenderTermCount>;

class SlenderBodyDrift {
 public:
  /// The hull placed at `pose` (its mean position; the members' wet parts below the SWL there).
  /// Loads about pose.position_m, global axes. Throws InputError on an invalid member (as Hull).
  SlenderBodyDrift(const HullDefinition& hull, const SeaEnvironment& env, const RigidMotion& pose = {});

  /// The mean load of each term for a regular wave of unit amplitude, frequency `omega_rads`,
  /// travelling towards `heading_rad`, elevation Re{e^{i w t}} at the global origin. `rao`: the
  /// body's first-order motion of the reference point per unit wave amplitude (surge, sway, heave
  /// [m/m], rotation vector [rad/m], global axes, phase relative to that elevation, as
  /// analysis::FrequencyResponse::response); null = a fixed body.
  SlenderTermLoads mean_load_terms(double omega_rads, double heading_rad, const Vec6c* rao = nullptr) const;

  /// Sum of the selected terms.
  Vec6 mean_load(double omega_rads, double heading_rad, const Vec6c* rao = nullptr, const SlenderTermSet& terms = {}) const;

  /// Coefficients of one heading on `omega_rads` (ascending, > 0); `raos` empty (fixed body) or one
  /// per frequency.
  DriftCoefficients::Heading coefficients(double heading_rad, const std::vector<double>& omega_rads,
                                          const std::vector<Vec6c>& raos = {}, const SlenderTermSet& terms = {}) const;

 private:
  struct Strip {
    Vec3 r = Vec3::Zero();  ///< centre, global
    double length = 0.0;    ///< wet length [m]
    bool operator==(const Strip&) const = default;
  };
  struct End {
    Vec3 r = Vec3::Zero();
    double sign = 1.0;        ///< +1 at end a (q points into the member), -1 at end b
    double fk_area = 0.0;     ///< Cp A [m^2]
    double added_mass = 0.0;  ///< axial end added mass [kg]
    bool operator==(const End&) const = default;
  };
  struct Member {
    Vec3 q = Vec3::UnitZ(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
    double area = 0.0, radius = 0.0;    ///< section area [m^2]; circular radius [m]
    double cm1 = 0.0, cm2 = 0.0;        ///< inertia coefficients (Cp + Ca) per section axis
    double ca1 = 0.0, ca2 = 0.0;        ///< added-mass coefficients per section axis
    bool maccamy_fuchs = false, flooded = false;
    std::vector<Strip> strips;
    std::vector<End> ends;              ///< the submerged ends
    bool pierces = false;               ///< crosses the SWL with |q_z| >= kMinPiercingSlope
    Vec3 waterline = Vec3::Zero();      ///< axis point on the SWL
    bool operator==(const Member&) const = default;
  };

  SeaEnvironment env_;
  Vec3 ref_ = Vec3::Zero();
  std::vector<Member> members_;
};

}  // namespace fowt::hydro
