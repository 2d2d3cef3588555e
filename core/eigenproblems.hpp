#pragma once
/// \file Dense eigenproblems, compiled once in fowt_core. Each file that instantiates one of
/// Eigen's eigensolvers pays 15-50 s of compile time (Release / sanitizers), so every user of one
/// calls these instead.
#include <Eigen/Core>

#include "core/types.hpp"

namespace fowt {

/// A v = lambda v for a real square A (Eigen::EigenSolver: Hessenberg, real Schur).
struct EigenDecomposition {
  Eigen::VectorXcd values;   ///< in the solver's order (not sorted)
  Eigen::MatrixXcd vectors;  ///< column i belongs to values(i); empty when not asked for
};
EigenDecomposition eigen_decompose(const MatX& A, bool compute_vectors = true);

/// A v = lambda B v with A symmetric and B symmetric positive definite
/// (Eigen::GeneralizedSelfAdjointEigenSolver, Cholesky of B): eigenvalues ascending, vectors
/// normalised so that V^T B V = I. `ok` is false when the solver fails (B not positive definite).
struct SymmetricEigenDecomposition {
  VecX values;
  MatX vectors;  ///< empty when not asked for
  bool ok = false;
};
SymmetricEigenDecomposition generalized_symmetric_eigen(const MatX& A, const MatX& B, bool compute_vectors = true);

}  // namespace fowt
