#pragma once
/// \file IEC 61400-1 ed. 3 exponential coherence of u (annex B, eq. B.16; TurbSim's SCMod1 "IEC")
/// and the per-frequency Cholesky factor of the coherence matrix of a set of points (Veers 1988).
#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace fowt::aero {

/// Coh(r, f) = exp(-a sqrt((f r / V_hub)^2 + (0.12 r / L_c)^2)), IEC's a = 12, L_c = 8.1 Lambda_1.
/// The same exp(-alpha r) with alpha = iec_coherence_decay(f, ...).
double iec_coherence(double f_hz, double r_m, double v_hub_ms, double coherence_scale_m, double a = 12.0);
/// alpha(f) = a sqrt((f / V_hub)^2 + (0.12 / L_c)^2) [1/m].
double iec_coherence_decay(double f_hz, double v_hub_ms, double coherence_scale_m, double a = 12.0);

/// Points grouped into levels of equal height, the levels in ascending height, the points of a
/// level contiguous: level i holds points [level_start[i], level_start[i+1]).
struct CoherencePoints {
  std::vector<double> y_m, z_m;
  std::vector<int> level_start;  ///< n_levels + 1 entries, the last = the number of points
  int size() const { return static_cast<int>(y_m.size()); }
};

/// The lower Cholesky factor L (L L^T = C) of the coherence matrix C_jl = exp(-alpha r_jl) of the
/// points, per frequency (alpha changes with f). Pairs whose coherence is below `cutoff` because
/// their heights differ by more than r_c = ln(1/cutoff) / alpha are set to zero: C is then
/// block-banded in the levels (an envelope matrix), its factor has the same envelope and costs
/// n w^2 instead of n^3 / 3 (w: points within r_c in height). Every realised coherence differs from
/// the exact one by less than `cutoff`. Where even the nearest two points are below the cutoff, C
/// is the identity (the factor is skipped).
class CoherenceFactor {
 public:
  explicit CoherenceFactor(const CoherencePoints& points);
  /// Factors C(alpha). Throws NumericalError if C is not numerically positive definite.
  void factor(double alpha_per_m, double cutoff);
  bool identity() const { return identity_; }
  /// y = L x for x, y of size(): re and im parts (n x 2). Only the envelope is read.
  void apply(const Eigen::MatrixX2d& x, Eigen::MatrixX2d& y) const;
  /// The factor as a dense lower-triangular matrix (zero outside the envelope): for tests.
  Eigen::MatrixXd dense_factor() const;

 private:
  CoherencePoints pts_;
  Eigen::MatrixXd dist_;   ///< r_jl [m]
  Eigen::MatrixXd L_;      ///< the factor; valid inside the envelope of the last factor()
  std::vector<int> first_; ///< per level: first column of the envelope
  double d_min_ = 0.0;     ///< smallest distance between two points [m]
  bool identity_ = true;
};

}  // namespace fowt::aero
