#include "mooring/multi_segment_line.hpp"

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

// Stretch from the lower end of a grounded piece of length g to distance u along it, the tension
// at its upper end being T_top and falling by c per unit length downwards (never below 0).
double grounded_stretch(double T_top, double c, double g, double u, double inv_ea) {
  if (c <= 0.0) return T_top * u * inv_ea;
  const double s0 = std::max(g - T_top / c, 0.0);  // tension zero below s0
  if (u <= s0) return 0.0;
  const double t0 = T_top - c * (g - s0);
  const double t1 = T_top - c * (g - u);
  return 0.5 * (t0 + t1) * (u - s0) * inv_ea;
}

bool is_extensible(double compliance_mN) { return std::isfinite(compliance_mN) && compliance_mN > 0.0; }

// The fairlead must lie above the anchor and within the line's reach: its unstretched length, or
// that length stretched by the maximum strain if the line is extensible. InputError otherwise.
void check_reach(const std::string& name, std::size_t n_segments, double L, double compliance_mN,
                 const CatenaryOptions& opt, double l_m, double h_m) {
  if (!(std::isfinite(l_m) && std::isfinite(h_m)) || l_m < 0.0 || h_m <= 0.0) {
    std::ostringstream os;
    os << name << ": invalid line geometry: horizontal span " << l_m << " m, fairlead height " << h_m
       << " m above the anchor; expected a span >= 0 and a fairlead above the anchor";
    throw InputError(os.str());
  }
  const double d = std::hypot(l_m, h_m);
  const bool extensible = is_extensible(compliance_mN);
  const double d_max = extensible ? L * (1.0 + opt.max_strain) : L;
  if (d > d_max || (!extensible && d >= L)) {
    std::ostringstream os;
    os.precision(6);
    os << name << ": the line (" << L << " m unstretched, " << n_segments
       << " segments) cannot reach its anchor: the fairlead is " << d << " m from the anchor (horizontal " << l_m
       << " m, vertical " << h_m << " m); expected a distance below " << d_max << " m ("
       << 100.0 * opt.max_strain << " % maximum strain) - check the anchor and fairlead positions and the segment lengths";
    throw InputError(os.str());
  }
}

// The line's weights, which set the solver's force scale.
struct LineWeight {
  double total_N = 0.0;            // total apparent weight, segments and nodes
  double min_per_length_Nm = 0.0;  // the lightest segment's
  double scale_N = 0.0;            // max(total, lightest x total length): the scale of the tolerances
};

LineWeight line_weight(const MultiSegmentProperties& p, double L) {
  LineWeight lw;
  double wsum = 0.0;  // total apparent weight [N]
  for (std::size_t j = 0; j < p.segments.size(); ++j) wsum += p.segments[j].weight_per_length_Nm * p.segments[j].length_m;
  for (double W : p.node_weight_N) wsum += W;
  const double w_min = [&] {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& s : p.segments) m = std::min(m, s.weight_per_length_Nm);
    return m;
  }();
  lw.total_N = wsum;
  lw.min_per_length_Nm = w_min;
  lw.scale_N = std::max(wsum, w_min * L);
  return lw;
}

// The largest fraction (<= 1) of the Newton step (dH, dV) to take: H may fall to a tenth of
// itself at most, so may V when the line can rest on the seabed; without seabed contact V may
// change by at most ten times the tension's size.
double step_fraction(double H, double V, const Eigen::Vector2d& step, bool seabed_contact) {
  double alpha = 1.0;
  if (H + step.x() < 0.1 * H) alpha = std::min(alpha, 0.9 * H / -step.x());
  if (seabed_contact && V + step.y() < 0.1 * V) alpha = std::min(alpha, 0.9 * V / -step.y());
  if (!seabed_contact && std::abs(step.y()) > 10.0 * (std::abs(V) + H))
    alpha = std::min(alpha, 10.0 * (std::abs(V) + H) / std::abs(step.y()));
  return alpha;
}

// An equivalent single catenary (total length, mean weight, series compliance): its solution and
// its initial guess give the Newton starts.
CatenaryProperties equivalent_catenary(const MultiSegmentProperties& p, double L, double compliance_mN,
                                       const LineWeight& lw) {
  CatenaryProperties eq;
  eq.length_m = L;
  eq.weight_per_length_Nm = std::max(lw.total_N / L, 0.1 * lw.min_per_length_Nm);
  eq.ea_N = is_extensible(compliance_mN) ? L / compliance_mN : std::numeric_limits<double>::infinity();
  eq.seabed_friction = p.seabed_friction;
  eq.seabed_contact = p.seabed_contact;
  return eq;
}

// Appends the starts from the equivalent catenary: its solution (when it has one with H > 0),
// then its initial guess with H as it is, tripled and cut to 30 %.
void add_catenary_starts(const Catenary& cat, double l_m, double h_m, std::vector<Eigen::Vector2d>& starts) {
  const Eigen::Vector2d g = cat.initial_guess(l_m, h_m);
  try {
    const CatenarySolution cs = cat.solve(l_m, h_m);
    if (cs.horizontal_N > 0.0) starts.emplace_back(cs.horizontal_N, cs.vertical_N);
  } catch (const Error&) {
  }
  starts.emplace_back(g.x(), g.y());
  starts.emplace_back(3.0 * g.x(), g.y());
  starts.emplace_back(0.3 * g.x(), g.y());
}

// No start converged: NumericalError after a warm start (the solve from a good guess failed),
// InputError otherwise (the line's data are the likelier cause).
[[noreturn]] void throw_no_solution(const std::string& name, double l_m, double h_m, double rn_best, double tol,
                                    const Eigen::Vector2d& best, bool warm) {
  std::ostringstream os;
  os.precision(8);
  os << name << ": no static solution found for the multi-segment line (span " << l_m << " m, height " << h_m
     << " m; best residual " << rn_best << " m > " << tol << " m at H = " << best.x() << " N, V = " << best.y()
     << " N)";
  if (warm) throw NumericalError(os.str());
  throw InputError(os.str() + " - check the segment lengths, weights and the anchor position");
}

}  // namespace

MultiSegmentLine::MultiSegmentLine(std::string name, MultiSegmentProperties props, const CatenaryOptions& options)
    : name_(std::move(name)), p_(std::move(props)), opt_(options) {
  ErrorList errors;
  const auto bad = [&](const std::string& key, double v, const char* expected) {
    std::ostringstream os;
    os << name_ << "." << key << ": " << v << "; expected " << expected;
    errors.add(os.str());
  };
  if (p_.segments.empty()) errors.add(name_ + ".segments: empty; expected at least one segment");
  for (std::size_t j = 0; j < p_.segments.size(); ++j) {
    const SegmentProperties& s = p_.segments[j];
    const std::string k = "segments[" + std::to_string(j) + "]";
    if (!finite_positive(s.length_m)) bad(k + ".length_m", s.length_m, "a finite length > 0 m");
    if (!finite_positive(s.weight_per_length_Nm))
      bad(k + ".wet_weight_per_length", s.weight_per_length_Nm,
          "an apparent weight in water > 0 N/m (buoyant segments are not supported; use a buoy node)");
    if (!(s.ea_N > 0.0) || std::isnan(s.ea_N)) bad(k + ".ea_N", s.ea_N, "an axial stiffness > 0 N");
    total_length_ += s.length_m;
    compliance_ += s.length_m / s.ea_N;
  }
  if (!p_.node_weight_N.empty() && p_.node_weight_N.size() + 1 != p_.segments.size())
    bad("connections (count)", static_cast<double>(p_.node_weight_N.size()),
        "one connection node fewer than the segments (or none)");
  for (std::size_t k = 0; k < p_.node_weight_N.size(); ++k)
    if (!std::isfinite(p_.node_weight_N[k])) bad("connections[" + std::to_string(k) + "].net_weight_N", p_.node_weight_N[k], "a finite force");
  if (!(std::isfinite(p_.seabed_friction) && p_.seabed_friction >= 0.0))
    bad("seabed_friction", p_.seabed_friction, "a finite coefficient >= 0");
  if (!(opt_.tolerance > 0.0) || opt_.max_iterations < 1 || !(opt_.max_strain > 0.0))
    bad("solver options", opt_.tolerance, "tolerance > 0, max_iterations >= 1, max_strain > 0");
  errors.throw_if_any();
}

void MultiSegmentLine::walk(double H, double V, Walk& out, std::vector<double>* v_top) const {
  out = Walk{};
  const std::size_t n = p_.segments.size();
  if (v_top) v_top->assign(n, 0.0);
  const double cb = p_.seabed_friction;
  double Vt = V;  // vertical tension at the upper end of the current segment; dVt/dV = 1
  std::size_t j = n;
  // Grounded part: first piece (length g, d g/dV = dg_dV) from the touchdown point downwards.
  bool grounded = false;
  double g0 = 0.0, dg0_dV = 0.0;
  while (j-- > 0) {
    const SegmentProperties& s = p_.segments[j];
    const double w = s.weight_per_length_Nm, L = s.length_m, inv_ea = 1.0 / s.ea_N;
    if (p_.seabed_contact && Vt <= 0.0) {  // a clump (or the fairlead) already rests on the seabed
      grounded = true;
      g0 = L;
      dg0_dV = 0.0;
      break;
    }
    if (v_top) (*v_top)[j] = Vt;
    if (p_.seabed_contact && Vt < w * L) {  // touchdown inside this segment
      const double sf = Vt / H, qf = std::sqrt(1.0 + sf * sf);
      const double qm1 = sf * sf / (qf + 1.0);
      out.lh.x() += H / w * std::asinh(sf) + H * Vt / w * inv_ea;
      out.lh.y() += H / w * qm1 + 0.5 * Vt * Vt * inv_ea / w;
      out.jac(0, 0) += (std::asinh(sf) - sf / qf) / w + Vt / w * inv_ea;
      out.jac(0, 1) += 1.0 / (w * qf) + H / w * inv_ea;
      out.jac(1, 0) += -qm1 / (qf * w);
      out.jac(1, 1) += sf / (qf * w) + Vt * inv_ea / w;
      grounded = true;
      g0 = L - Vt / w;
      dg0_dV = -1.0 / w;
      break;
    }
    Eigen::Vector2d lh;
    Eigen::Matrix2d J;
    detail::suspended_span(H, Vt, L, w, inv_ea, lh, J);
    out.lh += lh;
    out.jac += J;
    Vt -= w * L;
    if (j > 0) Vt -= node_weight(j - 1);
  }
  if (!grounded) {
    out.anchor_H = H;
    out.anchor_V = Vt;
    return;
  }
  // Grounded pieces: segment j (length g0), then segments j-1 .. 0 in full.
  double T = H, dT_dH = 1.0, dT_dV = 0.0;
  for (std::size_t i = j + 1; i-- > 0;) {
    const SegmentProperties& s = p_.segments[i];
    const double inv_ea = 1.0 / s.ea_N;
    const double g = i == j ? g0 : s.length_m;
    const double dg_dV = i == j ? dg0_dV : 0.0;
    const double c = cb * s.weight_per_length_Nm;
    double S, dS_dH, dS_dV, Tend, dTe_dH, dTe_dV;
    if (c * g <= T) {
      Tend = T - c * g;
      S = (T * g - 0.5 * c * g * g) * inv_ea;
      dS_dH = dT_dH * g * inv_ea;
      dS_dV = (dT_dV * g + Tend * dg_dV) * inv_ea;
      dTe_dH = dT_dH;
      dTe_dV = dT_dV - c * dg_dV;
    } else {
      Tend = 0.0;
      S = T * T / (2.0 * c) * inv_ea;
      dS_dH = T * dT_dH / c * inv_ea;
      dS_dV = T * dT_dV / c * inv_ea;
      dTe_dH = dTe_dV = 0.0;
    }
    out.lh.x() += g + S;
    out.grounded_span += g + S;
    out.jac(0, 0) += dS_dH;
    out.jac(0, 1) += dg_dV + dS_dV;
    out.grounded_length += g;
    T = Tend;
    dT_dH = dTe_dH;
    dT_dV = dTe_dV;
  }
  out.anchor_H = T;
  out.anchor_V = 0.0;
}

Eigen::Vector2d MultiSegmentLine::span(double H_N, double V_N) const {
  Walk w;
  walk(H_N, V_N, w, nullptr);
  return w.lh;
}

Eigen::Matrix2d MultiSegmentLine::span_jacobian(double H_N, double V_N) const {
  Walk w;
  walk(H_N, V_N, w, nullptr);
  return w.jac;
}

CatenarySolution MultiSegmentLine::solve(double l_m, double h_m) const { return solve_detailed(l_m, h_m).line; }

CatenarySolution MultiSegmentLine::solve(double l_m, double h_m, double H0_N, double V0_N) const {
  return solve_detailed(l_m, h_m, H0_N, V0_N).line;
}

MultiSegmentSolution MultiSegmentLine::solve_detailed(double l_m, double h_m, double H0_N, double V0_N) const {
  const double L = total_length_;
  check_reach(name_, p_.segments.size(), L, compliance_, opt_, l_m, h_m);
  const LineWeight lw = line_weight(p_, L);
  MultiSegmentSolution out;
  if (p_.seabed_contact && solve_hanging(l_m, h_m, lw.scale_N, out)) return out;

  const double tol = opt_.tolerance * L;
  const double H_min = 1e-12 * lw.scale_N;
  const Eigen::Vector2d target(l_m, h_m);
  const bool warm = std::isfinite(H0_N) && std::isfinite(V0_N) && H0_N > 0.0 && (V0_N > 0.0 || !p_.seabed_contact);
  std::vector<Eigen::Vector2d> starts;
  if (warm) starts.emplace_back(H0_N, V0_N);
  add_catenary_starts(Catenary(name_, equivalent_catenary(p_, L, compliance_, lw), opt_), l_m, h_m, starts);
  double rn_best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best(0.0, 0.0);
  for (const Eigen::Vector2d& s0 : starts) {
    double H = std::max(s0.x(), H_min), V = p_.seabed_contact ? std::max(s0.y(), H_min) : s0.y();
    int it = 0;
    const double rn = newton(target, tol, H_min, H, V, it);
    if (rn < tol) {
      fill_solution(H, V, it, out);
      return out;
    }
    if (rn < rn_best) {
      rn_best = rn;
      best = {H, V};
    }
  }
  throw_no_solution(name_, l_m, h_m, rn_best, tol, best, warm);
}

bool MultiSegmentLine::solve_hanging(double l_m, double h_m, double w_scale, MultiSegmentSolution& out) const {
  // Slack limit H -> 0: the suspended part hangs vertically. Find V with h(H_s, V) = h by
  // bisection (h increases with V); if the grounded remainder is longer than the span, the line
  // pulls straight down with H = 0 (as Catenary::solve).
  Walk wk;
  const double Hs = 1e-12 * w_scale;
  double lo = 0.0, hi = w_scale;  // w_scale = max(total weight, lightest weight per length x length)
  walk(Hs, hi, wk, nullptr);
  if (!(wk.lh.y() >= h_m)) return false;
  for (int k = 0; k < 200 && hi - lo > 1e-14 * w_scale; ++k) {
    const double mid = 0.5 * (lo + hi);
    walk(Hs, mid, wk, nullptr);
    (wk.lh.y() < h_m ? lo : hi) = mid;
  }
  const double Vs = 0.5 * (lo + hi);
  walk(Hs, Vs, wk, nullptr);
  if (!(wk.grounded_length > 0.0 && l_m <= wk.lh.x())) return false;
  walk(Hs, Vs, wk, &out.segment_top_vertical_N);
  CatenarySolution& s = out.line;
  s.converged = true;
  s.vertical_N = Vs;
  s.fairlead_tension_N = Vs;
  s.grounded_length_m = wk.grounded_length;
  s.touchdown_distance_m = l_m;
  s.dHV_dlh(1, 1) = 1.0 / wk.jac(1, 1);
  return true;
}

double MultiSegmentLine::newton(const Eigen::Vector2d& target, double tol, double H_min, double& H, double& V,
                                int& it) const {
  Walk wk;
  walk(H, V, wk, nullptr);
  Eigen::Vector2d r = wk.lh - target;
  Eigen::Matrix2d J = wk.jac;
  double rn = r.lpNorm<Eigen::Infinity>();
  it = 0;
  while (rn >= tol && it < opt_.max_iterations) {
    ++it;
    const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
    if (!(std::abs(det) > 0.0 && std::isfinite(det))) break;
    Eigen::Vector2d step(-(J(1, 1) * r.x() - J(0, 1) * r.y()) / det, -(-J(1, 0) * r.x() + J(0, 0) * r.y()) / det);
    double alpha = step_fraction(H, V, step, p_.seabed_contact);
    double Hn = H, Vn = V, rnn = rn;
    Eigen::Vector2d rnew;
    for (int ls = 0; ls < 40; ++ls) {
      Hn = std::max(H + alpha * step.x(), H_min);
      Vn = V + alpha * step.y();
      if (p_.seabed_contact) Vn = std::max(Vn, H_min);
      walk(Hn, Vn, wk, nullptr);
      rnew = wk.lh - target;
      rnn = rnew.lpNorm<Eigen::Infinity>();
      if (std::isfinite(rnn) && rnn < (1.0 - 1e-4 * alpha) * rn) break;
      alpha *= 0.5;
    }
    if (!(std::isfinite(rnn) && rnn < rn)) break;
    H = Hn;
    V = Vn;
    J = wk.jac;
    r = rnew;
    rn = rnn;
  }
  return rn;
}

void MultiSegmentLine::fill_solution(double H, double V, int it, MultiSegmentSolution& out) const {
  Walk wk;
  walk(H, V, wk, &out.segment_top_vertical_N);
  CatenarySolution& s = out.line;
  s.converged = true;
  s.iterations = it;
  s.horizontal_N = H;
  s.vertical_N = V;
  s.fairlead_tension_N = std::hypot(H, V);
  s.anchor_horizontal_N = wk.anchor_H;
  s.anchor_vertical_N = wk.anchor_V;
  s.anchor_tension_N = std::hypot(wk.anchor_H, wk.anchor_V);
  s.grounded_length_m = wk.grounded_length;
  s.touchdown_distance_m = wk.grounded_length > 0.0 ? wk.grounded_span : 0.0;
  const Eigen::Matrix2d& J = wk.jac;
  const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
  s.dHV_dlh << J(1, 1) / det, -J(0, 1) / det, -J(1, 0) / det, J(0, 0) / det;
}

std::vector<Eigen::Vector2d> MultiSegmentLine::shape(const CatenarySolution& sol, int n_per_segment) const {
  if (n_per_segment < 1) throw InputError(name_ + ": shape needs at least 1 point per segment");
  return shape(sol, std::vector<int>(p_.segments.size(), n_per_segment));
}

std::vector<Eigen::Vector2d> MultiSegmentLine::shape(const CatenarySolution& sol,
                                                     const std::vector<int>& n_per_segment) const {
  const std::size_t n = p_.segments.size();
  if (n_per_segment.size() != n)
    throw InputError(name_ + ": shape needs one point count per segment");
  for (int k : n_per_segment)
    if (k < 1) throw InputError(name_ + ": shape needs at least 1 point per segment");
  const double wsum_scale = [&] {
    double s = 0.0;
    for (const auto& g : p_.segments) s += g.weight_per_length_Nm * g.length_m;
    return s;
  }();
  const double H = std::max(sol.horizontal_N, 1e-12 * wsum_scale);
  const double V = sol.vertical_N;
  // Per-segment state top-down: vertical tension at the upper end; grounded length in it; the
  // horizontal tension at the upper end of its grounded part.
  std::vector<double> vt(n, 0.0), g(n, 0.0), t_top(n, 0.0);
  std::vector<bool> suspended_part(n, false);
  {
    double Vt = V;
    bool grounded = false;
    double T = H;
    for (std::size_t j = n; j-- > 0;) {
      const SegmentProperties& s = p_.segments[j];
      const double w = s.weight_per_length_Nm, L = s.length_m;
      if (!grounded) {
        if (p_.seabed_contact && Vt <= 0.0) {
          grounded = true;
        } else if (p_.seabed_contact && Vt < w * L) {
          vt[j] = Vt;
          suspended_part[j] = true;
          g[j] = L - Vt / w;
          grounded = true;
          t_top[j] = T;
          T = std::max(T - p_.seabed_friction * w * g[j], 0.0);
          continue;
        } else {
          vt[j] = Vt;
          suspended_part[j] = true;
          Vt -= w * L;
          if (j > 0) Vt -= node_weight(j - 1);
          continue;
        }
      }
      g[j] = L;
      t_top[j] = T;
      T = std::max(T - p_.seabed_friction * w * L, 0.0);
    }
  }
  std::vector<Eigen::Vector2d> out;
  std::size_t n_points = 1;
  for (int k : n_per_segment) n_points += static_cast<std::size_t>(k);
  out.reserve(n_points);
  Eigen::Vector2d base(0.0, 0.0);
  out.push_back(base);
  for (std::size_t j = 0; j < n; ++j) {
    const SegmentProperties& s = p_.segments[j];
    const double w = s.weight_per_length_Nm, L = s.length_m, inv_ea = 1.0 / s.ea_N;
    const double c = p_.seabed_friction * w;
    const double gj = g[j];
    const double Vb = suspended_part[j] ? vt[j] - w * (L - gj) : 0.0;  // vertical tension at the start of the suspended part
    const auto at = [&](double u) -> Eigen::Vector2d {  // u from the segment's lower end
      if (u <= gj) return base + Eigen::Vector2d(u + grounded_stretch(t_top[j], c, gj, u, inv_ea), 0.0);
      const Eigen::Vector2d g_end(gj + grounded_stretch(t_top[j], c, gj, gj, inv_ea), 0.0);
      const double sarc = u - gj;
      const double a = Vb / H, b = (Vb + w * sarc) / H;
      Eigen::Vector2d p;
      p.x() = H / w * (std::asinh(b) - std::asinh(a)) + H * sarc * inv_ea;
      p.y() = H / w * (std::sqrt(1.0 + b * b) - std::sqrt(1.0 + a * a)) + (Vb * sarc + 0.5 * w * sarc * sarc) * inv_ea;
      return base + g_end + p;
    };
    const int nj = n_per_segment[j];
    for (int k = 1; k <= nj; ++k) out.push_back(at(L * k / nj));
    base = out.back();
  }
  return out;
}

}  // namespace fowt::mooring
