#pragma once
/// \file Modal analysis of a linear second-order system M x'' + C x' + K x = f, and the damping
/// matrices built from a damping ratio per mode.
#include "core/types.hpp"

namespace fowt::structure {

/// Natural modes, ascending frequency. Shapes are mass-normalised: Phi^T M Phi = 1,
/// Phi^T K Phi = diag(omega^2).
struct ModalResult {
  VecX omega_rads;   ///< circular natural frequencies [rad/s]
  VecX freq_hz;      ///< natural frequencies [Hz]
  MatX shapes;       ///< one column per mode, rows = the DOFs of M and K
  bool operator==(const ModalResult&) const = default;
};

/// Solves K phi = omega^2 M phi (Eigen GeneralizedSelfAdjointEigenSolver, Cholesky of M: M must be
/// symmetric positive definite, K symmetric). Keeps the lowest `n_modes` (all if n_modes <= 0).
/// Throws NumericalError if the solver fails or an eigenvalue is negative beyond round-off (a
/// system past its buckling load: compressive geometric stiffness larger than the elastic one).
ModalResult modal_analysis(const MatX& M, const MatX& K, int n_modes = 0);

/// Modal damping matrix with ratio zeta_i on each retained mode i (columns of `shapes`, which must
/// be mass-normalised):  C = M Phi diag(2 zeta_i omega_i) Phi^T M.
/// Then Phi^T C Phi = diag(2 zeta_i omega_i) exactly for the retained modes, and modes not retained
/// get no damping. zeta.size() must equal shapes.cols().
MatX modal_damping_matrix(const MatX& M, const MatX& shapes, const VecX& omega_rads, const VecX& zeta);

/// Rayleigh damping C = a0 M + a1 K with ratio `zeta` at two circular frequencies w1 < w2:
/// a0 = 2 zeta w1 w2/(w1 + w2), a1 = 2 zeta/(w1 + w2). Between w1 and w2 the ratio is below zeta,
/// outside it is above (zeta_i = a0/(2 w_i) + a1 w_i/2).
struct RayleighCoefficients {
  double a0_per_s = 0.0;  ///< mass-proportional [1/s]
  double a1_s = 0.0;      ///< stiffness-proportional [s]
  bool operator==(const RayleighCoefficients&) const = default;
};
RayleighCoefficients rayleigh_from_two_modes(double w1_rads, double w2_rads, double zeta);

}  // namespace fowt::structure
