#include "structure/blade_modal.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "structure/modal.hpp"

namespace fowt::structure {

namespace {

/// Linear interpolation of (x, y) at xi, x increasing, xi within [x.front(), x.back()].
double interp(const std::vector<double>& x, const std::vector<double>& y, double xi) {
  const auto it = std::upper_bound(x.begin(), x.end(), xi);
  if (it == x.begin()) return y.front();
  if (it == x.end()) return y.back();
  const std::size_t k = static_cast<std::size_t>(it - x.begin());
  const double t = (xi - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

void validate(const BladeModalInput& in) {
  ErrorList errs;
  const std::string at = (in.source.empty() ? std::string("blade") : in.source) + ": ";
  const std::size_t n = in.span_fraction.size();
  if (n < 2) errs.add(at + "the blade needs at least 2 stations, got " + std::to_string(n));
  if (in.twist_deg.size() != n || in.mass_per_length_kgm.size() != n || in.flap_stiffness_Nm2.size() != n ||
      in.edge_stiffness_Nm2.size() != n)
    errs.add(at + "the station columns (BlFract, StrcTwst, BMassDen, FlpStff, EdgStff) differ in length");
  errs.throw_if_any();
  if (in.span_fraction.front() != 0.0 || in.span_fraction.back() != 1.0)
    errs.add(at + "BlFract must run from 0 to 1");
  for (std::size_t k = 0; k < n; ++k) {
    const std::string st = "station " + std::to_string(k + 1) + ": ";
    if (k > 0 && !(in.span_fraction[k] > in.span_fraction[k - 1])) errs.add(at + st + "BlFract does not increase");
    if (!(in.mass_per_length_kgm[k] > 0.0)) errs.add(at + st + "the mass per length must be > 0");
    if (!(in.flap_stiffness_Nm2[k] > 0.0)) errs.add(at + st + "FlpStff (x AdjFlSt) must be > 0");
    if (!(in.edge_stiffness_Nm2[k] > 0.0)) errs.add(at + st + "EdgStff (x AdjEdSt) must be > 0");
    if (!std::isfinite(in.twist_deg[k])) errs.add(at + st + "StrcTwst must be a finite number");
  }
  const char* names[3] = {"BldFl1Sh", "BldFl2Sh", "BldEdgSh"};
  const std::array<double, 5>* shapes[3] = {&in.flap1_shape, &in.flap2_shape, &in.edge1_shape};
  for (int i = 0; i < 3; ++i) {
    double sum = 0.0;
    for (double c : *shapes[i]) sum += c;
    // ElastoDyn's own check: a mode shape is normalised to a unit tip deflection.
    if (!(std::abs(sum - 1.0) <= 1e-3))
      errs.add(at + names[i] + "(2..6) sum to " + std::to_string(sum) +
               ", expected 1 within 0.001 (the shape's tip deflection, as ElastoDyn requires)");
  }
  for (int i = 0; i < 3; ++i)
    if (!(in.damping_ratio[static_cast<std::size_t>(i)] >= 0.0))
      errs.add(at + "the structural damping ratios must be >= 0");
  for (double t : in.flap_stiffness_tuner)
    if (!(t > 0.0)) errs.add(at + "FlStTunr must be > 0");
  if (!(in.hub_radius_m >= 0.0)) errs.add(at + "the hub radius must be >= 0");
  if (!(in.tip_radius_m > in.hub_radius_m))
    errs.add(at + "the tip radius (" + std::to_string(in.tip_radius_m) + " m) must be above the hub radius (" +
             std::to_string(in.hub_radius_m) + " m)");
  if (in.n_nodes < 2 || in.n_nodes > 10000)
    errs.add(at + "the number of blade nodes must be in 2 .. 10000, got " + std::to_string(in.n_nodes));
  if (!(in.tip_mass_kg >= 0.0)) errs.add(at + "the tip mass must be >= 0");
  errs.throw_if_any();
}

}  // namespace

double mode_shape(const std::array<double, 5>& c, double x, double length_m, int derivative) {
  double s = 0.0;
  for (int i = 0; i < 5; ++i) {
    const int p = i + 2;
    const double a = c[static_cast<std::size_t>(i)];
    if (derivative == 0) s += a * std::pow(x, p);
    else if (derivative == 1) s += p * a * std::pow(x, p - 1) / length_m;
    else s += p * (p - 1) * a * std::pow(x, p - 2) / (length_m * length_m);
  }
  return s;
}

BladeModalModel BladeModalModel::create(const BladeModalInput& in) {
  validate(in);
  BladeModalModel b;
  const int n = in.n_nodes;
  const std::size_t nn = static_cast<std::size_t>(n);
  b.L_ = in.tip_radius_m - in.hub_radius_m;
  b.tip_mass_ = in.tip_mass_kg;
  b.hub_radius_ = in.hub_radius_m;
  const double dr = b.L_ / n;
  const std::array<double, 5>* shapes[3] = {&in.flap1_shape, &in.flap2_shape, &in.edge1_shape};

  b.r_.resize(nn);
  b.m_.resize(nn);
  std::vector<double> eif(nn), eie(nn), th(nn);
  for (std::size_t j = 0; j < nn; ++j) {
    b.r_[j] = (static_cast<double>(j) + 0.5) * dr;
    const double x = b.r_[j] / b.L_;
    b.m_[j] = interp(in.span_fraction, in.mass_per_length_kgm, x) * dr;
    eif[j] = interp(in.span_fraction, in.flap_stiffness_Nm2, x);
    eie[j] = interp(in.span_fraction, in.edge_stiffness_Nm2, x);
    th[j] = interp(in.span_fraction, in.twist_deg, x) * kDegToRad;
  }

  // Mass and first mass moment above each node (half elements, as ElastoDyn's FMomAbvNd).
  b.mom_above_.assign(nn, 0.0);
  b.mass_above_.assign(nn, 0.0);
  for (int j = n - 1; j >= 0; --j) {
    const std::size_t J = static_cast<std::size_t>(j);
    b.mom_above_[J] = 0.5 * b.m_[J] * (in.hub_radius_m + b.r_[J] + 0.5 * dr);
    b.mass_above_[J] = 0.5 * b.m_[J];
    if (j == n - 1) {
      b.mom_above_[J] += in.tip_mass_kg * in.tip_radius_m;
      b.mass_above_[J] += in.tip_mass_kg;
    } else {
      b.mom_above_[J] += b.mom_above_[J + 1] + 0.5 * b.m_[J + 1] * (in.hub_radius_m + b.r_[J + 1] - 0.5 * dr);
      b.mass_above_[J] += b.mass_above_[J + 1] + 0.5 * b.m_[J + 1];
    }
  }
  b.mass_kg_ = in.tip_mass_kg;
  for (double mj : b.m_) b.mass_kg_ += mj;

  // Principal-axes curvatures; the twisted shapes by ElastoDyn's half-element integration from the
  // root (slope and value at node j from node j-1's, tip from the last node's).
  std::array<std::vector<double>, 3> d2;
  for (int i = 0; i < 3; ++i) {
    auto& X = b.X_[static_cast<std::size_t>(i)];
    auto& Y = b.Y_[static_cast<std::size_t>(i)];
    auto& dX = b.dX_[static_cast<std::size_t>(i)];
    auto& dY = b.dY_[static_cast<std::size_t>(i)];
    X.assign(nn + 1, 0.0);
    Y.assign(nn + 1, 0.0);
    dX.assign(nn + 1, 0.0);
    dY.assign(nn + 1, 0.0);
    d2[static_cast<std::size_t>(i)].resize(nn);
    double ax_prev = 0.0, ay_prev = 0.0;
    for (std::size_t j = 0; j < nn; ++j) {
      const double k2 = mode_shape(*shapes[i], b.r_[j] / b.L_, b.L_, 2);
      d2[static_cast<std::size_t>(i)][j] = k2;
      const double ax = i < 2 ? k2 * std::cos(th[j]) : k2 * std::sin(th[j]);
      const double ay = i < 2 ? -k2 * std::sin(th[j]) : k2 * std::cos(th[j]);
      dX[j] = 0.5 * dr * ax + (j > 0 ? dX[j - 1] + 0.5 * dr * ax_prev : 0.0);
      dY[j] = 0.5 * dr * ay + (j > 0 ? dY[j - 1] + 0.5 * dr * ay_prev : 0.0);
      X[j] = 0.5 * dr * dX[j] + (j > 0 ? X[j - 1] + 0.5 * dr * dX[j - 1] : 0.0);
      Y[j] = 0.5 * dr * dY[j] + (j > 0 ? Y[j - 1] + 0.5 * dr * dY[j - 1] : 0.0);
      ax_prev = ax;
      ay_prev = ay;
    }
    dX[nn] = dX[nn - 1] + 0.5 * dr * ax_prev;
    dY[nn] = dY[nn - 1] + 0.5 * dr * ay_prev;
    X[nn] = X[nn - 1] + 0.5 * dr * dX[nn - 1];
    Y[nn] = Y[nn - 1] + 0.5 * dr * dY[nn - 1];
  }

  // Generalised mass (twisted shapes), elastic stiffness (principal axes), centrifugal stiffness.
  std::array<double, 3> kdiag{};
  for (int i = 0; i < 3; ++i) {
    const std::size_t I = static_cast<std::size_t>(i);
    for (int k = 0; k < 3; ++k) {
      const std::size_t Kk = static_cast<std::size_t>(k);
      double m = in.tip_mass_kg * (b.X_[I][nn] * b.X_[Kk][nn] + b.Y_[I][nn] * b.Y_[Kk][nn]), kc = 0.0;
      for (std::size_t j = 0; j < nn; ++j) {
        m += b.m_[j] * (b.X_[I][j] * b.X_[Kk][j] + b.Y_[I][j] * b.Y_[Kk][j]);
        kc += b.mom_above_[j] * dr * (b.dX_[I][j] * b.dX_[Kk][j] + b.dY_[I][j] * b.dY_[Kk][j]);
      }
      b.M_(i, k) = m;
      b.Kc_(i, k) = kc;
    }
    double mu = 0.0, kcu = 0.0;
    for (std::size_t j = 0; j < nn; ++j) {
      const double x = b.r_[j] / b.L_;
      mu += b.m_[j] * std::pow(mode_shape(*shapes[i], x, b.L_, 0), 2);
      kcu += b.mom_above_[j] * dr * std::pow(mode_shape(*shapes[i], x, b.L_, 1), 2);
    }
    b.m_untw_[I] = mu;  // without the tip mass
    b.kc_untw_[I] = kcu;
  }
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      double s = 0.0;
      for (std::size_t j = 0; j < nn; ++j) s += eif[j] * dr * d2[static_cast<std::size_t>(i)][j] * d2[static_cast<std::size_t>(k)][j];
      b.K_(i, k) = std::sqrt(in.flap_stiffness_tuner[static_cast<std::size_t>(i)] *
                             in.flap_stiffness_tuner[static_cast<std::size_t>(k)]) * s;
    }
  for (std::size_t j = 0; j < nn; ++j) b.K_(2, 2) += eie[j] * dr * d2[2][j] * d2[2][j];
  for (int i = 0; i < 3; ++i) kdiag[static_cast<std::size_t>(i)] = b.K_(i, i);

  // ElastoDyn's damping: each column scaled by zeta / (pi f) of its own mode, f without the tip
  // mass and the rotation.
  for (int k = 0; k < 3; ++k) {
    const double f = std::sqrt(kdiag[static_cast<std::size_t>(k)] / b.m_untw_[static_cast<std::size_t>(k)]) / (2.0 * kPi);
    for (int i = 0; i < 3; ++i) {
      if ((i == 2) != (k == 2)) continue;  // no flap-edge structural damping
      b.C_(i, k) = in.damping_ratio[static_cast<std::size_t>(k)] * b.K_(i, k) / (kPi * f);
    }
  }
  return b;
}

Mat3 BladeModalModel::spin_softening(double pitch_rad) const {
  const double s = std::sin(pitch_rad), c = std::cos(pitch_rad);
  Mat3 S = Mat3::Zero();
  const std::size_t nn = r_.size();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::size_t I = static_cast<std::size_t>(i), Kk = static_cast<std::size_t>(k);
      auto e = [&](std::size_t d, std::size_t j) { return -s * X_[d][j] + c * Y_[d][j]; };
      double v = tip_mass_ * e(I, nn) * e(Kk, nn);
      for (std::size_t j = 0; j < nn; ++j) v += m_[j] * e(I, j) * e(Kk, j);
      S(i, k) = v;
    }
  return S;
}

Mat3 BladeModalModel::stiffness_at(double omega_rads, double pitch_rad) const {
  return K_ + omega_rads * omega_rads * (Kc_ - spin_softening(pitch_rad));
}

std::array<BladeMode, 3> BladeModalModel::modes_at(double omega_rads, double pitch_rad) const {
  ModalResult r;
  try {
    r = modal_analysis(M_, stiffness_at(omega_rads, pitch_rad), 3);
  } catch (const NumericalError& e) {
    throw NumericalError("blade modes at " + std::to_string(omega_rads / kRpmToRads) + " rpm: " + e.what());
  }
  static const char* names[3] = {"flap1", "flap2", "edge1"};
  std::array<BladeMode, 3> out;
  for (int m = 0; m < 3; ++m) {
    const Vec3 phi = r.shapes.col(m);
    const Vec3 energy = phi.cwiseProduct(M_ * phi);
    int dom = 0;
    energy.maxCoeff(&dom);
    BladeMode& o = out[static_cast<std::size_t>(m)];
    o.name = names[dom];
    o.freq_hz = r.freq_hz(m);
    o.damping_ratio = r.omega_rads(m) > 0.0 ? phi.dot(C_ * phi) / (2.0 * r.omega_rads(m)) : 0.0;
    int big = 0;
    phi.cwiseAbs().maxCoeff(&big);
    o.shape = phi / phi(big);
  }
  return out;
}

ElastoDynBladeFrequencies BladeModalModel::elastodyn_frequencies(double omega_rads) const {
  ElastoDynBladeFrequencies f;
  for (std::size_t i = 0; i < 3; ++i) {
    const double k = K_(static_cast<int>(i), static_cast<int>(i));
    f.no_tip_mass[i] = std::sqrt(k / m_untw_[i]) / (2.0 * kPi);
    f.with_tip_mass[i] = std::sqrt(k / (m_untw_[i] + tip_mass_)) / (2.0 * kPi);
    f.rotating[i] = std::sqrt((k + omega_rads * omega_rads * kc_untw_[i]) / (m_untw_[i] + tip_mass_)) / (2.0 * kPi);
  }
  return f;
}

Mat3 BladeModalModel::axial_stiffness(double accel_axial_mps2) const {
  Mat3 K = Mat3::Zero();
  const double dr = L_ / static_cast<double>(r_.size());
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::size_t I = static_cast<std::size_t>(i), Kk = static_cast<std::size_t>(k);
      double v = 0.0;
      for (std::size_t j = 0; j < r_.size(); ++j)
        v += mass_above_[j] * dr * (dX_[I][j] * dX_[Kk][j] + dY_[I][j] * dY_[Kk][j]);
      K(i, k) = accel_axial_mps2 * v;
    }
  return K;
}

Vec3 BladeModalModel::gravity_force(double accel_x_mps2, double accel_y_mps2) const {
  Vec3 q = Vec3::Zero();
  const std::size_t nn = r_.size();
  for (int i = 0; i < 3; ++i) {
    const std::size_t I = static_cast<std::size_t>(i);
    double v = tip_mass_ * (accel_x_mps2 * X_[I][nn] + accel_y_mps2 * Y_[I][nn]);
    for (std::size_t j = 0; j < nn; ++j) v += m_[j] * (accel_x_mps2 * X_[I][j] + accel_y_mps2 * Y_[I][j]);
    q(i) = v;
  }
  return q;
}

std::array<double, 2> BladeModalModel::tip_deflection(const Vec3& q) const {
  const std::size_t nn = r_.size();
  std::array<double, 2> d{0.0, 0.0};
  for (std::size_t i = 0; i < 3; ++i) {
    d[0] += q(static_cast<int>(i)) * X_[i][nn];
    d[1] += q(static_cast<int>(i)) * Y_[i][nn];
  }
  return d;
}

}  // namespace fowt::structure
