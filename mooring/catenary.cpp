#include "mooring/catenary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "mooring/catenary_math.hpp"

namespace fowt::mooring {

namespace {

using detail::asinhc;
using detail::finite_positive;

}  // namespace

Catenary::Catenary(std::string name, const CatenaryProperties& props, const CatenaryOptions& options)
    : name_(std::move(name)), p_(props), opt_(options) {
  ErrorList errors;
  const auto bad = [&](const char* key, double v, const char* expected) {
    std::ostringstream os;
    os << name_ << "." << key << ": " << v << "; expected " << expected;
    errors.add(os.str());
  };
  if (!finite_positive(p_.length_m)) bad("unstretched_length_m", p_.length_m, "a finite length > 0 m");
  if (!finite_positive(p_.weight_per_length_Nm))
    bad("wet_weight_per_length", p_.weight_per_length_Nm,
        "an apparent weight in water > 0 N/m (buoyant lines are not supported by the catenary)");
  if (!(p_.ea_N > 0.0)) bad("ea_N", p_.ea_N, "an axial stiffness > 0 N");
  if (!(std::isfinite(p_.seabed_friction) && p_.seabed_friction >= 0.0))
    bad("seabed_friction", p_.seabed_friction, "a finite coefficient >= 0");
  if (!(opt_.tolerance > 0.0) || opt_.max_iterations < 1 || !(opt_.max_strain > 0.0))
    bad("solver options", opt_.tolerance, "tolerance > 0, max_iterations >= 1, max_strain > 0");
  errors.throw_if_any();
}

// Evaluates the catenary equations (see the header) and optionally their Jacobian. Fully
// suspended: detail::suspended_span (cancellation-free forms, catenary_math.hpp).
void Catenary::evaluate(double H, double V, Eigen::Vector2d& lh, Eigen::Matrix2d* jac) const {
  const double L = p_.length_m;
  const double w = p_.weight_per_length_Nm;
  const double inv_ea = 1.0 / p_.ea_N;  // 0 for an inextensible line
  if (!p_.seabed_contact || V >= w * L) {
    Eigen::Matrix2d J;
    detail::suspended_span(H, V, L, w, inv_ea, lh, J);
    if (jac) *jac = J;
    return;
  }
  const double sf = V / H;
  const double qf = std::sqrt(1.0 + sf * sf);
  // Touchdown: L_B = L - V/w grounded.
  const double LB = L - V / w;
  const double qm1 = sf * sf / (qf + 1.0);  // sqrt(1 + s^2) - 1
  const double cb = p_.seabed_friction;
  double fric = 0.0, dfric_dH = 0.0, dfric_dV = 0.0;
  if (cb > 0.0) {
    const double xb = LB - H / (cb * w);  // where the grounded tension reaches zero, from the anchor
    if (xb > 0.0) {
      fric = 0.5 * cb * w * inv_ea * (xb * xb - LB * LB);
      dfric_dH = -xb * inv_ea;
      dfric_dV = H / w * inv_ea;
    } else {
      fric = -0.5 * cb * w * inv_ea * LB * LB;
      dfric_dV = cb * LB * inv_ea;
    }
  }
  lh.x() = LB + H / w * std::asinh(sf) + H * L * inv_ea + fric;
  lh.y() = H / w * qm1 + 0.5 * V * V * inv_ea / w;
  if (jac) {
    (*jac)(0, 0) = (std::asinh(sf) - sf / qf) / w + L * inv_ea + dfric_dH;
    (*jac)(0, 1) = -qm1 / (qf * w) + dfric_dV;
    (*jac)(1, 0) = -qm1 / (qf * w);
    (*jac)(1, 1) = sf / (qf * w) + V * inv_ea / w;
  }
}

Eigen::Vector2d Catenary::span(double H_N, double V_N) const {
  Eigen::Vector2d lh;
  evaluate(H_N, V_N, lh, nullptr);
  return lh;
}

Eigen::Matrix2d Catenary::span_jacobian(double H_N, double V_N) const {
  Eigen::Vector2d lh;
  Eigen::Matrix2d J;
  evaluate(H_N, V_N, lh, &J);
  return J;
}

Eigen::Vector2d Catenary::initial_guess(double l_m, double h_m) const {
  const double L = p_.length_m;
  const double w = p_.weight_per_length_Nm;
  const double d = std::hypot(l_m, h_m);
  const double h_floor = 1e-6 * w * L;
  if (d >= L) {
    // Taut (the straight line must stretch): tension of a straight elastic bar plus half the
    // line's weight; P&G's lambda = 0.2 start would be far from it.
    const double t0 = std::isfinite(p_.ea_N) ? p_.ea_N * (d / L - 1.0) : 0.0;
    const double t = std::max(t0, w * L);
    return {std::max(t * l_m / d, h_floor), t * h_m / d + 0.5 * w * L};
  }
  // Peyrot & Goulois (1979): lambda0 from the inextensible catenary's length-span relation.
  double lambda0;
  if (l_m <= 0.0)
    lambda0 = 1e6;
  else
    lambda0 = std::sqrt(3.0 * ((L * L - h_m * h_m) / (l_m * l_m) - 1.0));
  lambda0 = std::max(lambda0, 1e-3);
  const double H0 = std::max(std::abs(0.5 * w * l_m / lambda0), h_floor);
  const double V0 = 0.5 * w * (h_m / std::tanh(lambda0) + L);
  return {H0, V0};
}

CatenarySolution Catenary::solve(double l_m, double h_m) const {
  const Eigen::Vector2d g = initial_guess(l_m, h_m);
  return solve(l_m, h_m, g.x(), g.y());
}

void Catenary::throw_unreachable(double l_m, double h_m) const {
  const double L = p_.length_m;
  const double d = std::hypot(l_m, h_m);
  std::ostringstream os;
  os.precision(6);
  os << name_ << ": the line (" << L << " m unstretched) cannot reach its anchor: the fairlead is "
     << d << " m from the anchor (horizontal " << l_m << " m, vertical " << h_m
     << " m), a strain of " << 100.0 * (d / L - 1.0) << " %";
  if (std::isfinite(p_.ea_N)) os << " (tension ~" << p_.ea_N * (d / L - 1.0) << " N)";
  os << "; expected a fairlead-anchor distance below " << L * (1.0 + opt_.max_strain) << " m ("
     << 100.0 * opt_.max_strain << " % maximum strain"
     << (std::isfinite(p_.ea_N) ? ")" : "; inextensible line: below its length)")
     << " - check the anchor and fairlead positions and the unstretched length";
  throw InputError(os.str());
}

CatenarySolution Catenary::solve(double l_m, double h_m, double H0_N, double V0_N) const {
  const double L = p_.length_m;
  const double w = p_.weight_per_length_Nm;
  if (!(std::isfinite(l_m) && std::isfinite(h_m)) || l_m < 0.0 || h_m <= 0.0) {
    std::ostringstream os;
    os << name_ << ": invalid line geometry: horizontal span " << l_m << " m, fairlead height "
       << h_m << " m above the anchor; expected a span >= 0 and a fairlead above the anchor";
    throw InputError(os.str());
  }
  const double d = std::hypot(l_m, h_m);
  const double d_max = std::isfinite(p_.ea_N) ? L * (1.0 + opt_.max_strain) : L;
  if (d > d_max || (!std::isfinite(p_.ea_N) && d >= L)) throw_unreachable(l_m, h_m);

  if (p_.seabed_contact) {
    // Slack limit H -> 0: the suspended part hangs vertically, h = V/w + V^2/(2 EA w), and the
    // rest lies straight on the seabed, l = L - V/w (friction has no tension to act on). A shorter
    // span leaves chain piled on the seabed: no H > 0 solution, the line pulls straight down.
    const double V_slack = 2.0 * w * h_m / (1.0 + std::sqrt(1.0 + 2.0 * w * h_m / p_.ea_N));
    if (V_slack < w * L && l_m <= L - V_slack / w) {
      CatenarySolution s;
      s.converged = true;
      s.vertical_N = V_slack;
      s.fairlead_tension_N = V_slack;
      s.grounded_length_m = L - V_slack / w;
      s.touchdown_distance_m = l_m;
      s.dHV_dlh(1, 1) = 1.0 / (1.0 / w + V_slack / (p_.ea_N * w));
      return s;
    }
  }
  double H = H0_N, V = V0_N;
  if (!(finite_positive(H) && finite_positive(V))) {
    const Eigen::Vector2d g = initial_guess(l_m, h_m);
    H = g.x();
    V = g.y();
  }
  const double tol = opt_.tolerance * L;
  const double H_min = 1e-12 * w * L;  // keeps H/w and V/H finite
  const Eigen::Vector2d target(l_m, h_m);
  Eigen::Vector2d lh;
  Eigen::Matrix2d J;
  evaluate(H, V, lh, &J);
  Eigen::Vector2d r = lh - target;
  double rn = r.lpNorm<Eigen::Infinity>();
  CatenarySolution s;
  int it = 0;
  while (rn >= tol && it < opt_.max_iterations) {
    ++it;
    const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
    Eigen::Vector2d step;
    if (std::abs(det) > 0.0 && std::isfinite(det)) {
      step.x() = -(J(1, 1) * r.x() - J(0, 1) * r.y()) / det;
      step.y() = -(-J(1, 0) * r.x() + J(0, 0) * r.y()) / det;
    } else {
      step.setZero();
    }
    // Damped step: keep H, V positive (at most a 10x reduction per step), then backtrack until
    // the residual decreases.
    double alpha = 1.0;
    if (H + step.x() < 0.1 * H) alpha = std::min(alpha, 0.9 * H / -step.x());
    if (V + step.y() < 0.1 * V) alpha = std::min(alpha, 0.9 * V / -step.y());
    double Hn = H, Vn = V, rnn = rn;
    Eigen::Vector2d lhn, rnew;
    Eigen::Matrix2d Jn;
    for (int ls = 0; ls < 40; ++ls) {
      Hn = std::max(H + alpha * step.x(), H_min);
      Vn = std::max(V + alpha * step.y(), H_min);
      evaluate(Hn, Vn, lhn, &Jn);
      rnew = lhn - target;
      rnn = rnew.lpNorm<Eigen::Infinity>();
      if (std::isfinite(rnn) && rnn < (1.0 - 1e-4 * alpha) * rn) break;
      alpha *= 0.5;
    }
    if (!(std::isfinite(rnn) && rnn < rn)) break;  // no descent: stagnated
    H = Hn;
    V = Vn;
    J = Jn;
    r = rnew;
    rn = rnn;
  }
  s.iterations = it;
  s.converged = rn < tol;
  if (!s.converged) {
    std::ostringstream os;
    os.precision(8);
    os << name_ << ": the catenary did not converge after " << it << " Newton iterations (span "
       << l_m << " m, height " << h_m << " m, residual " << rn << " m > " << tol
       << " m, last H = " << H << " N, V = " << V << " N)";
    throw NumericalError(os.str());
  }
  s.horizontal_N = H;
  s.vertical_N = V;
  s.fairlead_tension_N = std::hypot(H, V);
  if (!p_.seabed_contact || V >= w * L) {
    s.anchor_horizontal_N = H;
    s.anchor_vertical_N = V - w * L;
    s.grounded_length_m = 0.0;
    s.touchdown_distance_m = 0.0;
  } else {
    const double LB = L - V / w;
    s.grounded_length_m = LB;
    s.anchor_horizontal_N = std::max(H - p_.seabed_friction * w * LB, 0.0);
    s.anchor_vertical_N = 0.0;
    // Horizontal span of the suspended part, (H/w) asinh(V/H) + H (L - L_B)/EA, subtracted from l.
    s.touchdown_distance_m = l_m - (H / w * std::asinh(V / H) + H * (L - LB) / p_.ea_N);
  }
  s.anchor_tension_N = std::hypot(s.anchor_horizontal_N, s.anchor_vertical_N);
  const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
  s.dHV_dlh << J(1, 1) / det, -J(0, 1) / det, -J(1, 0) / det, J(0, 0) / det;
  return s;
}

std::vector<Eigen::Vector2d> Catenary::shape(const CatenarySolution& sol, int n) const {
  if (n < 2) throw InputError(name_ + ": shape needs at least 2 nodes");
  const double L = p_.length_m;
  const double w = p_.weight_per_length_Nm;
  const double inv_ea = 1.0 / p_.ea_N;
  const double H = sol.horizontal_N;
  const double V = sol.vertical_N;
  const double cb = p_.seabed_friction;
  std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(n));
  const bool grounded = p_.seabed_contact && V < w * L;
  const double LB = grounded ? L - V / w : 0.0;
  // Stretch of the grounded part up to arc length s: (1/EA) int_0^s T(sigma) dsigma with the
  // grounded tension T = max(H - Cb w (L_B - sigma), 0).
  const auto grounded_stretch = [&](double s) {
    if (cb <= 0.0) return H * s * inv_ea;
    const double s0 = std::max(LB - H / (cb * w), 0.0);  // tension is zero for sigma < s0
    if (s <= s0) return 0.0;
    const double t0 = H - cb * w * (LB - s0);
    const double t1 = H - cb * w * (LB - s);
    return 0.5 * (t0 + t1) * (s - s0) * inv_ea;
  };
  const double Va = V - w * L;  // anchor vertical tension when fully suspended
  for (int i = 0; i < n; ++i) {
    const double s = L * static_cast<double>(i) / static_cast<double>(n - 1);
    Eigen::Vector2d p;
    if (!grounded) {
      const double a = Va / H, b = (Va + w * s) / H;
      p.x() = H / w * (std::asinh(b) - std::asinh(a)) + H * s * inv_ea;
      p.y() = H / w * (std::sqrt(1.0 + b * b) - std::sqrt(1.0 + a * a)) + (Va * s + 0.5 * w * s * s) * inv_ea;
    } else if (s <= LB) {
      p.x() = s + grounded_stretch(s);
      p.y() = 0.0;
    } else {
      const double b = w * (s - LB) / H;
      p.x() = LB + grounded_stretch(LB) + H / w * std::asinh(b) + H * (s - LB) * inv_ea;
      p.y() = H / w * (std::sqrt(1.0 + b * b) - 1.0) + 0.5 * w * (s - LB) * (s - LB) * inv_ea;
    }
    out[static_cast<std::size_t>(i)] = p;
  }
  return out;
}

void checkpoint(StateArchive& a, CatenarySolution& s) {
  a.io(s.horizontal_N);
  a.io(s.vertical_N);
  a.io(s.anchor_horizontal_N);
  a.io(s.anchor_vertical_N);
  a.io(s.fairlead_tension_N);
  a.io(s.anchor_tension_N);
  a.io(s.grounded_length_m);
  a.io(s.touchdown_distance_m);
  a.io(s.converged);
  a.io(s.iterations);
  a.io(s.dHV_dlh);
}

}  // namespace fowt::mooring
