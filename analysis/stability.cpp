/// \file Hydrostatic equilibrium, GZ curves and their classification measures (stability.hpp).
///
/// Righting arm, free to trim: at each heel phi about the horizontal axis a (angle psi from x) the
/// hull takes the attitude R = Rot(a, phi) Rot(b, theta), b = z x a, with the heave z and the trim
/// theta solved so that the vertical force and the moment about b vanish (Newton, finite-difference
/// slopes, continued from the previous heel). The moment left about a is the righting moment
/// RM = -M.a (a couple: the forces balance); GZ = RM / (g Delta) with Delta the structure and the
/// fixed water (the lost-buoyancy view keeps Delta constant; the added-weight view would divide by
/// Delta plus the water in open compartments — the righting moment is the same).
#include "analysis/stability.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.hpp"

namespace fowt::analysis {
namespace {

template <int N>
using VecN = Eigen::Matrix<double, N, 1>;

/// Newton with forward-difference slopes on r(x) = 0; steps limited to `max_step`; converged when
/// |r_i| <= tol_i. Returns false if it does not converge.
template <int N, class F>
bool newton(const F& r, VecN<N>& x, const VecN<N>& h, const VecN<N>& tol, const VecN<N>& max_step, int max_it = 60) {
  VecN<N> f = r(x);
  for (int it = 0; it < max_it; ++it) {
    if ((f.cwiseAbs().array() <= tol.array()).all()) return true;
    Eigen::Matrix<double, N, N> J;
    for (int j = 0; j < N; ++j) {
      VecN<N> xp = x;
      xp(j) += h(j);
      J.col(j) = (r(xp) - f) / h(j);
    }
    VecN<N> dx = -J.fullPivLu().solve(f);
    if (!dx.allFinite()) return false;
    const double s = (dx.cwiseAbs().array() / max_step.array()).maxCoeff();
    if (s > 1.0) dx /= s;
    // Backtrack while the scaled residual grows.
    double lambda = 1.0;
    VecN<N> x1 = x + dx, f1 = r(x1);
    const auto norm = [&](const VecN<N>& v) { return (v.array() / tol.array()).matrix().norm(); };
    for (int k = 0; k < 8 && norm(f1) > norm(f); ++k) {
      lambda *= 0.5;
      x1 = x + lambda * dx;
      f1 = r(x1);
    }
    x = x1;
    f = f1;
  }
  return (f.cwiseAbs().array() <= tol.array()).all();
}

double level_of(const FloatingPlatform& p) { return p.hull().environment().mean_level_m; }

/// Linear interpolation of the abscissa where f crosses zero between two samples.
double crossing(double x0, double f0, double x1, double f1) { return f0 == f1 ? x0 : x0 - f0 * (x1 - x0) / (f1 - f0); }

}  // namespace

std::vector<StabilityCondition> stability_conditions(const FloatingPlatform& p) {
  std::vector<StabilityCondition> out;
  const FloodingCoupling* f = p.flooding();
  StabilityCondition intact{"intact", {}, {}};
  if (f)
    for (const auto& c : f->definition().compartments) {
      intact.volumes_m3.push_back(c.initial_volume_m3);
      intact.open_to_sea.push_back(false);
    }
  out.push_back(intact);
  if (!f) return out;
  const hydro::FloodingDefinition& d = f->definition();
  if (d.openings.empty() && d.prescribed.empty()) return out;
  StabilityCondition dam = intact;
  dam.name = "damaged";
  for (const auto& o : d.openings)
    if (o.other < 0 && o.discharge_coefficient > 0.0) dam.open_to_sea[static_cast<std::size_t>(o.compartment)] = true;
  const double rho = f->density();
  for (const auto& pr : d.prescribed) {
    const std::size_t k = static_cast<std::size_t>(pr.compartment);
    dam.volumes_m3[k] = std::clamp(dam.volumes_m3[k] + pr.mass_rate_kgs * (pr.t_end_s - pr.t_start_s) / rho, 0.0,
                                   f->compartments()[k].capacity_m3());
  }
  out.push_back(dam);
  return out;
}

HydrostaticLoads hydrostatic_loads(const FloatingPlatform& p, const StabilityCondition& c, const RigidMotion& pose) {
  HydrostaticLoads out;
  const hydro::Hull& hull = p.hull();
  const double level = level_of(p), g = hull.environment().gravity_ms2;
  for (std::size_t m = 0; m < hull.definition().members.size(); ++m) out.total += hull.member_buoyancy(m, pose, level);
  out.total += p.body().gravity(pose.orientation);
  out.weight_N = p.body().mass_properties().mass_kg * g;
  if (const FloodingCoupling* f = p.flooding()) {
    const double rho = f->density();
    for (std::size_t k = 0; k < f->n(); ++k) {
      const hydro::Compartment& comp = f->compartments()[k];
      const bool open = k < c.open_to_sea.size() && c.open_to_sea[k];
      const double v = c.water_scale * (open ? comp.volume_below(pose, level) : (k < c.volumes_m3.size() ? c.volumes_m3[k] : 0.0));
      if (!(v > 0.0)) continue;
      const hydro::InternalWater w = comp.water(pose, v);
      const Vec3 F(0.0, 0.0, -rho * g * w.volume_m3);
      out.total += force_at(F, w.centroid_m - pose.position_m);
      (open ? out.open_water_N : out.weight_N) += rho * g * w.volume_m3;
    }
  }
  return out;
}

namespace {
bool equilibrium_step(const FloatingPlatform& p, const StabilityCondition& c, RigidMotion& start) {
  const Mat3 R0 = start.orientation;
  const double W = std::max(hydrostatic_loads(p, c, start).weight_N, 1.0);
  auto pose_of = [&](const VecN<3>& x) {
    RigidMotion m = start;
    m.position_m.z() = x(0);
    const Vec3 rv(x(1), x(2), 0.0);
    const double a = rv.norm();
    m.orientation = (a > 0.0 ? Mat3(Eigen::AngleAxisd(a, rv / a)) : Mat3::Identity()) * R0;
    m.velocity_ms.setZero();
    m.omega_rads.setZero();
    return m;
  };
  auto residual = [&](const VecN<3>& x) {
    const Wrench w = hydrostatic_loads(p, c, pose_of(x)).total;
    return VecN<3>(w.force_N.z(), w.moment_Nm.x(), w.moment_Nm.y());
  };
  VecN<3> x(start.position_m.z(), 0.0, 0.0);
  const VecN<3> h(1e-3, 1e-5, 1e-5), tol(1e-8 * W, 1e-8 * W, 1e-8 * W), step(5.0, 0.1, 0.1);
  if (!newton<3>(residual, x, h, tol, step, 100)) return false;
  start = pose_of(x);
  return true;
}
}  // namespace

RigidMotion free_floating_equilibrium(const FloatingPlatform& p, const StabilityCondition& c, RigidMotion start) {
  RigidMotion pose = start;
  if (equilibrium_step(p, c, pose)) return pose;
  // A tide above the freeboard leaves the hull no waterline at its own z = 0 (columns under water,
  // no heave stiffness): start again with the hull risen by it, its z = 0 on the still-water level
  // (as the time-domain run's static equilibrium does).
  if (const double level = level_of(p); level != 0.0) {
    start.position_m.z() += level;
    pose = start;
    if (equilibrium_step(p, c, pose)) return pose;
  }
  // Continuation in the amount of water: from the dry hull to the full condition.
  StabilityCondition ci = c;
  pose = start;
  const int n = 16;
  for (int k = 0; k <= n; ++k) {
    ci.water_scale = c.water_scale * k / n;
    if (equilibrium_step(p, ci, pose)) continue;
    if (k == 0)
      throw NumericalError("stability: no free-floating equilibrium for the " + c.name +
                           " condition, not even without its water (the hull capsizes or sinks, or its masses and hull "
                           "do not match)");
    throw NumericalError("stability: no free-floating equilibrium for the " + c.name + " condition beyond " +
                         std::to_string(100 * (k - 1) / n) +
                         " % of its water (the hull capsizes or sinks, or its masses and hull do not match)");
  }
  return pose;
}

namespace {

/// What the points of a GZ curve need: the condition, the heel axis a and the trim axis b = z x a,
/// the displacement weight W [N] (g Delta of the lost-buoyancy view), the still-water level [m],
/// the downflooding points (hull frame) and the optional heeling moment.
struct HeelProblem {
  const FloatingPlatform& p;
  const StabilityCondition& c;
  Vec3 a, b;
  double W = 0.0, level = 0.0;
  std::vector<Vec3> dfp;
  const HeelingMoment& wind;

  /// The hull heeled by phi about a, trimmed by theta about b, at heave z.
  RigidMotion pose_of(double phi, double z, double theta) const {
    RigidMotion m;
    m.position_m = Vec3(0.0, 0.0, z);
    m.orientation = Mat3(Eigen::AngleAxisd(phi, a)) * Mat3(Eigen::AngleAxisd(theta, b));
    return m;
  }
};

std::vector<Vec3> downflooding_points(const FloatingPlatform& p) {
  std::vector<Vec3> dfp;
  if (const FloodingCoupling* f = p.flooding())
    for (const auto& d : f->definition().downflooding) dfp.push_back(d.position_m);
  return dfp;
}

/// The point at heel `phi`: heave and trim x = (z, theta) solved by Newton from `x` (left at the
/// solution, the next heel's start); false if there is no equilibrium in trim at this heel.
bool gz_point(const HeelProblem& hp, double phi, VecN<2>& x, GzPoint& pt) {
  const FloatingPlatform& p = hp.p;
  const StabilityCondition& c = hp.c;
  const double W = hp.W;
  auto residual = [&](const VecN<2>& y) {
    const Wrench w = hydrostatic_loads(p, c, hp.pose_of(phi, y(0), y(1))).total;
    return VecN<2>(w.force_N.z(), w.moment_Nm.dot(hp.b));
  };
  const VecN<2> h(1e-3, 1e-5), tol(1e-8 * W, 1e-8 * W), step(3.0, 0.05);
  if (!newton<2>(residual, x, h, tol, step, 80)) return false;
  const RigidMotion pose = hp.pose_of(phi, x(0), x(1));
  const Wrench w = hydrostatic_loads(p, c, pose).total;
  pt.heel_rad = phi;
  pt.heave_m = x(0);
  pt.trim_rad = x(1);
  pt.righting_moment_Nm = -w.moment_Nm.dot(hp.a);
  pt.gz_m = pt.righting_moment_Nm / W;
  if (hp.wind) pt.heeling_moment_Nm = hp.wind(pose, hp.a);
  for (const Vec3& q : hp.dfp) {
    const double fb = (pose.position_m + pose.orientation * q).z() - hp.level;
    if (!(fb >= pt.downflooding_freeboard_m)) pt.downflooding_freeboard_m = fb;
  }
  return true;
}

/// The points from upright to +heel_max and to -heel_max, each side continued from upright until
/// a heel has no equilibrium in trim; ordered from -max to +max. `curve_end_rad`: the last heel on
/// the + side (unchanged if there is none).
std::vector<GzPoint> heel_sweep(const HeelProblem& hp, const StabilityOptions& o, double& curve_end_rad) {
  const int n = std::max(1, static_cast<int>(std::lround(o.heel_max_rad / o.heel_step_rad)));
  std::vector<GzPoint> up, down;
  for (int side : {+1, -1}) {
    VecN<2> x(hp.level, 0.0);  // from the hull's z = 0 on the still-water level (a tide raises it)
    for (int i = side > 0 ? 0 : 1; i <= n; ++i) {
      const double phi = side * o.heel_max_rad * i / n;
      GzPoint pt;
      if (!gz_point(hp, phi, x, pt)) break;  // no equilibrium in trim at this heel: the curve ends here
      (side > 0 ? up : down).push_back(pt);
    }
  }
  std::reverse(down.begin(), down.end());
  std::vector<GzPoint> points = down;
  points.insert(points.end(), up.begin(), up.end());
  if (!up.empty()) curve_end_rad = up.back().heel_rad;
  return points;
}

/// Equilibrium heel: RM crossing from - to + (stable), the one nearest upright. Sets it and GM in
/// `s`; returns the index of the point before it, none if there is no stable equilibrium on the
/// curve.
std::optional<std::size_t> stable_equilibrium(const std::vector<GzPoint>& P, GzSummary& s) {
  std::size_t ieq = 0;
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    const double f0 = P[i].righting_moment_Nm, f1 = P[i + 1].righting_moment_Nm;
    if (f0 <= 0.0 && f1 > 0.0) {
      const double ph = crossing(P[i].heel_rad, f0, P[i + 1].heel_rad, f1);
      if (std::abs(ph) < std::abs(best)) {
        best = ph;
        ieq = i;
      }
    }
  }
  if (best > 1e299) return std::nullopt;  // no stable equilibrium on the curve
  s.equilibrium_heel_rad = best;
  s.gm_m = (P[ieq + 1].gz_m - P[ieq].gz_m) / (P[ieq + 1].heel_rad - P[ieq].heel_rad);
  return ieq;
}

/// Beyond the equilibrium heel (after point `ieq`): the angle of vanishing stability (RM from + to
/// -) and the range of stability, to the curve's end if RM does not vanish on it.
void vanishing_and_range(const std::vector<GzPoint>& P, std::size_t ieq, GzSummary& s) {
  for (std::size_t i = ieq + 1; i + 1 < P.size(); ++i)
    if (P[i].righting_moment_Nm > 0.0 && P[i + 1].righting_moment_Nm <= 0.0) {
      s.vanishing_rad = crossing(P[i].heel_rad, P[i].righting_moment_Nm, P[i + 1].heel_rad, P[i + 1].righting_moment_Nm);
      break;
    }
  s.range_rad = (std::isfinite(s.vanishing_rad) ? s.vanishing_rad : P.back().heel_rad) - s.equilibrium_heel_rad;
}

/// The first heel from the equilibrium's interval `ieq` on at which a downflooding point goes under.
void downflooding_angle(const std::vector<GzPoint>& P, std::size_t ieq, GzSummary& s) {
  for (std::size_t i = ieq; i + 1 < P.size(); ++i)
    if (P[i].downflooding_freeboard_m > 0.0 && P[i + 1].downflooding_freeboard_m <= 0.0) {
      s.downflooding_rad = crossing(P[i].heel_rad, P[i].downflooding_freeboard_m, P[i + 1].heel_rad, P[i + 1].downflooding_freeboard_m);
      break;
    }
}

/// Intercepts of the righting and heeling curves beyond the equilibrium heel.
void wind_intercepts(const std::vector<GzPoint>& P, std::size_t ieq, GzSummary& s) {
  int found = 0;
  for (std::size_t i = ieq; i + 1 < P.size() && found < 2; ++i) {
    const double d0 = P[i].righting_moment_Nm - P[i].heeling_moment_Nm;
    const double d1 = P[i + 1].righting_moment_Nm - P[i + 1].heeling_moment_Nm;
    if (found == 0 && d0 <= 0.0 && d1 > 0.0) {
      s.wind_heel_rad = crossing(P[i].heel_rad, d0, P[i + 1].heel_rad, d1);
      found = 1;
    } else if (found == 1 && d0 > 0.0 && d1 <= 0.0) {
      s.second_intercept_rad = crossing(P[i].heel_rad, d0, P[i + 1].heel_rad, d1);
      found = 2;
    }
  }
}

/// The area-ratio criterion: the areas under the righting and heeling curves from the equilibrium
/// heel to the limit angle (the curve's end, the second intercept or downflooding, the first of
/// them) and their ratio against `o.area_ratio_required`.
void area_criterion(const std::vector<GzPoint>& P, const StabilityOptions& o, GzSummary& s) {
  double limit = P.back().heel_rad;
  if (std::isfinite(s.second_intercept_rad)) limit = std::min(limit, s.second_intercept_rad);
  if (std::isfinite(s.downflooding_rad)) limit = std::min(limit, s.downflooding_rad);
  // Areas from the equilibrium heel to the limit angle (trapezoids, the last one cut at the limit).
  double ar = 0.0, ah = 0.0;
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    const double x0 = std::max(P[i].heel_rad, s.equilibrium_heel_rad), x1 = std::min(P[i + 1].heel_rad, limit);
    if (!(x1 > x0)) continue;
    auto at = [&](double x, auto get) {
      const double t = (x - P[i].heel_rad) / (P[i + 1].heel_rad - P[i].heel_rad);
      return (1.0 - t) * get(P[i]) + t * get(P[i + 1]);
    };
    auto rm = [](const GzPoint& q) { return q.righting_moment_Nm; };
    auto hm = [](const GzPoint& q) { return q.heeling_moment_Nm; };
    ar += 0.5 * (x1 - x0) * (at(x0, rm) + at(x1, rm));
    ah += 0.5 * (x1 - x0) * (at(x0, hm) + at(x1, hm));
  }
  s.area_righting = ar;
  s.area_heeling = ah;
  s.area_ratio = ah > 0.0 ? ar / ah : NAN;
  s.criterion_met = std::isfinite(s.area_ratio) && s.area_ratio >= o.area_ratio_required;
}

}  // namespace

GzCurve gz_curve(const FloatingPlatform& p, const StabilityCondition& c, double axis_rad, const StabilityOptions& o,
                 const HeelingMoment& wind) {
  GzCurve out;
  GzSummary& s = out.summary;
  s.condition = c.name;
  s.axis_rad = axis_rad;
  const Vec3 a(std::cos(axis_rad), std::sin(axis_rad), 0.0), b = Vec3::UnitZ().cross(a);
  const double level = level_of(p);
  const double W = hydrostatic_loads(p, c, RigidMotion{}).weight_N;
  s.displacement_kg = W / p.hull().environment().gravity_ms2;
  const HeelProblem hp{p, c, a, b, W, level, downflooding_points(p), wind};
  out.points = heel_sweep(hp, o, s.curve_end_rad);
  const auto& P = out.points;
  if (P.size() < 2) return out;
  const std::optional<std::size_t> ieq = stable_equilibrium(P, s);
  if (!ieq) return out;  // no stable equilibrium on the curve
  vanishing_and_range(P, *ieq, s);
  downflooding_angle(P, *ieq, s);
  if (wind) {
    wind_intercepts(P, *ieq, s);
    area_criterion(P, o, s);
  }
  return out;
}

}  // namespace fowt::analysis
