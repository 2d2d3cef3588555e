/// \file IEC coherence and its per-frequency block-envelope Cholesky factor.
#include "aero/turbulence_coherence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace fowt::aero {

double iec_coherence_decay(double f_hz, double v_hub_ms, double coherence_scale_m, double a) {
  const double p = f_hz / v_hub_ms, q = 0.12 / coherence_scale_m;
  return a * std::sqrt(p * p + q * q);
}

double iec_coherence(double f_hz, double r_m, double v_hub_ms, double coherence_scale_m, double a) {
  return std::exp(-iec_coherence_decay(f_hz, v_hub_ms, coherence_scale_m, a) * r_m);
}

CoherenceFactor::CoherenceFactor(const CoherencePoints& points) : pts_(points) {
  const int n = pts_.size();
  dist_.resize(n, n);
  d_min_ = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double dy = pts_.y_m[i] - pts_.y_m[j], dz = pts_.z_m[i] - pts_.z_m[j];
      dist_(i, j) = std::sqrt(dy * dy + dz * dz);
      if (i != j) d_min_ = std::min(d_min_, dist_(i, j));
    }
  L_.setZero(n, n);
  first_.assign(pts_.level_start.size() - 1, 0);
}

void CoherenceFactor::factor(double alpha, double cutoff) {
  const double r_c = std::log(1.0 / cutoff) / alpha;
  identity_ = !(d_min_ < r_c);
  if (identity_) return;
  const int nl = static_cast<int>(first_.size());
  int fl = 0;  // first level within r_c of the current one (monotone: levels ascend)
  for (int l = 0; l < nl; ++l) {
    const int s = pts_.level_start[l], b = pts_.level_start[l + 1] - s;
    while (pts_.z_m[s] - pts_.z_m[pts_.level_start[fl]] > r_c) ++fl;
    const int c0 = pts_.level_start[fl], m = s - c0;
    first_[l] = c0;
    // D = C_ll - X X^T with X = C_l,panel L_panel^-T (the rows of L before c0 are zero here).
    Eigen::MatrixXd D = (-alpha * dist_.block(s, s, b, b).array()).exp().matrix();
    if (m > 0) {
      Eigen::MatrixXd Xt = (-alpha * dist_.block(c0, s, m, b).array()).exp().matrix();  // C_panel^T
      L_.block(c0, c0, m, m).triangularView<Eigen::Lower>().solveInPlace(Xt);
      L_.block(s, c0, b, m) = Xt.transpose();
      D.selfadjointView<Eigen::Lower>().rankUpdate(Xt.transpose(), -1.0);
    }
    Eigen::LLT<Eigen::MatrixXd> llt(D);
    if (llt.info() != Eigen::Success)
      throw NumericalError("turbulence: the coherence matrix is not positive definite at decay " +
                           std::to_string(alpha) + " 1/m (level " + std::to_string(l) + ")");
    L_.block(s, s, b, b) = llt.matrixL();
  }
}

void CoherenceFactor::apply(const Eigen::MatrixX2d& x, Eigen::MatrixX2d& y) const {
  y.resize(x.rows(), 2);
  if (identity_) {
    y = x;
    return;
  }
  const int nl = static_cast<int>(first_.size());
  for (int l = 0; l < nl; ++l) {
    const int s = pts_.level_start[l], e = pts_.level_start[l + 1], c0 = first_[l];
    y.middleRows(s, e - s).noalias() = L_.block(s, c0, e - s, e - c0) * x.middleRows(c0, e - c0);
  }
}

Eigen::MatrixXd CoherenceFactor::dense_factor() const {
  const int n = pts_.size();
  if (identity_) return Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  const int nl = static_cast<int>(first_.size());
  for (int l = 0; l < nl; ++l) {
    const int s = pts_.level_start[l], e = pts_.level_start[l + 1], c0 = first_[l];
    d.block(s, c0, e - s, e - c0) = L_.block(s, c0, e - s, e - c0);
  }
  return d.triangularView<Eigen::Lower>();
}

}  // namespace fowt::aero
