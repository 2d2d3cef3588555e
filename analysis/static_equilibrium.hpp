#pragma once
/// \file The static equilibrium of the platform and the tower under gravity, buoyancy, mooring and
/// the steady rotor loads (the rotor spinning at its start speed) and the mean current drag, without waves: Newton iterations
/// K dq = F(q, v_rotor) on the free platform DOFs and the tower modes, K the system's own tangent
/// (hydrostatics, mooring, gravity, tower), with step halving when the residual grows. The rotor's
/// azimuth is held; the thrust is azimuth-averaged over a blade passage implicitly by evaluating at
/// a few azimuths. Converged when the largest residual is below 1 N (moments: 100 N m), or when the
/// Newton step is below 1 mm, 1e-4 rad and 0.1 mm of tower modal amplitude (an operating rotor's
/// loads carry a small iteration noise no position cancels).
/// With mean environmental loads (rotor, windage, current) it continues in the load: the
/// equilibrium without them first, then the loads added in increments of at most 3 deg of platform
/// rotation each, so that the loaded equilibrium is the one reached from the unloaded pose
/// (docs/coupling.md).
#include "analysis/coupling_types.hpp"
#include "coupling/floating_platform.hpp"

namespace fowt::analysis {

struct EquilibriumResult {
  VecX q;                  ///< equilibrium position vector (rotor azimuth as given)
  int iterations = 0;      ///< Newton iterations, all solves of the continuation
  double residual = 0.0;   ///< largest |F| over the free DOFs at the end, scaled (N, N m)
};

/// Starts from q0 with velocities v0 (only the rotor speed may be non-zero). Throws NumericalError
/// if the unloaded solve does not converge in `max_iterations`, or if the full loads have no
/// equilibrium on the branch from the unloaded one (the message says how much of them the last
/// equilibrium carries). The increments take at most 8 iterations, the full load at most 25.
EquilibriumResult static_equilibrium(FloatingPlatform& p, const VecX& q0, const VecX& v0, int max_iterations = 50);

}  // namespace fowt::analysis
