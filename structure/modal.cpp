#include "structure/modal.hpp"

#include <cmath>
#include <string>

#include "core/eigenproblems.hpp"
#include "core/error.hpp"

namespace fowt::structure {

ModalResult modal_analysis(const MatX& M, const MatX& K, int n_modes) {
  if (M.rows() != M.cols() || K.rows() != K.cols() || M.rows() != K.rows())
    throw Error("modal_analysis: M is " + std::to_string(M.rows()) + "x" + std::to_string(M.cols()) +
                " but K is " + std::to_string(K.rows()) + "x" + std::to_string(K.cols()));
  const MatX Ks = 0.5 * (K + K.transpose());
  const MatX Ms = 0.5 * (M + M.transpose());
  const SymmetricEigenDecomposition es = generalized_symmetric_eigen(Ks, Ms);
  if (!es.ok)
    throw NumericalError("modal_analysis: the generalized eigensolver failed (is M positive definite?)");
  const long n = (n_modes <= 0 || n_modes > Ks.rows()) ? Ks.rows() : n_modes;
  ModalResult r;
  r.omega_rads.resize(n);
  r.freq_hz.resize(n);
  r.shapes = es.vectors.leftCols(n);  // normalised so that Phi^T M Phi = I
  const double scale = std::max(1.0, std::abs(es.values.maxCoeff()));
  for (long i = 0; i < n; ++i) {
    const double lam = es.values(i);
    if (lam < -1e-10 * scale)
      throw NumericalError("modal_analysis: mode " + std::to_string(i + 1) + " has omega^2 = " + std::to_string(lam) +
                           " < 0: the structure is unstable (compression beyond its buckling load?)");
    r.omega_rads(i) = std::sqrt(std::max(lam, 0.0));
    r.freq_hz(i) = r.omega_rads(i) / (2.0 * kPi);
  }
  return r;
}

MatX modal_damping_matrix(const MatX& M, const MatX& shapes, const VecX& omega_rads, const VecX& zeta) {
  if (zeta.size() != shapes.cols() || omega_rads.size() < shapes.cols())
    throw Error("modal_damping_matrix: " + std::to_string(shapes.cols()) + " modes but " +
                std::to_string(zeta.size()) + " damping ratios and " + std::to_string(omega_rads.size()) +
                " frequencies");
  const MatX MPhi = M * shapes;
  const VecX c = 2.0 * zeta.cwiseProduct(omega_rads.head(shapes.cols()));
  return MPhi * c.asDiagonal() * MPhi.transpose();
}

RayleighCoefficients rayleigh_from_two_modes(double w1, double w2, double zeta) {
  RayleighCoefficients r;
  r.a0_per_s = 2.0 * zeta * w1 * w2 / (w1 + w2);
  r.a1_s = 2.0 * zeta / (w1 + w2);
  return r;
}

}  // namespace fowt::structure
