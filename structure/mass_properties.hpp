#pragma once
/// \file Mass properties of a rigid body, built from rigid masses. They are state, not constants:
/// the coupling may change them during a run (flooding, ballast) and every quantity derived from
/// them (mass matrix, gravity, gyroscopic terms) is recomputed from the current value.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace fowt::structure {

/// One rigid mass fixed to the body (platform steel, ballast, tower, nacelle ...).
struct RigidMass {
  std::string name;
  double mass_kg = 0.0;
  Vec3 cog_m = Vec3::Zero();                 ///< centre of gravity, body frame, from the reference point
  Mat3 inertia_kgm2 = Mat3::Zero();          ///< inertia tensor about its own cog, body axes
  bool operator==(const RigidMass&) const = default;
};

/// Total mass properties: mass, cog (body frame) and inertia about the cog (body axes).
struct MassProperties {
  double mass_kg = 0.0;
  Vec3 cog_m = Vec3::Zero();
  Mat3 inertia_cog_kgm2 = Mat3::Zero();

  /// Parallel-axis combination of rigid masses (Steiner): I_c = sum I_i + m_i (|d|^2 1 - d d^T).
  static MassProperties combine(const std::vector<RigidMass>& parts);

  /// Inertia about the reference point, body axes.
  Mat3 inertia_ref_kgm2() const;

  /// 6x6 mass matrix about the reference point in the global frame, for orientation R:
  /// [[m 1, -m [c]x], [m [c]x, R I_ref R^T]] with c = R cog (acceleration of the reference point
  /// and angular acceleration as unknowns).
  Mat6 mass_matrix(const Mat3& R) const;
  bool operator==(const MassProperties&) const = default;
};

}  // namespace fowt::structure
