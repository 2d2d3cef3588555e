#include "coupling/flooding_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/rotation.hpp"

namespace fowt::coupling {
namespace {
std::string num(double v, int prec = 4) {
  std::ostringstream o;
  o.precision(prec);
  o << v;
  return o.str();
}
}  // namespace

FloodingCoupling::FloodingCoupling(hydro::FloodingDefinition def, double density_kgm3, double gravity_ms2)
    : def_(std::move(def)), rho_(density_kgm3), g_(gravity_ms2) {
  for (const auto& c : def_.compartments) {
    comps_.emplace_back(c);
    volume_.push_back(c.initial_volume_m3);
  }
  const std::size_t n = comps_.size();
  hint_.assign(n, NAN);
  q_last_.assign(n, 0.0);
  water_.resize(n);
  opened_.assign(def_.openings.size(), false);
  full_.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) full_[i] = volume_[i] >= (1.0 - 1e-9) * comps_[i].capacity_m3();
  under_.assign(def_.downflooding.size(), false);
  dry_since_.assign(def_.downflooding.size(), -1e300);
  started_.assign(def_.prescribed.size(), false);
  ended_prescribed_.assign(def_.prescribed.size(), false);
}

void FloodingCoupling::set_volumes(const std::vector<double>& v) {
  for (std::size_t i = 0; i < comps_.size() && i < v.size(); ++i) volume_[i] = std::clamp(v[i], 0.0, comps_[i].capacity_m3());
  std::fill(hint_.begin(), hint_.end(), NAN);
}

void FloodingCoupling::add_loads(const RigidMotion& body, Mat6& M, Vec6& f, FloodingSnapshot& snap) {
  snap.water.resize(comps_.size());
  snap.gravity = {};
  const Vec3& w = body.omega_rads;
  for (std::size_t i = 0; i < comps_.size(); ++i) {
    const hydro::InternalWater iw = comps_[i].water(body, volume_[i], hint_[i]);
    snap.water[i] = iw;
    if (iw.empty) continue;
    hint_[i] = iw.level_m;
    const double m = rho_ * iw.volume_m3;
    const Vec3 r = iw.centroid_m - body.position_m;
    // Point mass m at r: [[m I, -m [r]x], [m [r]x, -m [r]x [r]x]] (the water's own rotational
    // inertia about its centre is left out: a free liquid does not turn with the hull).
    const Mat3 s = skew(r);
    M.block<3, 3>(0, 0) += m * Mat3::Identity();
    M.block<3, 3>(0, 3) -= m * s;
    M.block<3, 3>(3, 0) += m * s;
    M.block<3, 3>(3, 3) -= m * s * s;
    const Vec3 fg(0.0, 0.0, -m * g_);
    const Vec3 fc = -m * w.cross(w.cross(r));  // centripetal
    const Wrench wg{fg, r.cross(fg)};
    snap.gravity += wg;
    f.head<3>() += fg + fc;
    f.tail<3>() += r.cross(fg + fc);
  }
}

void FloodingCoupling::add_stiffness(const RigidMotion& body, Mat6& K) const {
  for (std::size_t i = 0; i < comps_.size(); ++i) {
    if (!(volume_[i] > 0.0)) continue;
    const hydro::InternalWater iw = comps_[i].water(body, volume_[i], hint_[i]);
    const double m = rho_ * iw.volume_m3;
    const Vec3 r = iw.centroid_m - body.position_m;
    const Vec3 fg(0.0, 0.0, -m * g_);
    // Rotating the body by dtheta moves a body-fixed r by dtheta x r: dM = skew(F) skew(r) dtheta.
    K.block<3, 3>(3, 3) -= skew(fg) * skew(r);
    // The level stays horizontal: the centre shifts towards the low side, a heeling moment
    // rho g i dtheta (i: the free surface's second moment) that lowers the restoring.
    const Mat3& S = iw.surface_second_moment_m4;
    const double rg = rho_ * g_;
    K(3, 3) -= rg * S(1, 1);
    K(4, 4) -= rg * S(0, 0);
    K(3, 4) += rg * S(0, 1);
    K(4, 3) += rg * S(0, 1);
  }
}

void FloodingCoupling::rates(double t_s, const RigidMotion& body, const std::vector<double>& v,
                             const OutsideLevel& outside, std::vector<double>& q, double& sea) {
  const std::size_t n = comps_.size();
  q.assign(n, 0.0);
  sea = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    water_[i] = comps_[i].water(body, v[i], hint_[i]);
    if (water_[i].empty) {  // below everything: the level is the compartment's bottom
      double lo, hi;
      comps_[i].z_extent(body, lo, hi);
      water_[i].level_m = lo - 1e-9;
    }
  }
  for (const hydro::OpeningDefinition& o : def_.openings) {
    if (t_s < o.open_time_s || t_s >= o.close_time_s) continue;
    const Vec3 p = body.position_m + body.orientation * o.position_m;
    const auto& wi = water_[static_cast<std::size_t>(o.compartment)];
    const bool to_sea = o.other < 0;
    const double z_out = to_sea ? outside(p.x(), p.y(), t_s) : water_[static_cast<std::size_t>(o.other)].level_m;
    double Q = hydro::orifice_inflow(o.discharge_coefficient, o.area_m2, g_, p.z(), z_out, wi.level_m);
    if ((Q > 0.0 && wi.full) || (Q < 0.0 && wi.empty)) Q = 0.0;
    if (!to_sea) {
      const auto& wo = water_[static_cast<std::size_t>(o.other)];
      if ((Q < 0.0 && wo.full) || (Q > 0.0 && wo.empty)) Q = 0.0;
      q[static_cast<std::size_t>(o.other)] -= Q;
    } else {
      sea += Q;
    }
    q[static_cast<std::size_t>(o.compartment)] += Q;
  }
}

void FloodingCoupling::start(double t0_s, const RigidMotion& body, const OutsideLevel& outside) {
  t_last_ = t0_s;
  body_last_ = body;
  rates(t0_s, body, volume_, outside, q_last_, sea_last_);
}

bool FloodingCoupling::accept(double t_s, const RigidMotion& body, const OutsideLevel& outside, FloodingSnapshot& snap) {
  const std::size_t n = comps_.size();
  const double dt = t_s - t_last_;
  if (dt > 0.0 && !ended_) {
    // Heun: predictor with the start-of-step flows, corrector with the flows at the step's end.
    work_v_.resize(n);
    for (std::size_t i = 0; i < n; ++i) work_v_[i] = std::clamp(volume_[i] + dt * q_last_[i], 0.0, comps_[i].capacity_m3());
    double sea1 = 0.0;
    rates(t_s, body, work_v_, outside, work_q_, sea1);
    std::vector<double>& pres = pres_;
    pres.assign(n, 0.0);
    hydro::add_prescribed_inflow(def_.prescribed, rho_, t_last_, t_s, pres);
    for (std::size_t i = 0; i < n; ++i)
      volume_[i] = std::clamp(volume_[i] + 0.5 * dt * (q_last_[i] + work_q_[i]) + dt * pres[i], 0.0, comps_[i].capacity_m3());
    rates(t_s, body, volume_, outside, q_last_, sea_last_);
    // The net rate shown includes the prescribed flooding of the coming step.
    std::fill(pres.begin(), pres.end(), 0.0);
    hydro::add_prescribed_inflow(def_.prescribed, rho_, t_s, t_s + dt, pres);
    snap.rate_m3s = q_last_;
    for (std::size_t i = 0; i < n; ++i) snap.rate_m3s[i] += pres[i];
    snap.sea_inflow_m3s = sea_last_;
  }
  // Events of this step.
  for (std::size_t k = 0; k < def_.openings.size(); ++k) {
    const auto& o = def_.openings[k];
    if (!opened_[k] && t_s >= o.open_time_s) {
      opened_[k] = true;
      events_.push_back({std::max(o.open_time_s, t_last_), "damage",
                         "opening '" + o.name + "' (" + num(o.area_m2) + " m^2) opens into compartment '" +
                             comps_[static_cast<std::size_t>(o.compartment)].definition().name + "'"});
    }
  }
  for (std::size_t k = 0; k < def_.prescribed.size(); ++k) {
    const auto& pr = def_.prescribed[k];
    const std::string& name = comps_[static_cast<std::size_t>(pr.compartment)].definition().name;
    if (!started_[k] && t_s >= pr.t_start_s) {
      started_[k] = true;
      events_.push_back({pr.t_start_s, "damage", "prescribed flooding of " + num(pr.mass_rate_kgs / 1000.0) +
                                                     " t/s into compartment '" + name + "' starts"});
    }
    if (!ended_prescribed_[k] && t_s >= pr.t_end_s) {
      ended_prescribed_[k] = true;
      events_.push_back({pr.t_end_s, "post_flooding", "prescribed flooding of compartment '" + name + "' ends (" +
                                                          num(rho_ * volume_[static_cast<std::size_t>(pr.compartment)] / 1000.0, 6) + " t inside)"});
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const bool full = volume_[i] >= (1.0 - 1e-6) * comps_[i].capacity_m3();
    if (full && !full_[i])
      events_.push_back({t_s, "full", "compartment '" + comps_[i].definition().name + "' is full (" +
                                          num(rho_ * volume_[i] / 1000.0, 6) + " t)"});
    full_[i] = full;
  }
  for (std::size_t k = 0; k < def_.downflooding.size(); ++k) {
    const auto& d = def_.downflooding[k];
    const Vec3 p = body.position_m + body.orientation * d.position_m;
    const bool under = outside(p.x(), p.y(), t_s) > p.z();
    // Logged when it goes under after at least a minute in the air (not at every wave crest).
    if (under && !under_[k] && t_s - dry_since_[k] >= 60.0)
      events_.push_back({t_s, "downflooding", "downflooding point '" + d.name + "' goes under water (at z = " +
                                                  num(p.z()) + " m)"});
    if (under) dry_since_[k] = t_s;
    under_[k] = under;
  }
  const double heel = std::acos(std::clamp(body.orientation(2, 2), -1.0, 1.0));
  if (!ended_ && heel > def_.capsize_heel_rad) {
    events_.push_back({t_s, "capsize", "heel " + num(heel / kDegToRad) + " deg exceeds the capsize limit " +
                                           num(def_.capsize_heel_rad / kDegToRad) + " deg: the run ends"});
    ended_ = true;
  }
  snap.n_events = events_.size();
  t_last_ = t_s;
  body_last_ = body;
  return ended_;
}

void checkpoint(StateArchive& a, std::vector<RunEvent>& events) {
  std::uint64_t n = events.size();
  a.io(n);
  if (!a.saving()) events.resize(a.checked_size(n, 3 * sizeof(std::uint64_t)));
  for (RunEvent& e : events) {
    a.io(e.time_s);
    a.io(e.kind);
    a.io(e.detail);
  }
}

void checkpoint(StateArchive& a, RigidMotion& m) {
  a.io(m.position_m);
  a.io(m.orientation);
  a.io(m.velocity_ms);
  a.io(m.omega_rads);
  a.io(m.acceleration_ms2);
  a.io(m.alpha_rads2);
}

void FloodingCoupling::checkpoint(StateArchive& a) {
  a.expect_size(comps_.size(), "compartments");
  for (auto* v : {&volume_, &hint_, &q_last_, &work_v_, &work_q_, &pres_, &dry_since_}) a.io(*v);
  a.expect_size(water_.size(), "compartment water");
  for (hydro::InternalWater& w : water_) {
    a.io(w.volume_m3);
    a.io(w.level_m);
    a.io(w.centroid_m);
    a.io(w.surface_area_m2);
    a.io(w.surface_second_moment_m4);
    a.io(w.full);
    a.io(w.empty);
  }
  a.io(t_last_);
  a.io(sea_last_);
  coupling::checkpoint(a, body_last_);
  for (auto* v : {&opened_, &full_, &under_, &started_, &ended_prescribed_}) a.io(*v);
  coupling::checkpoint(a, events_);
  a.io(ended_);
}

}  // namespace fowt::coupling
