#include "aero/beddoes_leishman.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"

namespace fowt::aero {

namespace {

constexpr double kUMin = 0.01;              // [m/s] least speed in the equations; UA off below it (AeroDyn UA_u_min)
constexpr double kGonzalez = 0.2;           // offset of the chordwise separation function (Damiani & Hayman 1.40)
constexpr double kFcLimit = (1.0 + kGonzalez) * (1.0 + kGonzalez);
constexpr double kCutoutBlend = 5.0 * kDegToRad;  // UA is blended out over the 5 deg below UACutout
constexpr double kMaxMach = 0.9;            // |M| held below 1 (the equations are singular there)

/// Y_n = Y_{n-1} e^{-dt/T} + (x_n - x_{n-1}) e^{-dt/(2T)} (Damiani & Hayman, the deficiency recursions).
double deficiency(double dt, double T, double y_m1, double x, double x_m1) {
  const double e = std::exp(-0.5 * dt / T);
  return y_m1 * e * e + (x - x_m1) * e;
}

/// a moved by a multiple of 2 pi to lie within pi of `ref`.
double near_angle(double ref, double a) {
  const double d = a - ref;
  if (d > kPi || d < -kPi) a -= 2.0 * kPi * std::round(d / (2.0 * kPi));
  return a;
}

/// 0 for x <= a, 1 for x >= b, (1 - cos(pi (x - a) / (b - a))) / 2 between.
double blend_cosine(double x, double a, double b) {
  if (x <= a) return 0.0;
  if (x >= b) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * (x - a) / (b - a)));
}

bool nearly_equal(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::max(std::abs(a), std::abs(b))); }

}  // namespace

BeddoesLeishman::BeddoesLeishman(const AirfoilPolar& polar, double speed_of_sound_mps)
    : polar_(polar), a_s_(speed_of_sound_mps) {
  if (!(std::isfinite(speed_of_sound_mps) && speed_of_sound_mps > 0.0))
    throw InputError("Beddoes-Leishman: speed of sound " + std::to_string(speed_of_sound_mps) + " m/s; expected > 0");
  if (!polar_.unsteady_coefficients()) return;
  ua_ = *polar_.unsteady_coefficients();
  if (ua_.c_nalpha_per_rad == 0.0) return;  // AeroDyn: UA off for this airfoil (a cylinder)
  ua_.validate(("airfoil '" + polar_.name() + "' (Beddoes-Leishman constants)").c_str());
  active_ = true;
}

void BeddoesLeishman::f_lookup(double alpha_in, double cna_circ, double& f, double& cn_fs) const {
  const double alpha0 = ua_.alpha0_rad;
  const double a = near_angle(alpha0, alpha_in);
  const double d = a - alpha0;
  const AirfoilCoefficients co = polar_.at(a);
  const double cn = co.cl * std::cos(a) + (co.cd - ua_.cd0) * std::sin(a);
  double r = 0.0;
  if (cna_circ != 0.0 && !nearly_equal(a, alpha0) && cn != 0.0) r = std::max(0.0, cn / (cna_circ * d));
  const double s = 2.0 * std::sqrt(r) - 1.0;
  f = std::min(1.0, s * s);
  cn_fs = f == 1.0 ? 0.0 : (cn - cna_circ * d * f) / (1.0 - f);
}

double BeddoesLeishman::fc_lookup(double alpha_in, double cna_circ) const {
  double a = wrap_to_pi(alpha_in);
  const double alpha0 = wrap_to_pi(ua_.alpha0_rad);
  if (nearly_equal(a, 0.0) || nearly_equal(a, alpha0) || cna_circ == 0.0) return kFcLimit;
  const AirfoilCoefficients co = polar_.at(a);
  const double cc = co.cl * std::sin(a) - (co.cd - ua_.cd0) * std::cos(a);
  a = near_angle(alpha0, a);
  const double denom = cna_circ * (a - alpha0) * std::tan(a);  // eta_e = 1 with the f lookup
  const double g = cc / denom + kGonzalez;
  return std::min(kFcLimit, g * g);
}

BeddoesLeishmanResult BeddoesLeishman::static_result(double alpha) const {
  const AirfoilCoefficients co = polar_.at(alpha);
  BeddoesLeishmanResult r;
  r.cl = co.cl;
  r.cd = co.cd;
  r.cm = co.cm;
  const double cd0 = active_ ? ua_.cd0 : 0.0;
  r.cn = co.cl * std::cos(alpha) + (co.cd - cd0) * std::sin(alpha);
  r.cc = co.cl * std::sin(alpha) - (co.cd - cd0) * std::cos(alpha);
  r.weight = 0.0;
  return r;
}

namespace {

/// The time-constant modifiers and the vortex clock for the next step (Damiani & Hayman section 1.9,
/// Minnema/Pierce rules), from this step's separation point f'', lagged normal force Cn' and the
/// pitch rates' directions against alpha0 (kaf = K_alpha,f (alpha_f - alpha0), kqf the same of K_q,f).
void vortex_rules(const UaCoefficients& p, const BeddoesLeishmanState& prev, double fpp, double cn_prime, double kaf,
                  double kqf, double ds, BeddoesLeishmanState& next) {
  const double t_sh = 2.0 * (1.0 - fpp) / p.st_sh;
  const bool lesf = cn_prime > p.cn1 || cn_prime < p.cn2;  // leading-edge separation possible
  const bool tesf = fpp < prev.fpp;                        // separation point moving towards the leading edge
  const bool vrtx = prev.tau_v <= p.t_vl && prev.tau_v > 0.0;  // a vortex over the chord
  double sigma1 = 1.0;
  if (tesf) {
    if (kaf < 0.0) sigma1 = 2.0;  // < 0: moving towards alpha0
    else if (!lesf) sigma1 = 1.0;
    else if (prev.fpp <= 0.7) sigma1 = 2.0;
    else sigma1 = 1.75;
  } else {
    if (!lesf) sigma1 = 0.5;
    if (vrtx) sigma1 = 0.25;
    if (kaf > 0.0) sigma1 = 0.75;
  }
  double sigma3 = 1.0;
  if (prev.tau_v <= 2.0 * p.t_vl && prev.tau_v >= p.t_vl) {
    sigma3 = tesf ? 3.0 : 4.0;
  } else if (vrtx) {
    sigma3 = kaf < 0.0 ? 2.0 : 1.0;
  } else if (kaf < 0.0) {
    sigma3 = 4.0;
  }
  if (!tesf && kqf < 0.0) sigma3 = 1.0;
  double tau_v = prev.tau_v;
  if (tau_v > 0.0 || lesf) tau_v += ds;
  if (tau_v >= p.t_vl + t_sh && tesf) tau_v = 0.0;
  next.sigma1 = sigma1;
  next.sigma3 = sigma3;
  next.tau_v = tau_v;
}

/// The outputs blended towards the static polar's `s` with the cut-outs' weight w < 1.
void blend_to_static(BeddoesLeishmanResult& r, const BeddoesLeishmanResult& s, double w) {
  r.cn = w * r.cn + (1.0 - w) * s.cn;
  r.cc = w * r.cc + (1.0 - w) * s.cc;
  r.cm = w * r.cm + (1.0 - w) * s.cm;
  r.cl = w * r.cl + (1.0 - w) * s.cl;
  r.cd = w * r.cd + (1.0 - w) * s.cd;
}

}  // namespace

BeddoesLeishman::AttachedFlow BeddoesLeishman::attached_flow(const BeddoesLeishmanState& prev, double alpha, const Flow& fl,
                                                             bool first, BeddoesLeishmanState& n) const {
  const UaCoefficients& p = ua_;
  const double U = fl.u, M = fl.mach, beta = fl.beta, beta2 = fl.beta2, c = fl.chord, dt = fl.dt, ds = fl.ds;
  const double cna = p.c_nalpha_per_rad, cna_circ = fl.cna_circ;
  const double alpha0 = p.alpha0_rad;
  AttachedFlow at;
  // Filtered angle of attack and pitch rate (1.7, 1.8).
  const double af_m1 = first ? alpha : prev.alpha_filt;
  const double cutoff_hz = std::max(1.0, U) * p.filt_cutoff / (kPi * c);
  const double lp = std::exp(-2.0 * kPi * dt * cutoff_hz);
  n.alpha_filt = lp * af_m1 + (1.0 - lp) * alpha;
  at.dalpha0 = n.alpha_filt - alpha0;
  const double kalpha = first ? 0.0 : (n.alpha_filt - af_m1) / dt;
  const double kalpha_f_m1 = first ? 0.0 : prev.kalpha_f;
  n.q = kalpha * c / U;
  const double q_m1 = first ? n.q : prev.q, q_f_m1 = first ? n.q : prev.q_f;
  n.q_f = lp * q_f_m1 + (1.0 - lp) * n.q;
  n.kalpha_f = n.q_f * U / c;
  const double kq = first ? 0.0 : (n.q - q_m1) / dt;
  const double kq_f_m1 = first ? 0.0 : prev.kq_f;
  n.kq_f = lp * kq_f_m1 + (1.0 - lp) * kq;

  // Attached flow: impulsive and circulatory normal force (1.10-1.20).
  const double ab = p.a1 * p.b1 + p.a2 * p.b2;
  const double k_alpha = 1.0 / ((1.0 - M) + 0.5 * cna * M * M * beta * ab);
  const double k_q = 1.0 / ((1.0 - M) + cna * M * M * beta * ab);
  const double t_i = c / a_s_;
  const double t_alpha = 0.75 * t_i * k_alpha, t_q = 0.75 * t_i * k_q;
  n.kp_alpha = deficiency(dt, t_alpha, prev.kp_alpha, n.kalpha_f, kalpha_f_m1);
  at.cn_alpha_nc = 4.0 * 0.75 * k_alpha * c / U * (n.kalpha_f - n.kp_alpha);  // 4 T_alpha / M (...)
  n.kp_q = deficiency(dt, t_q, prev.kp_q, n.kq_f, kq_f_m1);
  const double cn_q_nc = -0.75 * k_q * c / U * (n.kq_f - n.kp_q);  // -T_q / M (...)
  at.cn_nc = at.cn_alpha_nc + cn_q_nc;
  const double dalf = n.alpha_filt - af_m1;
  n.x1 = deficiency(ds * beta2 * p.b1, 1.0, prev.x1, p.a1 * dalf, 0.0);
  n.x2 = deficiency(ds * beta2 * p.b2, 1.0, prev.x2, p.a2 * dalf, 0.0);
  at.alpha_e = (n.alpha_filt - alpha0) - n.x1 - n.x2;  // from alpha0
  at.cn_circ = cna_circ * at.alpha_e;
  n.k3p_q = deficiency(p.b5 * beta2 * ds, 1.0, prev.k3p_q, p.a5 * (n.q_f - q_f_m1), 0.0);
  const double cm_q_circ = -cna * (n.q_f - n.k3p_q) * c / (16.0 * beta * U);
  n.cn_pot = at.cn_circ + at.cn_nc;
  const double k_mq = 7.0 / (15.0 * (1.0 - M) + 1.5 * cna * p.a5 * p.b5 * beta * M * M);
  n.kpp_q = deficiency(dt, k_mq * k_mq * t_i, prev.kpp_q, n.kq_f, kq_f_m1);
  const double cm_q_nc = -cn_q_nc / 4.0 - k_alpha * k_alpha * c / U * (n.kq_f - n.kpp_q) / 3.0;  // Minnema/Pierce (1.31)
  at.cm_common = cm_q_circ - at.cn_alpha_nc / 4.0 + cm_q_nc;
  at.cc_pot = at.cn_circ * std::tan(at.alpha_e + alpha0);
  return at;
}

double BeddoesLeishman::separation(const BeddoesLeishmanState& prev, const Flow& fl, const AttachedFlow& at, bool first,
                                   BeddoesLeishmanState& n) const {
  const UaCoefficients& p = ua_;
  const double ds = fl.ds, cna_circ = fl.cna_circ, alpha0 = p.alpha0_rad;
  // Leading-edge pressure lag and trailing-edge separation (1.32-1.40).
  const double cn_pot_m1 = first ? n.cn_pot : prev.cn_pot;
  n.dp = deficiency(ds, p.t_p, prev.dp, n.cn_pot, cn_pot_m1);
  n.cn_prime = n.cn_pot - n.dp;
  n.alpha_f = n.cn_prime / cna_circ + alpha0;
  double unused = 0.0;
  n.fprime = 1.0;
  f_lookup(n.alpha_f, cna_circ, n.fprime, unused);
  const double t_f = p.t_f0 / prev.sigma1;
  n.df = first ? 0.0 : deficiency(ds, t_f, prev.df, n.fprime, prev.fprime);
  n.fpp = n.fprime - n.df;
  n.fprime_c = fc_lookup(n.alpha_f, cna_circ);
  n.df_c = first ? 0.0 : deficiency(ds, p.t_f0, prev.df_c, n.fprime_c, prev.fprime_c);
  n.fpp_c = n.fprime_c - n.df_c;
  double f_e = 1.0, cn_fs = 0.0;
  f_lookup(at.alpha_e + alpha0, cna_circ, f_e, cn_fs);
  n.dalpha_f = first ? 0.0 : deficiency(ds, 0.1 * t_f, prev.dalpha_f, n.alpha_f, prev.alpha_f);
  return at.cn_nc + cna_circ * at.alpha_e * n.fpp + cn_fs * (1.0 - n.fpp);
}

BeddoesLeishmanResult BeddoesLeishman::step(const BeddoesLeishmanState& prev, double alpha_in, double u_in,
                                            double c, double dt, BeddoesLeishmanState& next) const {
  const double alpha = wrap_to_pi(alpha_in);
  if (!active_) {
    next = prev;
    return static_result(alpha);
  }
  const bool first = prev.steps == 0;
  if (!first && !(dt > 0.0)) {  // at the state's own time: what the step to it returned
    next = prev;
    BeddoesLeishmanResult r;
    r.cl = prev.cl;
    r.cd = prev.cd;
    r.cm = prev.cm;
    r.fpp = prev.fpp;
    r.weight = 1.0;
    return r;
  }
  const UaCoefficients& p = ua_;
  Flow fl;
  fl.u = std::abs(u_in) < kUMin ? (u_in < 0.0 ? -kUMin : kUMin) : u_in;
  fl.mach = std::clamp(fl.u / a_s_, -kMaxMach, kMaxMach);
  fl.beta2 = 1.0 - fl.mach * fl.mach;
  fl.beta = std::sqrt(fl.beta2);
  fl.cna_circ = p.c_nalpha_per_rad / fl.beta;
  fl.chord = c;
  fl.dt = dt;
  fl.ds = 2.0 * fl.u * dt / c;
  BeddoesLeishmanState& n = next;  // not `prev` (step's contract)
  const AttachedFlow at = attached_flow(prev, alpha, fl, first, n);
  const double cn_fs_total = separation(prev, fl, at, first, n);
  const double ds = fl.ds;

  // Leading-edge vortex (1.47-1.52).
  const double sq = 0.5 + 0.5 * std::sqrt(std::max(0.0, n.fpp));
  n.c_v = at.cn_circ * (1.0 - sq * sq);
  const double t_v = p.t_v0 / prev.sigma3;
  n.cn_v = 0.0;
  if (!first) {
    n.cn_v = prev.tau_v > p.t_vl && n.kalpha_f * at.dalpha0 > 0.0 ? prev.cn_v * std::exp(-ds / t_v)
                                                                 : deficiency(ds, t_v, prev.cn_v, n.c_v, prev.c_v);
    n.cn_v = std::max(0.0, n.cn_v);
  }

  // Outputs (1.53-1.58), then the cut-outs.
  BeddoesLeishmanResult r;
  if (first) {
    r = static_result(alpha);
  } else {
    const double cn = cn_fs_total + (prev.tau_v > 0.0 ? n.cn_v : 0.0);
    const double cc_fs = at.cc_pot * (std::sqrt(std::max(0.0, n.fpp_c)) - kGonzalez);
    const double cc = cc_fs + n.cn_v * at.alpha_e * (1.0 - prev.tau_v / p.t_vl);
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    r.cl = cn * ca + cc * sa;
    r.cd = cn * sa - cc * ca + p.cd0;
    r.cn = r.cl * ca + r.cd * sa;
    r.cc = r.cl * sa - r.cd * ca;
    const double cm_fs = polar_.at(n.alpha_f - n.dalpha_f).cm + at.cm_common;
    const double cm_v = -p.x_cp_bar * (1.0 - std::cos(kPi * prev.tau_v / p.t_vl)) * n.cn_v;
    r.cm = cm_fs + cm_v;
    const double w = (1.0 - blend_cosine(std::abs(alpha), p.ua_cutout_rad - kCutoutBlend, p.ua_cutout_rad)) *
                     blend_cosine(std::abs(fl.u), kUMin, 1.0);
    r.weight = w;
    if (w < 1.0) blend_to_static(r, static_result(alpha), w);
  }
  r.cn_circ = at.cn_circ;
  r.cn_nc = at.cn_nc;
  r.fpp = n.fpp;

  vortex_rules(p, prev, n.fpp, n.cn_prime, n.kalpha_f * at.dalpha0, n.kq_f * at.dalpha0, ds, n);
  n.alpha = alpha;
  n.cl = r.cl;
  n.cd = r.cd;
  n.cm = r.cm;
  n.steps = prev.steps + 1;
  return r;
}

}  // namespace fowt::aero
