/// \file SlenderBodyDrift: members -> wet strips, ends, waterline points; the mean second-order loads
/// of each term (hydro/slender_body_qtf.hpp) from complex first-order amplitudes.
///
/// Incident wave of unit amplitude, e^{iwt} convention, elevation Re{e^{i(wt - k.x)}} (as
/// hydro/wave_field.hpp): eta = E, E = e^{-i k (x cos b + y sin b)}, z up from the SWL, h = water
/// column,
///   u_h = w C E (cos b, sin b),  w_z = i w S E,  a = i w u,  p = rho g Cc E,
///   C = cosh k(z+h) / sinh kh,  S = sinh k(z+h) / sinh kh,  Cc = cosh k(z+h) / cosh kh,
///   Sc = sinh k(z+h) / cosh kh;  grad: d/dx_h -> -i k (cos b, sin b), dC/dz = k S, dS/dz = k C.
/// Body: xi(r) = X + Theta x (r - r_ref), v = i w xi, a_b = -w^2 xi, Omega = i w Theta.
#include "hydro/slender_body_qtf.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "hydro/dispersion.hpp"
#include "hydro/member_geometry.hpp"
#include "hydro/wave_field.hpp"

namespace fowt::hydro {

namespace {

using cd = std::complex<double>;
using Vec3c = Eigen::Vector3cd;
using Mat3c = Eigen::Matrix3cd;

/// Members crossing the SWL flatter than this (|q_z|) get no waterline terms: the change of wetted
/// length eta_r / |q_z| is then no longer small against the member (the strip model's own
/// horizontal-member-at-the-surface case).
constexpr double kMinPiercingSlope = 0.1;

const char* const kNames[kSlenderTermCount] = {
    "convective",         "axial_divergence", "rainey_rotation", "end_loads",    "surface_intersection",
    "relative_elevation", "waterline_wedge", "motion_gradient", "load_rotation"};

/// a x b for complex 3-vectors, without conjugation (Eigen's cross() conjugates complex results).
Vec3c cross(const Vec3c& a, const Vec3c& b) {
  return Vec3c(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x());
}

/// Re(a . conj(b)) / 2 for complex 3-vectors (no conjugation inside Eigen's dot: explicit).
double mean_dot(const Vec3c& a, const Vec3c& b) { return 0.5 * (a.cwiseProduct(b.conjugate())).sum().real(); }
/// Re(a conj(s)) / 2, vector a, scalar s.
Vec3 mean_vs(const Vec3c& a, cd s) { return 0.5 * (a * std::conj(s)).real(); }

/// First-order incident kinematics at a point.
struct Kin {
  Vec3c u = Vec3c::Zero();
  Mat3c grad = Mat3c::Zero();   ///< G_ij = d u_i / d x_j
  cd p = 0.0;                   ///< dynamic pressure
  Vec3c grad_p = Vec3c::Zero();
  cd eta = 0.0;                 ///< elevation above the point's (x, y)
};

struct Wave {
  double omega = 0.0, k = 0.0, cb = 1.0, sb = 0.0;
  double h = 1.0, level = 0.0, rho = 1025.0, g = 9.80665;

  Kin at(const Vec3& r) const {
    Kin s;
    s.eta = std::polar(1.0, -k * (cb * r.x() + sb * r.y()));
    const double z = r.z() - level;
    if (z > 1e-9 || z < -h) return s;
    // Overflow-safe depth ratios (as WaveField::ratios).
    const double e1 = std::exp(k * z), e2 = std::exp(-k * z - 2.0 * k * h), em = std::exp(-2.0 * k * h);
    const double C = (e1 + e2) / (1.0 - em), S = (e1 - e2) / (1.0 - em);
    const double Cc = (e1 + e2) / (1.0 + em), Sc = (e1 - e2) / (1.0 + em);
    const cd E = s.eta, I(0.0, 1.0);
    s.u = Vec3c(omega * C * cb * E, omega * C * sb * E, I * omega * S * E);
    const cd dx = -I * k * cb, dy = -I * k * sb;
    const cd uh = omega * C * E, duh_dz = omega * k * S * E;
    s.grad << uh * cb * dx, uh * cb * dy, duh_dz * cb,  //
        uh * sb * dx, uh * sb * dy, duh_dz * sb,        //
        s.u.z() * dx, s.u.z() * dy, I * omega * k * C * E;
    s.p = rho * g * Cc * E;
    s.grad_p = Vec3c(s.p * dx, s.p * dy, rho * g * k * Sc * E);
    return s;
  }
};

/// Sum over the section axes of c_j [ (e_j . v) (theta x e_j) + ((theta x e_j) . v) e_j ]: the first-
/// order change of P = sum c_j e_j e_j^T under the rotation theta, applied to v (both complex).
Vec3c rotated_projection(const Vec3& e1, double c1, const Vec3& e2, double c2, const Vec3c& th, const Vec3c& v) {
  Vec3c out = Vec3c::Zero();
  const Vec3 e[2] = {e1, e2};
  const double c[2] = {c1, c2};
  for (int j = 0; j < 2; ++j) {
    const Vec3c ej = e[j].cast<cd>();
    const Vec3c dej = cross(th, ej);
    out += c[j] * ((ej.cwiseProduct(v).sum()) * dej + (dej.cwiseProduct(v).sum()) * ej);
  }
  return out;
}

}  // namespace

const char* slender_term_name(SlenderTerm t) { return kNames[static_cast<int>(t)]; }

bool slender_term_from_name(const std::string& name, SlenderTerm& t) {
  for (int i = 0; i < kSlenderTermCount; ++i)
    if (name == kNames[i]) {
      t = static_cast<SlenderTerm>(i);
      return true;
    }
  return false;
}

SlenderBodyDrift::SlenderBodyDrift(const HullDefinition& hull, const SeaEnvironment& env, const RigidMotion& pose)
    : env_(env), ref_(pose.position_m) {
  if (!(env_.density_kgm3 > 0.0) || !(env_.depth_m > 0.0) || !(env_.gravity_ms2 > 0.0))
    throw InputError("slender-body drift: sea density, depth and gravity must be > 0");
  const double rho = env_.density_kgm3, level = env_.mean_level_m;
  for (std::size_t i = 0; i < hull.members.size(); ++i) {
    const MemberDefinition& d = hull.members[i];
    const double L = (d.end_b_m - d.end_a_m).norm();
    const bool circ = d.shape == MemberShape::circular;
    if (!(L > 1e-9) || !(d.strip_length_m > 0.0) || (circ ? !(d.diameter_m > 0.0) : !(d.width_m > 0.0 && d.height_m > 0.0)))
      throw InputError("slender-body drift: hull.members[" + std::to_string(i) + "] (" + d.name +
                       "): needs distinct ends, a positive size and strip length");
    Member m;
    const Vec3 a = pose.position_m + pose.orientation * d.end_a_m;
    const Vec3 t_body = (d.end_b_m - d.end_a_m) / L;
    Vec3 e1b, e2b;
    section_axes(t_body, d.spin_rad, e1b, e2b);
    m.q = pose.orientation * t_body;
    m.e1 = pose.orientation * e1b;
    m.e2 = pose.orientation * e2b;
    MemberGeometry g;
    g.shape = d.shape;
    g.radius_m = 0.5 * d.diameter_m;
    g.width_m = d.width_m;
    g.height_m = d.height_m;
    m.area = g.section_area_m2();
    m.radius = g.radius_m;
    m.maccamy_fuchs = d.maccamy_fuchs && circ;
    m.flooded = d.flooded;
    // Coefficients as hydro::Hull's (hull.cpp): the same first-order model.
    const double cp = d.flooded ? 0.0 : d.cp;
    if (circ) {
      m.cm1 = m.cm2 = m.maccamy_fuchs ? 2.0 : cp + d.ca;
      m.ca1 = m.ca2 = d.ca;
    } else {
      m.cm1 = cp + d.ca;
      m.cm2 = cp + d.ca_z;
      m.ca1 = d.ca;
      m.ca2 = d.ca_z;
    }
    // Wet interval below the SWL.
    const double tz = m.q.z();
    double w0 = 0.0, w1 = L;
    if (std::abs(tz) < 1e-12) {
      if (a.z() >= level) w1 = 0.0;
    } else {
      const double s = std::clamp((level - a.z()) / tz, 0.0, L);
      if (tz > 0.0) w1 = s;
      else w0 = s;
    }
    const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(L / d.strip_length_m - 1e-9)));
    for (std::size_t j = 0; j < n; ++j) {
      const double lo = std::max(L * j / n, w0), hi = std::min(L * (j + 1) / n, w1);
      if (hi > lo) m.strips.push_back({a + 0.5 * (lo + hi) * m.q, hi - lo});
    }
    for (int e = 0; e < 2; ++e) {
      const double s = e == 0 ? 0.0 : L;
      const Vec3 r = a + s * m.q;
      if (!(r.z() < level)) continue;
      const MemberEnd& me = e == 0 ? d.end_a : d.end_b;
      const double r_end = me.plate_diameter_m > 0.0 ? 0.5 * me.plate_diameter_m : circ ? g.radius_m : std::sqrt(m.area / kPi);
      m.ends.push_back({r, e == 0 ? 1.0 : -1.0, cp * m.area, me.ca_axial * rho * (2.0 / 3.0) * kPi * r_end * r_end * r_end});
    }
    if (std::abs(tz) >= kMinPiercingSlope && (a.z() - level) * (a.z() + L * tz - level) < 0.0) {
      m.pierces = true;
      m.waterline = a + (level - a.z()) / tz * m.q;
    }
    members_.push_back(std::move(m));
  }
}

namespace {

/// The incident wave of unit amplitude, frequency `omega` [rad/s], towards `heading` [rad].
Wave incident_wave(double omega, double heading, const SeaEnvironment& env) {
  Wave w;
  w.omega = omega;
  w.h = env.column_m();
  w.k = wavenumber(omega, w.h, env.gravity_ms2);
  w.cb = std::cos(heading);
  w.sb = std::sin(heading);
  w.level = env.mean_level_m;
  w.rho = env.density_kgm3;
  w.g = env.gravity_ms2;
  return w;
}

/// The MacCamy-Fuchs factor of a circular member of `radius` [m] in the wave `w` towards `heading`.
cd maccamy_fuchs_factor(const Wave& w, double heading, const SeaEnvironment& env, double radius) {
  WaveComponent c;
  c.amplitude_m = 1.0;
  c.omega_rads = w.omega;
  c.wavenumber_radm = w.k;
  c.direction_rad = heading;
  return WaveField({c}, env, Stretching::none).maccamy_fuchs_factors(radius)[0];
}

/// The body's first-order motion per unit wave amplitude: X, Theta of the reference point, Omega =
/// i w Theta and its cross-product matrix [Omega x].
struct BodyMotion {
  Vec3 ref = Vec3::Zero();
  Vec3c X = Vec3c::Zero(), Th = Vec3c::Zero(), Om = Vec3c::Zero();
  Mat3c skew_om = Mat3c::Zero();
  /// The displacement xi at r.
  Vec3c xi_at(const Vec3& r) const { return X + cross(Th, (r - ref).cast<cd>()); }
};

/// `rao` null: a fixed body.
BodyMotion body_motion(double omega, const Vec6c* rao, const Vec3& ref) {
  const cd I(0.0, 1.0);
  BodyMotion b;
  b.ref = ref;
  b.X = rao ? Vec3c(rao->head<3>()) : Vec3c::Zero();
  b.Th = rao ? Vec3c(rao->tail<3>()) : Vec3c::Zero();
  b.Om = I * omega * b.Th;
  b.skew_om << 0.0, -b.Om.z(), b.Om.y(), b.Om.z(), 0.0, -b.Om.x(), -b.Om.y(), b.Om.x(), 0.0;
  return b;
}

/// The loads of each term, summed as force and moment about the reference point.
struct TermSums {
  SlenderTermLoads& out;
  const BodyMotion& body;
  void add(SlenderTerm t, const Vec3& r, const Vec3& f) {
    Vec6& o = out[static_cast<std::size_t>(t)];
    o.head<3>() += f;
    o.tail<3>() += (r - body.ref).cross(f);
  }
  // The lever arm of a first-order load turning with the body: mean of (theta x r) x F.
  void lever(const Vec3& r, const Vec3c& F1) {
    const Vec3c arm = cross(body.Th, (r - body.ref).cast<cd>());
    const Vec3c m = cross(arm, F1.conjugate());
    out[static_cast<std::size_t>(SlenderTerm::load_rotation)].tail<3>() += 0.5 * m.real();
  }
};

/// A member as its loads see it: axis q, section axes and coefficients, the projections normal to
/// the axis (Pn), of inertia (Pm) and of added mass (Pa), and the MacCamy-Fuchs factor at this
/// frequency (1 if the member has none).
struct MemberFrame {
  Vec3 q = Vec3::Zero(), e1 = Vec3::Zero(), e2 = Vec3::Zero();
  double area = 0.0, cm1 = 0.0, cm2 = 0.0, ca1 = 0.0, ca2 = 0.0;
  bool flooded = false;
  cd mcf = 1.0;
  Mat3 Pn = Mat3::Zero(), Pm = Mat3::Zero(), Pa = Mat3::Zero();
  Vec3c qc = Vec3c::Zero();
  // The incident acceleration and its gradient as the member's first-order inertia load sees
  // them: MacCamy-Fuchs factor on the horizontal components.
  Vec3c mcf_rows(Vec3c v) const {
    v.x() *= mcf;
    v.y() *= mcf;
    return v;
  }
};

MemberFrame with_projections(MemberFrame f) {
  f.Pn = Mat3::Identity() - f.q * f.q.transpose();
  f.Pm = f.cm1 * f.e1 * f.e1.transpose() + f.cm2 * f.e2 * f.e2.transpose();
  f.Pa = f.ca1 * f.e1 * f.e1.transpose() + f.ca2 * f.e2 * f.e2.transpose();
  f.qc = f.q.cast<cd>();
  return f;
}

/// The terms on the strip at `r` of wet length `length` [m].
void add_strip_terms(const Wave& w, const BodyMotion& body, const MemberFrame& m, const Vec3& r, double length,
                     TermSums& sums) {
  const double rho = w.rho, omega = w.omega;
  const cd I(0.0, 1.0);
  const Mat3& Pn = m.Pn;
  const Mat3& Pm = m.Pm;
  const Mat3& Pa = m.Pa;
  const Vec3c& qc = m.qc;
  const Kin k = w.at(r);
  const double V = m.area * length;
  const Vec3c xi = body.xi_at(r), v = I * omega * xi, ab = -omega * omega * xi;
  const Vec3c urel = k.u - v;
  const Vec3c ur = Pn.cast<cd>() * urel;
  const cd wr = qc.cwiseProduct(urel).sum();
  // convective
  sums.add(SlenderTerm::convective, r, rho * V * Pm * (0.5 * (k.grad * k.u.conjugate()).real()));
  // axial divergence
  const cd div = qc.cwiseProduct(k.grad * qc).sum();
  sums.add(SlenderTerm::axial_divergence, r, rho * V * Pa * mean_vs(ur, div));
  // Rainey's body-rotation terms (the second line vanishes for equal Ca in both axes).
  const Mat3c Vm = k.grad + body.skew_om;
  const Vec3c Pa_ur = Pa.cast<cd>() * ur;
  Vec3 fr = -2.0 * rho * V * Pa * mean_vs(cross(body.Om, qc), wr);
  fr += rho * V * (Pn * (0.5 * (Vm * Pa_ur.conjugate()).real()) - Pa * (0.5 * (Vm * ur.conjugate()).real()));
  sums.add(SlenderTerm::rainey_rotation, r, fr);
  // motion in the gradient of the first-order inertia load
  const Mat3c Ga = I * omega * k.grad;
  sums.add(SlenderTerm::motion_gradient, r, rho * V * Pm * (0.5 * (m.mcf_rows(Ga * xi.conjugate()))).real());
  // rotation of the first-order strip load with the body
  const Vec3c a1 = m.mcf_rows(I * omega * k.u);
  const Vec3c f1 = rho * V * (Pm.cast<cd>() * a1 - Pa.cast<cd>() * ab);
  const Vec3c drot = rho * V *
                     (rotated_projection(m.e1, m.cm1, m.e2, m.cm2, body.Th, a1.conjugate()) -
                      rotated_projection(m.e1, m.ca1, m.e2, m.ca2, body.Th, ab.conjugate()));
  sums.add(SlenderTerm::load_rotation, r, 0.5 * drot.real());
  sums.lever(r, f1);
}

/// The terms on the submerged end at `r`: `sign` +1 at end a, -1 at end b; `fk_area` Cp A [m^2];
/// `added_mass` the axial end added mass [kg].
void add_end_terms(const Wave& w, const BodyMotion& body, const MemberFrame& m, const Vec3& r, double sign,
                   double fk_area, double added_mass, TermSums& sums) {
  const double rho = w.rho, omega = w.omega;
  const cd I(0.0, 1.0);
  const Mat3& Pn = m.Pn;
  const Mat3& Pa = m.Pa;
  const Vec3c& qc = m.qc;
  const Kin k = w.at(r);
  const Vec3c xi = body.xi_at(r), v = I * omega * xi, ab = -omega * omega * xi;
  const Vec3c urel = k.u - v;
  const Vec3c ur = Pn.cast<cd>() * urel;
  const cd wr = qc.cwiseProduct(urel).sum();
  const Vec3c a = I * omega * k.u;
  // convective: quadratic incident pressure on the end, end added mass's (u.grad)u
  const double p2 = -0.5 * rho * mean_dot(k.u, k.u);
  const double conv_ax = 0.5 * (qc.cwiseProduct(k.grad * k.u.conjugate()).sum()).real();
  sums.add(SlenderTerm::convective, r, (sign * fk_area * p2 + added_mass * conv_ax) * m.q);
  // Rainey's end loads: cross-flow suction, axial momentum flux of the added-mass flow
  const double suction = -0.5 * rho * mean_dot(ur, Pa.cast<cd>() * ur);
  sums.add(SlenderTerm::end_loads, r, sign * m.area * suction * m.q + sign * rho * m.area * Pa * mean_vs(ur, wr));
  // end pressure and end added mass at the displaced end
  const double dp = 0.5 * (k.grad_p.cwiseProduct(xi.conjugate()).sum()).real();
  const double da = 0.5 * (qc.cwiseProduct(I * omega * k.grad * xi.conjugate()).sum()).real();
  sums.add(SlenderTerm::motion_gradient, r, (sign * fk_area * dp + added_mass * da) * m.q);
  // rotation of the end loads with the axis
  const Vec3c dq = cross(body.Th, qc);
  const cd arel = qc.cwiseProduct(a - ab).sum();
  Vec3 fr = sign * fk_area * mean_vs(dq, k.p);
  fr += added_mass * (mean_vs(dq, arel) + 0.5 * (dq.cwiseProduct((a - ab).conjugate()).sum()).real() * m.q);
  sums.add(SlenderTerm::load_rotation, r, fr);
  sums.lever(r, (sign * fk_area * k.p + added_mass * arel) * qc);
}

/// The terms at the member's SWL crossing `r` (members piercing the surface).
void add_waterline_terms(const Wave& w, const BodyMotion& body, const MemberFrame& m, const Vec3& r,
                         TermSums& sums) {
  const double rho = w.rho, g = w.g, omega = w.omega;
  const cd I(0.0, 1.0);
  const Mat3& Pn = m.Pn;
  const Mat3& Pm = m.Pm;
  const Mat3& Pa = m.Pa;
  const Vec3c& qc = m.qc;
  const Kin k = w.at(r);
  const Vec3c xi = body.xi_at(r), v = I * omega * xi, ab = -omega * omega * xi;
  const double qz = std::abs(m.q.z());
  const cd dL = (k.eta - xi.z()) / qz;
  const Vec3 zn = Pn * Vec3::UnitZ();
  const Vec3c a1 = m.mcf_rows(I * omega * k.u);
  const Vec3c f1 = m.area * rho * (Pm.cast<cd>() * a1 - Pa.cast<cd>() * ab);
  sums.add(SlenderTerm::relative_elevation, r, mean_vs(f1, dL));
  // The dynamic pressure rho g z_c on the wedge between the waterline cut (horizontal, through
  // the crossing at height z_c) and the section normal to the axis there: the load
  // rho g z_c A z_n / |q_z|, z_n = z - q_z q; second order: the elevation at the displaced
  // crossing times the mean geometry, the elevation times the turned geometry.
  if (!m.flooded) {
    const Vec3c dq = cross(body.Th, qc);
    const cd dqz = dq.z();
    const double sz = m.q.z() > 0.0 ? 1.0 : -1.0;
    const Vec3c dzn = -dqz * qc - m.q.z() * dq;                                // d(z_n)
    const Vec3c dgeo = dzn / qz - (sz * dqz / (qz * qz)) * zn.cast<cd>();      // d(z_n / |q_z|)
    const Vec3c shift = xi + (dL * sz) * qc;                                   // crossing's displacement
    const cd grad_eta_dot = -I * w.k * k.eta * (w.cb * std::conj(shift.x()) + w.sb * std::conj(shift.y()));
    const Vec3 fw = rho * g * m.area * (mean_vs(dgeo, k.eta) + 0.5 * grad_eta_dot.real() * zn / qz);
    sums.add(SlenderTerm::waterline_wedge, r, fw);
  }
  const Vec3c ur = Pn.cast<cd>() * (k.u - v);
  const Vec3c Pa_ur = Pa.cast<cd>() * ur;
  const Vec3 W = rho * m.area / qz * (mean_vs(Pa_ur, ur.z()) - 0.5 * mean_dot(ur, Pa_ur) * zn);
  sums.add(SlenderTerm::surface_intersection, r, W);
}

}  // namespace

SlenderTermLoads SlenderBodyDrift::mean_load_terms(double omega, double heading, const Vec6c* rao) const {
  SlenderTermLoads out;
  for (Vec6& v : out) v.setZero();
  if (!(omega > 0.0)) return out;
  const Wave w = incident_wave(omega, heading, env_);
  const BodyMotion body = body_motion(omega, rao, ref_);
  TermSums sums{out, body};
  for (const Member& m : members_) {
    const cd mcf = m.maccamy_fuchs ? maccamy_fuchs_factor(w, heading, env_, m.radius) : cd(1.0);
    const MemberFrame f = with_projections({.q = m.q, .e1 = m.e1, .e2 = m.e2, .area = m.area, .cm1 = m.cm1,
                                            .cm2 = m.cm2, .ca1 = m.ca1, .ca2 = m.ca2, .flooded = m.flooded, .mcf = mcf});
    for (const Strip& s : m.strips) add_strip_terms(w, body, f, s.r, s.length, sums);
    for (const End& e : m.ends) add_end_terms(w, body, f, e.r, e.sign, e.fk_area, e.added_mass, sums);
    if (m.pierces) add_waterline_terms(w, body, f, m.waterline, sums);
  }
  return out;
}

Vec6 SlenderBodyDrift::mean_load(double omega, double heading, const Vec6c* rao, const SlenderTermSet& terms) const {
  const SlenderTermLoads t = mean_load_terms(omega, heading, rao);
  Vec6 s = Vec6::Zero();
  for (int i = 0; i < kSlenderTermCount; ++i)
    if (terms.on[static_cast<std::size_t>(i)]) s += t[static_cast<std::size_t>(i)];
  return s;
}

DriftCoefficients::Heading SlenderBodyDrift::coefficients(double heading, const std::vector<double>& omegas,
                                                          const std::vector<Vec6c>& raos,
                                                          const SlenderTermSet& terms) const {
  if (!raos.empty() && raos.size() != omegas.size())
    throw InputError("slender-body drift: " + std::to_string(raos.size()) + " motion RAOs for " +
                     std::to_string(omegas.size()) + " frequencies, expected one per frequency");
  DriftCoefficients::Heading h;
  h.direction_rad = heading;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    if (!(omegas[i] > 0.0) || (i > 0 && !(omegas[i] > omegas[i - 1])))
      throw InputError("slender-body drift: frequencies must be > 0 and ascending");
    h.omega_rads.push_back(omegas[i]);
    h.coefficient.push_back(mean_load(omegas[i], heading, raos.empty() ? nullptr : &raos[i], terms));
  }
  return h;
}

}  // namespace fowt::hydro
