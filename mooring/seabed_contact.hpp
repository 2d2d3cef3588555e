#pragma once
/// \file Seabed contact of one lumped-mass line node (MoorDyn's seabed model, Hall & Goupee 2015,
/// Ocean Eng. 104:590-603, section 2): a vertical linear spring-damper acting on the penetration
/// below the flat seabed z = -depth, per unit contact area A = d l (d the line diameter, l the
/// node's share of unstretched length), and Coulomb friction on the horizontal node velocity,
/// regularised below a small speed so that it is continuous (it then acts as a viscous damper and
/// holds no static force: a line at rest on the seabed settles to its frictionless equilibrium).
///
///   normal (up)   F_z = A (kbot p - cbot v_z),   p = -depth - z > 0   (no force for p <= 0)
///   friction      F_h = -mu N v_h / max(|v_h|, v_s),   N = max(F_z, 0),  v_h horizontal velocity
///
/// The line integrator treats the normal spring-damper implicitly (unconditionally stable) and the
/// friction explicitly with its equivalent damping mu N / max(|v_h|, v_s) capped at
/// kFrictionDampingCap m / dt (see lumped_mass_line.hpp).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/types.hpp"

namespace fowt::mooring {

/// Seabed properties (MoorDyn's kbot, cbot; their defaults are MoorDyn's and the OC4 deck's).
struct SeabedContactParams {
  double stiffness_Pam = 3.0e6;        ///< kbot: vertical stiffness per contact area [Pa/m], >= 0
  double damping_Pasm = 3.0e5;         ///< cbot: vertical damping per contact area [Pa s/m], >= 0
  double friction_velocity_ms = 0.05;  ///< v_s: friction regularisation speed [m/s], > 0

  /// Throws InputError naming `where` (e.g. "mooring.lumped_mass.seabed") on a bad value.
  void validate(const std::string& where) const;
  bool operator==(const SeabedContactParams&) const = default;
};

/// Largest equivalent friction damping used per sub-step, as a fraction of m / dt [-]: the
/// explicit friction update then never reverses the node's horizontal velocity.
inline constexpr double kFrictionDampingCap = 0.5;

/// Vertical contact force [N] (up) on a node with penetration `penetration_m` (> 0 in contact),
/// vertical velocity `vz_ms`, contact stiffness `k_Nm` = kbot A [N/m] and damping `c_Nsm` = cbot A.
inline double seabed_normal_force(double penetration_m, double vz_ms, double k_Nm, double c_Nsm) {
  return penetration_m > 0.0 ? k_Nm * penetration_m - c_Nsm * vz_ms : 0.0;
}

/// Equivalent damping coefficient [N s/m] of the regularised Coulomb friction, F_h = -c v_h:
/// c = mu N / max(|v_h|, v_s), capped at `cap_Nsm`.
inline double seabed_friction_damping(double speed_ms, double mu, double normal_N, double v_s_ms,
                                      double cap_Nsm) {
  if (!(mu > 0.0 && normal_N > 0.0)) return 0.0;
  return std::min(mu * normal_N / std::max(speed_ms, v_s_ms), cap_Nsm);
}

}  // namespace fowt::mooring
