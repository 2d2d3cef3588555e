/// \file The one instantiation of Eigen's eigensolvers (core/eigenproblems.hpp).
#include "core/eigenproblems.hpp"

#include <Eigen/Eigenvalues>

namespace fowt {

EigenDecomposition eigen_decompose(const MatX& A, bool compute_vectors) {
  const Eigen::EigenSolver<MatX> es(A, compute_vectors);
  EigenDecomposition d;
  d.values = es.eigenvalues();
  if (compute_vectors) d.vectors = es.eigenvectors();
  return d;
}

SymmetricEigenDecomposition generalized_symmetric_eigen(const MatX& A, const MatX& B, bool compute_vectors) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(
      A, B, (compute_vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly) | Eigen::Ax_lBx);
  SymmetricEigenDecomposition d;
  d.ok = es.info() == Eigen::Success;
  if (!d.ok) return d;
  d.values = es.eigenvalues();
  if (compute_vectors) d.vectors = es.eigenvectors();
  return d;
}

}  // namespace fowt
