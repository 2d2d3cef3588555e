#pragma once
/// \file A straight 3D beam finite element: 2 nodes, 12 DOFs, Euler-Bernoulli bending.
///
/// Why Euler-Bernoulli: the beams this is written for are slender. For the NREL 5 MW tower
/// (87.6 m tall, 6 m diameter at the base) the slenderness L/r is about 40 and the shear
/// correction of the 1st and 2nd bending frequencies is of order (r/L)^2 (1+E/(kG)) n^2, i.e.
/// 0.1 % and 1 %; ElastoDyn, BModes' tower options and the published NREL 5 MW tower frequencies
/// are Euler-Bernoulli too. Rotary inertia of the cross-section is left out of the bending mass for
/// the same reason (the section's polar mass inertia is kept, for torsion).
///
/// Element frame: local z along the element axis (node 1 -> node 2), local x and y the principal
/// bending axes. Per node the DOFs are ordered [ux uy uz rx ry rz] (translations [m], small
/// rotations [rad], rotation vector components). A deflection along x has slope dux/dz = +ry and
/// one along y has duy/dz = -rx (right-handed). Element DOFs: node 1's six, then node 2's six.
///
/// Matrices (constant section over the element, cubic Hermite bending, linear axial/torsion):
///   bending, per plane, DOFs (w1, w1', w2, w2'):
///     K  = EI/L^3 [12 6L -12 6L; 6L 4L^2 -6L 2L^2; -12 -6L 12 -6L; 6L 2L^2 -6L 4L^2]
///     M  = m L/420 [156 22L 54 -13L; 22L 4L^2 13L -3L^2; 54 13L 156 -22L; -13L -3L^2 -22L 4L^2]
///     Kg = N/(30L) [36 3L -36 3L; 3L 4L^2 -3L -L^2; -36 -3L 36 -3L; 3L -L^2 -3L 4L^2]
///   axial K = EA/L [1 -1; -1 1], M = m L/6 [2 1; 1 2]; torsion K = GJ/L [..], M = j L/6 [2 1; 1 2]
/// (Przemieniecki, Theory of Matrix Structural Analysis, 1968, ch. 5 and 11; Cook et al.,
/// Concepts and Applications of FEA, 4th ed., §16.3 and §18.4). N is the axial force, positive
/// in tension: compression (N < 0) softens bending, the P-Delta effect.
#include <Eigen/Core>

#include "core/types.hpp"

namespace fowt::structure {

using Mat12 = Eigen::Matrix<double, 12, 12>;

/// Section properties of one element (constant along it). SI units.
struct BeamSection {
  double mass_per_length_kgm = 0.0;   ///< m [kg/m]
  double ei_x_Nm2 = 0.0;              ///< bending stiffness for deflection along local x (E I_yy) [N m^2]
  double ei_y_Nm2 = 0.0;              ///< bending stiffness for deflection along local y (E I_xx) [N m^2]
  double gj_Nm2 = 0.0;                ///< torsional stiffness G J [N m^2]
  double ea_N = 0.0;                  ///< axial stiffness E A [N]
  double polar_inertia_per_length_kgm = 0.0;  ///< j = rho J, mass moment of inertia about the axis per length [kg m]
  bool operator==(const BeamSection&) const = default;
};

/// One straight beam element of length `length_m` in its local frame (see the file comment).
struct BeamElement {
  double length_m = 0.0;
  BeamSection section;

  /// Elastic stiffness [N/m, N, N m/rad], 12x12, local frame.
  Mat12 stiffness() const;
  /// Consistent mass [kg, kg m, kg m^2], 12x12, local frame.
  Mat12 mass() const;
  /// Geometric (stress) stiffness of a constant axial force `axial_force_N` (tension > 0), 12x12,
  /// local frame. Only the two bending planes; linear in the force.
  Mat12 geometric_stiffness(double axial_force_N) const;
  bool operator==(const BeamElement&) const = default;
};

/// 12x12 rotation of element matrices from the local frame to a frame where the element's local
/// axes are the columns of `R_local_to_frame`: A_frame = T A_local T^T, T = blockdiag(R, R, R, R).
Mat12 element_rotation(const Mat3& R_local_to_frame);

}  // namespace fowt::structure
