/// \file Hull: construction and validation, strips, Morison loads (evaluate), cache points, added mass.
///
/// Morison strip theory on each wet strip of length ds at its instantaneous centre (body pose
/// applied), relative velocity u_r = ramp (u_wave + u_current) - v_strip, incident acceleration
/// a_w = ramp a_wave, axis t, both in the global frame:
///   circular:    drag     dF = 1/2 rho Cd D |u_r,n| u_r,n ds
///                inertia  dF = rho (Cp + Ca) A a_w,n ds           (MacCamy-Fuchs: rho 2 A a_MF,n ds)
///                added mass tensor rho Ca A ds (I - t t^T)         (into out.added_mass, not a force)
///                centripetal reaction -rho Ca A ds (I - t t^T) (w x (w x r))  (into `inertia`, see below)
///   rectangular: per section axis e1 (local y), e2 (local z), each with its own coefficient:
///                drag dF = 1/2 rho Cd_y H |u_1| u_1 e1 + 1/2 rho Cd_z W |u_2| u_2 e2 (projected
///                dimension normal to the flow component: height H for flow along y, width W along z);
///                inertia rho (Cp + Ca_y) W H a_1 e1 + rho (Cp + Ca_z) W H a_2 e2; added mass
///                rho Ca_y W H e1 e1^T + rho Ca_z W H e2 e2^T: the reference area of Ca is the
///                section area W H for both axes.
/// Ends (times their section's wet fraction): axial drag 1/2 rho Cd_ax A_end |u_ax| u_ax t with A_end the plate
/// area (or the section area without a plate); axial added mass ca_ax rho (2/3) pi R_end^3 t t^T;
/// Froude-Krylov end pressure Cp p_dyn A_section along the inward normal (+t at end a, -t at end b).
/// Added-mass reaction: a strip at r from the reference point accelerates by a0 + alpha x r +
/// w x (w x r). The first two are linear in the body's acceleration and go to the mass side as
/// out.added_mass; the third depends on the rate only, so its reaction -A_strip w x (w x r) is a
/// load, carried in the member's `inertia` (as HydroDyn's Morison added mass, which takes the node's
/// full acceleration from the structure). Quadratic in the rates: in the mean drift, and nothing at
/// first order.
/// A heave plate is taken as zero-thickness: its lower face (A_plate) and the annulus on its upper
/// face (A_plate - A_member) see the same pressure, so the net end-pressure area is the member's own
/// section; the plate itself contributes its axial drag and added mass. Flooded members: no
/// Froude-Krylov (Cp = 0, no end pressure) and no buoyancy; Ca and drag still act.
/// Wetting: the instantaneous surface z = SWL + ramp eta (eta at the member's waterline point; with
/// the exact field the axis crossing is refined by Newton-Raphson with a secant slope on the axis
/// parameter). A strip carries its wet volume's share of its loads at its wet part's centre
/// (hydro/strip_wetting.hpp): a vertical member is cut along its axis, a horizontal or inclined one
/// is wet section by section (partly wet sections near the surface), an end by its section's wet
/// fraction. With the cache, kinematics are still read at the cache point, the full strip's centre.
#include "hydro/hull.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "hydro/strip_wetting.hpp"

namespace fowt::hydro {
namespace {

/// point_motion's position and velocity of the body-fixed point at body-frame offset r_body (the
/// same operations, so the same values); the acceleration, which the loads do not read, is left zero.
inline PointMotion point_velocity(const RigidMotion& b, const Vec3& r_body) {
  const Vec3 r = b.orientation * r_body;
  const Vec3 w_x_r = b.omega_rads.cross(r);
  return {b.position_m + r, b.velocity_ms + w_x_r, Vec3::Zero()};
}

/// A += added mass of the point mass tensor `m` at offset r (global): F = -m (a0 + alpha x r),
/// M = r x F, i.e. [[m, -m [r]x], [[r]x m, -[r]x m [r]x]] with F = -A [a0; alpha].
inline void add_point_mass(Mat6& A, const Mat3& m, const Vec3& r) {
  const Mat3 s = skew(r);
  const Mat3 ms = m * s;
  A.block<3, 3>(0, 0) += m;
  A.block<3, 3>(0, 3) -= ms;
  A.block<3, 3>(3, 0) += s * m;
  A.block<3, 3>(3, 3) -= s * ms;
}

/// The strips of one member, whose point-mass tensors are all w_j M (one M per member), gathered
/// as moments of their offsets: W = sum w, S1 = sum w r, S2 = sum w r r^T. `add_to` adds what
/// add_point_mass would for each strip: [[W M, -M [S1]x], [[S1]x M, -sum w [r]x M [r]x]], the last
/// block (sum w [r]x M [r]x)_ij = e_iak e_lbj M_kl S2_ab (e: the Levi-Civita symbol).
struct StripMassMoments {
  double W = 0.0;
  Vec3 S1 = Vec3::Zero();
  Mat3 S2 = Mat3::Zero();
  void add(double w, const Vec3& r) {
    W += w;
    S1 += w * r;
    S2.noalias() += (w * r) * r.transpose();
  }
  void add_to(Mat6& A, const Mat3& M) const {
    if (W == 0.0) return;
    const Mat3 s = skew(S1);
    A.block<3, 3>(0, 0) += W * M;
    A.block<3, 3>(0, 3) -= M * s;
    A.block<3, 3>(3, 0) += s * M;
    // e_iak non-zero for (a, k) = (i+1, i+2) with +1 and (i+2, i+1) with -1 (indices mod 3).
    for (int i = 0; i < 3; ++i) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
      for (int j = 0; j < 3; ++j) {
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        // e_lbj non-zero for (l, b) = (j+1, j+2) with +1 and (j+2, j+1) with -1.
        const double v = M(i2, j1) * S2(i1, j2) - M(i2, j2) * S2(i1, j1) - M(i1, j1) * S2(i2, j2) +
                         M(i1, j2) * S2(i2, j1);
        A(3 + i, 3 + j) -= v;
      }
    }
  }
};

}  // namespace

/// A strip's transverse added-mass tensor per unit length at its placed geometry: rho Ca A (I - t t^T)
/// circular, rho Ca_y W H e1 e1^T + rho Ca_z W H e2 e2^T rectangular.
Mat3 Hull::unit_added_mass(const MemberData& m, const MemberGeometry& g) {
  return g.shape == MemberShape::circular
             ? Mat3(m.amass1 * (Mat3::Identity() - g.t * g.t.transpose()))
             : Mat3(m.amass1 * g.e1 * g.e1.transpose() + m.amass2 * g.e2 * g.e2.transpose());
}

namespace {

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

Hull::Hull(HullDefinition def, SeaEnvironment env) : def_(std::move(def)), env_(env) {
  ErrorList errs;
  if (!(env_.density_kgm3 > 0.0)) errs.add("sea.density: must be > 0, got " + fmt(env_.density_kgm3));
  if (!(env_.depth_m > 0.0)) errs.add("sea.depth: must be > 0, got " + fmt(env_.depth_m));
  const double rho = env_.density_kgm3;
  for (std::size_t i = 0; i < def_.members.size(); ++i) {
    const MemberDefinition& d = def_.members[i];
    const std::string where = "hull.members[" + std::to_string(i) + "] (" + d.name + "): ";
    const std::size_t n_err = errs.size();
    auto positive = [&](double v, const char* what) {
      if (!(v > 0.0)) errs.add(where + what + " must be > 0, got " + fmt(v));
    };
    auto non_negative = [&](double v, const char* what) {
      if (!(v >= 0.0)) errs.add(where + what + " must be >= 0, got " + fmt(v));
    };
    const bool circ = d.shape == MemberShape::circular;
    if (circ) {
      positive(d.diameter_m, "diameter");
    } else {
      positive(d.width_m, "width");
      positive(d.height_m, "height");
    }
    const double L = (d.end_b_m - d.end_a_m).norm();
    if (!(L > 1e-9)) errs.add(where + "end_a and end_b must be distinct points, got both at (" + fmt(d.end_a_m.x()) +
                              ", " + fmt(d.end_a_m.y()) + ", " + fmt(d.end_a_m.z()) + ")");
    positive(d.strip_length_m, "strip length");
    non_negative(d.cd, "cd");
    non_negative(d.ca, "ca");
    non_negative(d.cp, "cp");
    if (!circ) {
      non_negative(d.cd_z, "cd_z");
      non_negative(d.ca_z, "ca_z");
    }
    const double size = circ ? d.diameter_m : std::max(d.width_m, d.height_m);
    for (int e = 0; e < 2; ++e) {
      const MemberEnd& me = e == 0 ? d.end_a : d.end_b;
      const std::string en = e == 0 ? "end_a." : "end_b.";
      non_negative(me.cd_axial, (en + "cd_axial").c_str());
      non_negative(me.ca_axial, (en + "ca_axial").c_str());
      if (me.plate_diameter_m != 0.0 && !(me.plate_diameter_m >= size))
        errs.add(where + en + "plate diameter must be 0 (no plate) or >= the member's " +
                 (circ ? "diameter " : "larger side ") + fmt(size) + ", got " + fmt(me.plate_diameter_m));
    }
    const double zmin = std::min(d.end_a_m.z(), d.end_b_m.z());
    if (zmin < -env_.depth_m)
      errs.add(where + "lies below the seabed: lowest end at z = " + fmt(zmin) + " m, seabed at z = " +
               fmt(-env_.depth_m) + " m");
    if (d.maccamy_fuchs && !circ) errs.add(where + "maccamy_fuchs needs a circular section");
    if (errs.size() != n_err) continue;

    MemberData m;
    m.body.shape = d.shape;
    m.body.a_m = d.end_a_m;
    m.body.t = (d.end_b_m - d.end_a_m) / L;
    m.body.length_m = L;
    m.body.radius_m = 0.5 * d.diameter_m;
    m.body.width_m = d.width_m;
    m.body.height_m = d.height_m;
    section_axes(m.body.t, d.spin_rad, m.body.e1, m.body.e2);
    // A member the potential flow covers keeps its drag only: no buoyancy and no Froude-Krylov on
    // its volume (as a flooded one), and no added mass or diffraction.
    const bool pf = d.potential_flow;
    m.maccamy_fuchs = d.maccamy_fuchs && !pf;
    m.flooded = d.flooded || pf;
    const double A = m.body.section_area_m2();
    const double cp = m.flooded ? 0.0 : d.cp;
    const double ca = pf ? 0.0 : d.ca, ca_z = pf ? 0.0 : d.ca_z;
    if (circ) {
      m.drag1 = m.drag2 = 0.5 * rho * d.cd * d.diameter_m;
      m.inertia1 = m.inertia2 = m.maccamy_fuchs ? rho * 2.0 * A : rho * (cp + ca) * A;
      m.amass1 = m.amass2 = rho * ca * A;
    } else {
      m.drag1 = 0.5 * rho * d.cd * d.height_m;
      m.drag2 = 0.5 * rho * d.cd_z * d.width_m;
      m.inertia1 = rho * (cp + ca) * A;
      m.inertia2 = rho * (cp + ca_z) * A;
      m.amass1 = rho * ca * A;
      m.amass2 = rho * ca_z * A;
    }
    for (int e = 0; e < 2; ++e) {
      const MemberEnd& me = e == 0 ? d.end_a : d.end_b;
      const double r_end = me.plate_diameter_m > 0.0 ? 0.5 * me.plate_diameter_m
                           : circ                    ? m.body.radius_m
                                                     : std::sqrt(A / kPi);
      const double a_end = me.plate_diameter_m > 0.0 ? kPi * r_end * r_end : A;
      m.end[e].drag_coeff = 0.5 * rho * me.cd_axial * a_end;
      m.end[e].added_mass = (pf ? 0.0 : me.ca_axial) * rho * (2.0 / 3.0) * kPi * r_end * r_end * r_end;
      m.end[e].fk_area_m2 = cp * A;
    }
    // Waterline point: the axis at SWL at the reference pose, else the mid-point.
    const double tz = m.body.t.z();
    const double s_wl = std::abs(tz) > 1e-12 ? (env_.mean_level_m - m.body.a_m.z()) / tz : -1.0;
    m.waterline_body_m = m.body.a_m + ((s_wl >= 0.0 && s_wl <= L) ? s_wl : 0.5 * L) * m.body.t;
    // The crossing is refined only where it is well defined: on a member that pierces the SWL at
    // least 30 deg from the horizontal. On a near-horizontal pontoon or brace the axis's crossing
    // of a wave runs far along (and off) the member as it tilts by a fraction of a degree, and
    // the level there jumps as the crossing leaves the member: such members take the elevation
    // at their waterline point, as with the cache.
    m.refine_waterline = s_wl >= 0.0 && s_wl <= L && std::abs(tz) >= 0.5;
    const std::size_t n = static_cast<std::size_t>(std::ceil(L / d.strip_length_m - 1e-9));
    m.first_strip = strips_.size();
    m.n_strips = std::max<std::size_t>(1, n);
    for (std::size_t j = 0; j < m.n_strips; ++j)
      strips_.add(members_.size(), L * j / m.n_strips, L * (j + 1) / m.n_strips);
    members_.push_back(m);
  }
  errs.throw_if_any();
  // Linear hydrostatics: buoyancy and stiffness of each member at the reference pose.
  const RigidMotion ref;
  for (std::size_t i = 0; i < members_.size(); ++i) {
    members_[i].f0 = to_vector(member_buoyancy(i, ref, env_.mean_level_m));
    members_[i].k0 = stiffness_only(ref, i, i + 1).stiffness;
  }
}

void Hull::StripTable::add(std::size_t m, double a, double b) {
  member.push_back(m);
  s0.push_back(a);
  s1.push_back(b);
  ds.push_back(b - a);
}

HullOutput Hull::make_output() const {
  HullOutput out;
  out.members.resize(members_.size());
  return out;
}

MemberGeometry Hull::placed(const MemberData& m, const RigidMotion& pose) const {
  MemberGeometry g = m.body;
  g.a_m = pose.position_m + pose.orientation * m.body.a_m;
  g.t = pose.orientation * m.body.t;
  g.e1 = pose.orientation * m.body.e1;
  g.e2 = pose.orientation * m.body.e2;
  return g;
}

Mat6 Hull::added_mass(const RigidMotion& pose, double level_m) const {
  Mat6 A = Mat6::Zero();
  for (const MemberData& m : members_) {
    const MemberGeometry g = placed(m, pose);
    double w0, w1;
    possibly_wet_interval(g, level_m, w0, w1);
    if (w1 <= w0) continue;
    StripMassMoments strips;
    for (std::size_t j = m.first_strip; j < m.first_strip + m.n_strips; ++j) {
      if (strips_.s1[j] <= w0 || strips_.s0[j] >= w1) continue;
      const StripWetting w = strip_wetting(g, level_m, strips_.s0[j], strips_.s1[j]);
      if (w.length_m <= 0.0) continue;
      strips.add(w.length_m, g.a_m + w.centre_s * g.t - pose.position_m);
    }
    strips.add_to(A, unit_added_mass(m, g));
    for (int e = 0; e < 2; ++e) {
      const double s = e == 0 ? 0.0 : g.length_m;
      if (m.end[e].added_mass == 0.0) continue;
      const double f = section_wet_fraction(g, level_m, s);
      if (f <= 0.0) continue;
      add_point_mass(A, f * m.end[e].added_mass * g.t * g.t.transpose(), g.a_m + s * g.t - pose.position_m);
    }
  }
  return A;
}

std::vector<CachePoint> Hull::cache_points(const RigidMotion& reference_pose) const {
  std::vector<CachePoint> pts(cache_point_count());
  const auto at = [&](const Vec3& r_body) { return Vec3(reference_pose.position_m + reference_pose.orientation * r_body); };
  for (std::size_t j = 0; j < strips_.size(); ++j) {
    const MemberData& m = members_[strips_.member[j]];
    pts[j].position_m = at(m.body.a_m + 0.5 * (strips_.s0[j] + strips_.s1[j]) * m.body.t);
    pts[j].maccamy_fuchs_radius_m = m.maccamy_fuchs ? m.body.radius_m : 0.0;
    pts[j].channels = CachePoint::kMotion;  // the strips' loads read the velocity and acceleration only
  }
  const std::size_t ns = strips_.size(), nm = members_.size();
  for (std::size_t i = 0; i < nm; ++i) {
    const MemberData& m = members_[i];
    pts[ns + 2 * i].position_m = at(m.body.a_m);
    pts[ns + 2 * i + 1].position_m = at(m.body.a_m + m.body.length_m * m.body.t);
    pts[ns + 2 * nm + i].position_m = at(m.waterline_body_m);
    // The ends' loads read the motion and the pressure; the waterline point, the elevation.
    pts[ns + 2 * i].channels = pts[ns + 2 * i + 1].channels = CachePoint::kMotion | CachePoint::kPressure;
    pts[ns + 2 * nm + i].channels = CachePoint::kElevation;
  }
  return pts;
}

struct Hull::EvalContext {
  double t_s;
  const RigidMotion& body;
  double ramp;
  const WaveKinematicsCache* cache;
  WaveKinematicsCache::Frame frame;  ///< the cache's look-up at t_s (cache set)
  const WaveField* field;  ///< the exact field when there is no cache
  bool waves_on;
  const CurrentProfile& current;
  bool current_on;
  Vec3 current_dir;
  bool rotating;  ///< the body turns: centripetal terms
  bool linear_hs;
  Vec6 dx;  ///< linear hydrostatics: the body's displacement
};

double Hull::member_level(const MemberData& m, const MemberGeometry& g, std::size_t im, const EvalContext& c) const {
  double level = env_.mean_level_m;
  if (!c.waves_on) return level;
  const double t_s = c.t_s, ramp = c.ramp;
  if (c.cache) return level + ramp * WaveKinematicsCache::elevation(c.frame, strips_.size() + 2 * members_.size() + im);
  const WaveField* field = c.field;
  const Vec3 p = c.body.position_m + c.body.orientation * m.waterline_body_m;
  level += ramp * field->elevation(t_s, p.x(), p.y());
  // Refine the axis/surface crossing: f(s) = z(s) - SWL - ramp eta(x(s), y(s)).
  const double tz = g.t.z();
  if (m.refine_waterline && std::abs(tz) > 1e-3) {
    double s0 = (level - g.a_m.z()) / tz;
    if (s0 >= -g.length_m && s0 <= 2.0 * g.length_m) {
      auto f = [&](double s) {
        const Vec3 q = g.a_m + s * g.t;
        return q.z() - env_.mean_level_m - ramp * field->elevation(t_s, q.x(), q.y());
      };
      double f0 = f(s0);
      double s1 = s0 - f0 / tz;
      for (int it = 0; it < 8 && std::abs(s1 - s0) > 1e-7; ++it) {
        const double f1 = f(s1);
        const double slope = (f1 - f0) / (s1 - s0);
        if (std::abs(slope) < 1e-9) break;
        s0 = s1;
        f0 = f1;
        s1 -= f1 / slope;
      }
      level = g.a_m.z() + s1 * tz;
    }
  }
  return level;
}

void Hull::member_flow_loads(const MemberData& m, const MemberGeometry& g, std::size_t im, double level,
                             const EvalContext& c, MemberLoads& ml, Mat6& added_mass) const {
  double w0, w1;
  possibly_wet_interval(g, level, w0, w1);
  if (!(w1 > w0)) return;
  const RigidMotion& body = c.body;
  const double t_s = c.t_s, ramp = c.ramp;
  const WaveKinematicsCache* cache = c.cache;
  const WaveField* field = c.field;
  const Vec3& w_b = body.omega_rads;
  const Mat3 unit_am = unit_added_mass(m, g);
  // A strip's centre lies on the axis, r(c) = r_a + c t from the reference point (c its axial
  // position, t = g.t), and moves with v(c) = v_a + c (w x t): the loads' moments and the added
  // mass's moments are linear or quadratic in c, so per strip only the drag (nonlinear in the
  // relative velocity) is formed, and the rest follows per member from sums over the wet strips
  // of ds, ds c, ds c^2, the incident acceleration ds a_w and ds c a_w, and the drag f and c f.
  const Vec3& t = g.t;
  const Vec3 r_a = body.orientation * m.body.a_m;
  const Vec3 p_a = body.position_m + r_a;
  const Vec3 v_a = body.velocity_ms + w_b.cross(r_a);
  const Vec3 w_x_t = w_b.cross(t);
  const bool circular = g.shape == MemberShape::circular;
  Vec3 f_d = Vec3::Zero(), cf_d = Vec3::Zero(), a0 = Vec3::Zero(), a1 = Vec3::Zero();
  double sw = 0.0, sc = 0.0, scc = 0.0;  // sums of ds, ds c, ds c^2
  const double margin = strip_wet_margin(g);  // strip_wetting's test, once per member
  for (std::size_t j = m.first_strip; j < m.first_strip + m.n_strips; ++j) {
    const double s0 = strips_.s0[j], s1 = strips_.s1[j];
    if (s1 <= w0 || s0 >= w1) continue;
    double ds, cs;
    if (strip_all_wet(g, margin, level, s0, s1)) {  // most strips: strip_wetting's answer
      ds = strips_.ds[j];
      cs = 0.5 * (s0 + s1);
    } else {
      const StripWetting w = strip_wetting(g, level, s0, s1);
      if (w.length_m <= 0.0) continue;
      ds = w.length_m;
      cs = w.centre_s;
    }
    Vec3 uw = Vec3::Zero(), aw = Vec3::Zero();
    if (cache) {
      const FluidKinematics k = WaveKinematicsCache::kinematics(c.frame, j);
      uw = k.velocity_ms;
      aw = k.acceleration_ms2;
    } else if (c.waves_on) {
      const Vec3 p = p_a + cs * t;
      const FluidKinematics k = field->kinematics(t_s, p);
      uw = k.velocity_ms;
      aw = m.maccamy_fuchs ? field->maccamy_fuchs_acceleration(t_s, p, m.body.radius_m) : k.acceleration_ms2;
    }
    if (c.current_on) uw += c.current.speed(p_a.z() + cs * t.z(), env_) * c.current_dir;
    const Vec3 ur = ramp * uw - (v_a + cs * w_x_t);
    Vec3 fd;
    if (circular) {
      const Vec3 un = ur - ur.dot(t) * t;
      fd = (m.drag1 * ds * un.norm()) * un;
    } else {
      const double u1 = ur.dot(g.e1), u2 = ur.dot(g.e2);
      fd = ds * (m.drag1 * std::abs(u1) * u1 * g.e1 + m.drag2 * std::abs(u2) * u2 * g.e2);
    }
    f_d += fd;
    cf_d += cs * fd;
    const double dsr = ds * ramp;
    a0 += dsr * aw;
    a1 += (dsr * cs) * aw;
    sw += ds;
    sc += ds * cs;
    scc += ds * cs * cs;
  }
  // The inertia per unit length is a linear map of the incident acceleration (normal to the axis
  // circular, per section axis rectangular).
  const auto inertia_of = [&](const Vec3& a) -> Vec3 {
    if (circular) return m.inertia1 * (a - a.dot(t) * t);
    return m.inertia1 * a.dot(g.e1) * g.e1 + m.inertia2 * a.dot(g.e2) * g.e2;
  };
  const Vec3 fi0 = inertia_of(a0), fi1 = inertia_of(a1);
  Vec3 f_drag = f_d, m_drag = r_a.cross(f_d) + t.cross(cf_d);
  Vec3 f_in = fi0, m_in = r_a.cross(fi0) + t.cross(fi1);
  if ((m.amass1 != 0.0 || m.amass2 != 0.0) && sw > 0.0) {
    // sum ds r = sw r_a + sc t; sum ds r r^T likewise.
    StripMassMoments strip_mass;
    strip_mass.W = sw;
    strip_mass.S1 = sw * r_a + sc * t;
    const Mat3 at = r_a * t.transpose();
    strip_mass.S2 = sw * (r_a * r_a.transpose()) + sc * (at + at.transpose()) + scc * (t * t.transpose());
    strip_mass.add_to(added_mass, unit_am);
    if (c.rotating) {
      // The reaction to the centripetal acceleration, -ds A w x (w x r) per strip: with
      // w x (w x x) = Om x, Om = w w^T - |w|^2 I, and Q = A Om, the force -Q sum ds r and the
      // moment -sum ds r x Q r.
      const Mat3 Q = unit_am * (w_b * w_b.transpose() - w_b.squaredNorm() * Mat3::Identity());
      const Vec3 qa = Q * r_a, qt = Q * t;
      f_in -= Q * strip_mass.S1;
      m_in -= sw * r_a.cross(qa) + sc * (r_a.cross(qt) + t.cross(qa)) + scc * t.cross(qt);
    }
  }
  ml.drag = {f_drag, m_drag};
  ml.inertia = {f_in, m_in};
  end_flow_loads(m, g, im, level, c, ml, added_mass);  // adds the ends' drag and inertia
}

void Hull::end_flow_loads(const MemberData& m, const MemberGeometry& g, std::size_t im, double level, const EvalContext& c,
                          MemberLoads& ml, Mat6& added_mass) const {
  const RigidMotion& body = c.body;
  const double t_s = c.t_s, ramp = c.ramp;
  const WaveKinematicsCache* cache = c.cache;
  const WaveField* field = c.field;
  const Vec3& w_b = body.omega_rads;
  const std::size_t ns = strips_.size();
  Vec3 f_drag = ml.drag.force_N, m_drag = ml.drag.moment_Nm, f_in = ml.inertia.force_N, m_in = ml.inertia.moment_Nm;
  for (int e = 0; e < 2; ++e) {
    const double s = e == 0 ? 0.0 : g.length_m;
    const EndData& ed = m.end[e];
    if (ed.drag_coeff == 0.0 && ed.added_mass == 0.0 && ed.fk_area_m2 == 0.0) continue;
    const double wet = section_wet_fraction(g, level, s);  // of the end's section
    if (wet <= 0.0) continue;
    const PointMotion pm = point_velocity(body, m.body.a_m + s * m.body.t);
    FluidKinematics k;
    if (cache) {
      k = WaveKinematicsCache::kinematics(c.frame, ns + 2 * im + e);
    } else if (c.waves_on) {
      k = field->kinematics(t_s, pm.position_m);
    }
    Vec3 uw = k.velocity_ms;
    if (c.current_on) uw += c.current.speed(pm.position_m.z(), env_) * c.current_dir;
    const double uax = (ramp * uw - pm.velocity_ms).dot(g.t);
    const Vec3 r = pm.position_m - body.position_m;
    const Vec3 fd = (wet * ed.drag_coeff * std::abs(uax) * uax) * g.t;
    // Froude-Krylov end pressure, plus the diffraction share of the axial added mass (the
    // fluid's acceleration acting on it, as HydroDyn's end loads: AM_End times the fluid
    // acceleration).
    const double a_centripetal = c.rotating ? w_b.cross(w_b.cross(r)).dot(g.t) : 0.0;
    const Vec3 fi = wet *
                    ((e == 0 ? 1.0 : -1.0) * ed.fk_area_m2 * ramp * k.dynamic_pressure_Pa +
                     ed.added_mass * (ramp * k.acceleration_ms2.dot(g.t) - a_centripetal)) *
                    g.t;
    f_drag += fd;
    m_drag += r.cross(fd);
    f_in += fi;
    m_in += r.cross(fi);
    if (ed.added_mass != 0.0) add_point_mass(added_mass, wet * ed.added_mass * g.t * g.t.transpose(), r);
  }
  ml.drag = {f_drag, m_drag};
  ml.inertia = {f_in, m_in};
}

Wrench Hull::member_buoyancy_in(const MemberData& m, const MemberGeometry& g, double level, const EvalContext& c) const {
  if (c.linear_hs) return wrench_from_vector(m.f0 - m.k0 * c.dx);
  if (m.flooded) return Wrench{};
  const double rho_g = env_.density_kgm3 * env_.gravity_ms2;
  const RigidMotion& body = c.body;
  const SubmergedVolume sv = submerged_volume(g, level);
  const Vec3 f(0.0, 0.0, rho_g * sv.volume_m3);
  Wrench b{f, (sv.first_moment_m4 - sv.volume_m3 * body.position_m).cross(Vec3(0.0, 0.0, rho_g))};
  // In a wave the wet volume reaches the local surface z = SWL + eta. rho g V(eta) is the
  // long-wave limit of the total pressure (hydrostatic plus dynamic) on the wetted surface; the
  // strip model adds the wave's dynamic pressure itself, along the axis through the end
  // pressures and normal to it through the Froude-Krylov inertia of the wet strips, so the part
  // of rho g V(eta) that the end pressures carry again is taken off: the hydrostatic pressure
  // about the SWL, -rho g eta, on the waterplane cut that closes the wet volume, along the axis,
  // -rho g eta A_wp t_z t on the cut's centroid. On a vertical member that is the whole cap
  // (the end pressure at the keel carries the wave's heave force); on a horizontal pontoon or
  // brace with its sections partly wet it is nothing: the wave's pressure on the wet surface
  // near the free surface, rho g eta, is what lifts it, and no end pressure carries it.
  // (Taking the whole cap off there, -rho g eta A_wp vertical, pushed a near-surface pontoon
  // down by rho g eta L chord under every crest: 2 MN per 70 m pontoon at eta = 2 m.)
  const double eta = level - env_.mean_level_m;
  if (eta != 0.0) {
    const WaterplaneCut wc = waterplane_cut(g, level);
    if (wc.area_m2 > 0.0) {
      const Vec3 fc = (-rho_g * eta * wc.area_m2 * g.t.z()) * g.t;
      b.force_N += fc;
      b.moment_Nm += (wc.centroid_m - body.position_m).cross(fc);
    }
  }
  return b;
}

void Hull::evaluate(double t_s, const RigidMotion& body, const WaveInput& waves, const CurrentProfile& current,
                    double ramp, HullOutput& out) const {
  out.total = Wrench{};
  out.added_mass.setZero();
  const WaveKinematicsCache* cache = waves.cache;
  const WaveField* field = cache ? nullptr : waves.field;
  EvalContext c{t_s,
                body,
                ramp,
                cache,
                cache ? cache->frame(t_s) : WaveKinematicsCache::Frame{},
                field,
                cache != nullptr || (field != nullptr && !field->still()),
                current,
                current.kind != CurrentKind::none,
                current.direction(),
                body.omega_rads.squaredNorm() > 0.0,
                def_.hydrostatics == HydrostaticsModel::linear,
                Vec6::Zero()};
  if (c.linear_hs) c.dx << body.position_m, vector_from_rotation(body.orientation);
  for (std::size_t im = 0; im < members_.size(); ++im) {
    const MemberData& m = members_[im];
    MemberLoads& ml = out.members[im];
    ml = MemberLoads{};
    const MemberGeometry g = placed(m, body);
    const double level = member_level(m, g, im, c);
    member_flow_loads(m, g, im, level, c, ml, out.added_mass);
    ml.buoyancy = member_buoyancy_in(m, g, level, c);
    out.total += ml.drag;
    out.total += ml.inertia;
    out.total += ml.buoyancy;
  }
}

}  // namespace fowt::hydro
