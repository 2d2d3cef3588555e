#include "mooring/lumped_mass_line.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/error.hpp"

namespace fowt::mooring {

LumpedMassLine::LumpedMassLine(const MooringLine& line, const MooringEnvironment& env,
                               const LumpedMassOptions& options, const RigidMotion& initial_pose,
                               FluidVelocity fluid, double t0_s)
    : line_(line), env_(env), opt_(options), fluid_(std::move(fluid)) {
  if (line_.name.empty()) line_.name = "mooring.lines[?]";
  const bool multi = line_.segments.size() > 1 || !line_.connections.empty();
  if (line_.segments.empty()) {
    segments_ = {LineSegment{line_.type, line_.unstretched_length_m, 0}};
  } else {
    segments_ = line_.segments;
    if (!multi) {  // one segment: the same line as type + length
      line_.type = segments_.front().type;
      line_.unstretched_length_m = segments_.front().length_m;
      line_.segments.clear();
    }
  }
  {
    ErrorList errors;
    const auto add = [&](const auto& f) {
      try {
        f();
      } catch (const InputError& e) {
        errors.add(e.what());
      }
    };
    double total = 0.0;
    for (std::size_t j = 0; j < segments_.size(); ++j) {
      const std::string at = multi ? line_.name + ".segments[" + std::to_string(j) + "]" : line_.name;
      add([&] { validate(segments_[j].type, at + ".type"); });
      const double L = segments_[j].length_m;
      if (!(std::isfinite(L) && L > 0.0)) {
        std::ostringstream os;
        os << at << (multi ? ".length_m: " : ".unstretched_length_m: ") << L << " m; expected a finite length > 0 m";
        errors.add(os.str());
      }
      if (segments_[j].n_elements < 0)
        errors.add(at + ".n_elements: expected an integer >= 1, or 0 for the model's default");
      total += L;
    }
    if (!line_.connections.empty() && line_.connections.size() + 1 != segments_.size())
      errors.add(line_.name + ".connections: " + std::to_string(line_.connections.size()) + " given; expected " +
                 std::to_string(segments_.size() - 1) + " (one between each pair of consecutive segments) or none");
    for (std::size_t k = 0; k < line_.connections.size(); ++k) {
      const ConnectionNode& c = line_.connections[k];
      if (!(std::isfinite(c.mass_kg) && c.mass_kg >= 0.0 && std::isfinite(c.volume_m3) && c.volume_m3 >= 0.0))
        errors.add(line_.name + ".connections[" + std::to_string(k) + "]: mass and volume must be finite and >= 0");
    }
    add([&] { opt_.validate(line_.name + ".lumped_mass"); });
    if (!(std::isfinite(line_.seabed_friction) && line_.seabed_friction >= 0.0))
      errors.add(line_.name + ".seabed_friction: expected a finite coefficient >= 0");
    if (!(line_.anchor_m.allFinite() && line_.fairlead_body_m.allFinite()))
      errors.add(line_.name + ": anchor and fairlead positions must be finite");
    else if (line_.anchor_m.z() < -env_.depth_m - 1e-3) {
      std::ostringstream os;
      os << line_.name << ".anchor_m: z = " << line_.anchor_m.z() << " m is below the seabed (z = "
         << -env_.depth_m << " m); expected z >= -depth";
      errors.add(os.str());
    }
    errors.throw_if_any();
    if (multi) line_.unstretched_length_m = total;
  }
  p_ = lumped_mass_properties(segments_, line_.connections, env_, opt_);
  const auto N = static_cast<std::size_t>(p_.n);
  z_bed_ = -env_.depth_m;
  mu_ = line_.seabed_friction;
  drag_ = false;
  for (std::size_t e = 0; e < N; ++e) drag_ = drag_ || p_.drag_n[e] > 0.0 || p_.drag_t[e] > 0.0;

  // Static initialisation on the frictionless quasi-static shape (or the chord).
  committed_.time_s = t0_s;
  committed_.position_m.assign(N + 1, Vec3::Zero());
  committed_.velocity_ms.assign(N + 1, Vec3::Zero());
  const Vec3 A = line_.anchor_m;
  const Vec3 P = point_motion(initial_pose, line_.fairlead_body_m).position_m;
  bool heavy = true;
  for (const LineSegment& s : segments_) heavy = heavy && s.type.wet_weight_per_length(env_) > 0.0;
  if (heavy) {
    MooringLine qs = line_;
    qs.seabed_friction = 0.0;  // the regularised friction holds no static force
    qs.failure = {};
    const QuasiStaticMooring model({qs}, env_, initial_pose);
    committed_.position_m = model.line_shape(0, p_.elements_per_segment);
  } else {
    for (std::size_t i = 0; i <= N; ++i)
      committed_.position_m[i] = A + (static_cast<double>(i) / p_.n) * (P - A);
  }
  committed_.position_m[0] = A;
  committed_.position_m[N] = P;
  trial_ = committed_;
  seg_f_.assign(N, Vec3::Zero());
  seg_u_.assign(N, Vec3::UnitX());
  seg_l_ = p_.l0_m;
  bend_f_.assign(N + 1, Vec3::Zero());
  node_q_.assign(N + 1, Vec3::UnitX());
  node_cn_.assign(N + 1, 0.0);
  node_ct_.assign(N + 1, 0.0);
  sweep_y_.assign(N + 1, Vec3::Zero());
  sweep_w_.assign(N + 1, Vec3::Zero());
  sweep_s_.assign(N + 1, 0.0);
  check_finite_state(committed_);
  end_forces(committed_, Vec3::Zero());
  if (opt_.relaxation_time_s > 0.0) relax(opt_.relaxation_time_s);
}

void LumpedMassLine::set_wave_kinematics(WaveKinematics waves) {
  waves_ = std::move(waves);
  wave_t1_ = std::numeric_limits<double>::quiet_NaN();
  trial_valid_ = false;
  if (!waves_) return;
  const std::size_t n1 = committed_.position_m.size();
  wave_u0_.assign(n1, Vec3::Zero());
  wave_a0_.assign(n1, Vec3::Zero());
  wave_u1_.assign(n1, Vec3::Zero());
  wave_a1_.assign(n1, Vec3::Zero());
  sample_waves(committed_.time_s, wave_u0_, wave_a0_);
  end_forces(committed_, Vec3::Zero());
}

void LumpedMassLine::sample_waves(double t_s, std::vector<Vec3>& u, std::vector<Vec3>& a) const {
  for (std::size_t i = 0; i < u.size(); ++i) {
    const FluidPointKinematics k = waves_(committed_.position_m[i], t_s);
    u[i] = k.velocity_ms;
    a[i] = k.acceleration_ms2;
  }
}

void LumpedMassLine::wave_at(std::size_t i, double f, const Vec3& q, Vec3& u, Vec3& fa) const {
  u = wave_u0_[i] + f * (wave_u1_[i] - wave_u0_[i]);
  const Vec3 a = wave_a0_[i] + f * (wave_a1_[i] - wave_a0_[i]);
  fa = p_.inertia_n_kg[i] * (a - a.dot(q) * q);
}

double LumpedMassLine::segment_tension_N(int j) const {
  const auto jj = static_cast<std::size_t>(j);
  const double l0 = p_.l0_m[jj];
  const Vec3 dr = committed_.position_m[jj + 1] - committed_.position_m[jj];
  const double l = std::max(dr.norm(), 1e-12 * l0);
  const Vec3 u = dr / l;
  const double ldot = u.dot(committed_.velocity_ms[jj + 1] - committed_.velocity_ms[jj]);
  return (l > l0 ? p_.k_Nm[jj] * (l - l0) : 0.0) + p_.c_Nsm[jj] * ldot;
}

Vec3 LumpedMassLine::node_drag(const Vec3& vr, const Vec3& q, double cn, double ct) {
  const double vq = vr.dot(q);
  const Vec3 vn = vr - vq * q;
  return cn * std::sqrt(vn.squaredNorm()) * vn + (ct * std::abs(vq) * vq) * q;
}

void LumpedMassLine::advance(LumpedMassState& s, double t1, const Vec3& fairlead1, double gamma_1s) {
  const auto N = static_cast<std::size_t>(p_.n);
  const double t0 = s.time_s;
  const double dt = t1 - t0;
  if (!(dt > 0.0)) {
    if (!s.broken) s.position_m[N] = fairlead1;
    s.time_s = t1;
    return;
  }
  if (waves_ && gamma_1s <= 0.0 && !(wave_t1_ == t1)) {  // once per step, at the committed nodes
    sample_waves(t1, wave_u1_, wave_a1_);
    wave_t1_ = t1;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(dt / p_.substep_s - 1e-9)));
  const double h = dt / n;
  counters_.substeps += n;
  const Vec3 xf0 = s.position_m[N];
  const Vec3 dxf = fairlead1 - xf0;
  if (!s.broken) s.velocity_ms[N] = dxf / dt;
  for (int k = 0; k < n; ++k) {
    const double f = static_cast<double>(k) / n;
    if (!s.broken) s.position_m[N] = xf0 + f * dxf;
    if (gamma_1s > 0.0)
      substep<true>(s, t0 + k * h, h, gamma_1s, f);
    else
      substep<false>(s, t0 + k * h, h, 0.0, f);
  }
  if (!s.broken) s.position_m[N] = fairlead1;
  s.time_s = t1;
}

void LumpedMassLine::end_forces(const LumpedMassState& s, const Vec3& a_f, bool wave1) {
  const auto N = static_cast<std::size_t>(p_.n);
  const auto seg = [&](std::size_t j, Vec3& u, double& l) {
    const double l0 = p_.l0_m[j];
    const Vec3 dr = s.position_m[j + 1] - s.position_m[j];
    l = std::max(dr.norm(), 1e-12 * l0);
    u = dr / l;
    const double ldot = u.dot(s.velocity_ms[j + 1] - s.velocity_ms[j]);
    return Vec3(((l > l0 ? p_.k_Nm[j] * (l - l0) : 0.0) + p_.c_Nsm[j] * ldot) * u);
  };
  const bool waves = static_cast<bool>(waves_);
  const double f = wave1 ? 1.0 : 0.0;
  // Drag and wave inertia of an end node i with tangent u and half stretched element l/2.
  const auto fluid_force = [&](std::size_t i, std::size_t e, const Vec3& u, double l) {
    Vec3 F = Vec3::Zero();
    Vec3 vr = -s.velocity_ms[i];
    if (fluid_) vr += fluid_(s.position_m[i], s.time_s);
    if (waves) {
      Vec3 uw, fa;
      wave_at(i, f, u, uw, fa);
      vr += uw;
      F += fa;
    }
    if (drag_) F += node_drag(vr, u, 0.5 * p_.drag_n[e] * l, 0.5 * p_.drag_t[e] * l);
    return F;
  };
  Vec3 u = Vec3::UnitX();
  double l = 0.0;
  if (s.broken) {
    fairlead_force_.setZero();
    tension_.fairlead_N = 0.0;
  } else {
    const Vec3 fe = seg(N - 1, u, l);
    Vec3 F = -fe + p_.weight_N[N] + fluid_force(N, N - 1, u, l);
    F -= p_.mn_kg[N] * a_f + (p_.mt_kg[N] - p_.mn_kg[N]) * u.dot(a_f) * u;  // - M_N a_f
    fairlead_force_ = F;
    tension_.fairlead_N = F.norm();
  }
  Vec3 Fa = seg(0, u, l) + fluid_force(0, 0, u, l);
  if (p_.n < 2 || s.position_m[1].z() >= z_bed_) Fa += p_.weight_N[0];  // node 1 off the seabed
  tension_.anchor_N = Fa.norm();
}

void LumpedMassLine::check_finite_state(const LumpedMassState& s) const {
  for (std::size_t i = 0; i < s.position_m.size(); ++i) {
    if (!(s.position_m[i].allFinite() && s.velocity_ms[i].allFinite())) {
      std::ostringstream os;
      os.precision(10);
      os << line_.name << ": lumped-mass line state not finite at t = " << s.time_s << " s (node " << i
         << " of " << p_.n << "); sub-step " << p_.substep_s << " s - the line integration diverged";
      throw NumericalError(os.str());
    }
  }
}

Wrench LumpedMassLine::loads(double t_s, const RigidMotion& body) {
  if (committed_.broken) {
    trial_valid_ = false;
    fairlead_force_.setZero();
    tension_.fairlead_N = 0.0;
    return {};
  }
  if (t_s < committed_.time_s - 1e-9 * std::max(1.0, std::abs(t_s))) {
    std::ostringstream os;
    os.precision(12);
    os << line_.name << ": loads at t = " << t_s << " s before the committed time " << committed_.time_s
       << " s (a lumped-mass line cannot go back in time)";
    throw Error(os.str());
  }
  const PointMotion pm = point_motion(body, line_.fairlead_body_m);
  trial_ = committed_;  // same sizes: no allocation
  const double t1 = std::max(t_s, committed_.time_s);
  ++counters_.trials;
  advance(trial_, t1, pm.position_m, 0.0);
  end_forces(trial_, pm.acceleration_ms2, t1 > committed_.time_s);
  if (!fairlead_force_.allFinite()) check_finite_state(trial_);
  trial_valid_ = true;
  trial_t_ = t_s;
  trial_fairlead_ = pm.position_m;
  const Vec3 r = body.orientation * line_.fairlead_body_m;
  return {fairlead_force_, r.cross(fairlead_force_)};
}

void LumpedMassLine::commit(double t_s, const RigidMotion& body) {
  if (t_s < committed_.time_s - 1e-9 * std::max(1.0, std::abs(t_s))) {
    std::ostringstream os;
    os.precision(12);
    os << line_.name << ": commit at t = " << t_s << " s before the committed time " << committed_.time_s << " s";
    throw Error(os.str());
  }
  const PointMotion pm = point_motion(body, line_.fairlead_body_m);
  const double t1 = std::max(t_s, committed_.time_s);
  const bool moved = t1 > committed_.time_s;
  // The implicit integrator's accepted state differs from its last Newton iterate by its
  // tolerance only: a trial whose fairlead end lies within 1 micrometre of the accepted one is
  // this advance (the line state it would change is far below any output precision).
  if (!committed_.broken && trial_valid_ && t_s == trial_t_ && (pm.position_m - trial_fairlead_).norm() <= 1e-6) {
    std::swap(committed_, trial_);
    ++counters_.commits_reused;
  } else {
    advance(committed_, t1, pm.position_m, 0.0);
    ++counters_.commits_integrated;
  }
  if (waves_ && moved) {  // the end-of-step kinematics become the committed ones
    std::swap(wave_u0_, wave_u1_);
    std::swap(wave_a0_, wave_a1_);
    wave_t1_ = std::numeric_limits<double>::quiet_NaN();
  }
  trial_valid_ = false;
  check_finite_state(committed_);
  end_forces(committed_, pm.acceleration_ms2);
}

void LumpedMassLine::break_line() {
  if (committed_.broken) return;
  committed_.broken = true;
  trial_valid_ = false;
  broken_at_s_ = committed_.time_s;
  end_forces(committed_, Vec3::Zero());
}

void LumpedMassLine::set_state(const LumpedMassState& st) {
  const auto n1 = static_cast<std::size_t>(p_.n) + 1;
  if (st.position_m.size() != n1 || st.velocity_ms.size() != n1) {
    std::ostringstream os;
    os << line_.name << ": set_state with " << st.position_m.size() << " positions and "
       << st.velocity_ms.size() << " velocities; expected " << n1 << " (N + 1) of each";
    throw InputError(os.str());
  }
  if (st.broken && !committed_.broken) broken_at_s_ = st.time_s;
  committed_ = st;
  committed_.position_m[0] = line_.anchor_m;
  committed_.velocity_ms[0].setZero();
  trial_valid_ = false;
  check_finite_state(committed_);
  if (waves_) {
    sample_waves(committed_.time_s, wave_u0_, wave_a0_);
    wave_t1_ = std::numeric_limits<double>::quiet_NaN();
  }
  end_forces(committed_, Vec3::Zero());
}

double LumpedMassLine::relax(double duration_s) {
  if (!(duration_s > 0.0)) return 0.0;
  const auto N = static_cast<std::size_t>(p_.n);
  const double t_keep = committed_.time_s;
  const Vec3 xf = committed_.position_m[N];
  if (!committed_.broken) committed_.velocity_ms[N].setZero();
  double used = 0.0;
  double T_prev = tension_.fairlead_N;
  while (used < duration_s - 1e-12) {
    const double chunk = std::min(1.0, duration_s - used);
    advance(committed_, committed_.time_s + chunk, xf, opt_.relaxation_damping_1s);
    used += chunk;
    check_finite_state(committed_);
    end_forces(committed_, Vec3::Zero());
    double vmax = 0.0;
    for (const Vec3& v : committed_.velocity_ms) vmax = std::max(vmax, v.norm());
    const double T = tension_.fairlead_N;
    const bool converged = vmax < opt_.relaxation_speed_tol_ms && std::abs(T - T_prev) <= 1e-6 * std::max(T, 1.0);
    T_prev = T;
    if (converged) break;
  }
  for (Vec3& v : committed_.velocity_ms) v.setZero();
  committed_.time_s = t_keep;
  relaxed_s_ += used;
  trial_valid_ = false;
  if (waves_) {
    sample_waves(committed_.time_s, wave_u0_, wave_a0_);
    wave_t1_ = std::numeric_limits<double>::quiet_NaN();
  }
  end_forces(committed_, Vec3::Zero());
  return used;
}

namespace {
void checkpoint_state(StateArchive& a, LumpedMassState& s) {
  a.io(s.time_s);
  a.expect_size(s.position_m.size(), "lumped-mass nodes");
  a.io(s.position_m);
  a.expect_size(s.velocity_ms.size(), "lumped-mass node velocities");
  a.io(s.velocity_ms);
  a.io(s.broken);
}
}  // namespace

void LumpedMassLine::checkpoint(StateArchive& a) {
  a.section("line " + line_.name);
  checkpoint_state(a, committed_);
  checkpoint_state(a, trial_);
  a.io(trial_valid_);
  a.io(trial_t_);
  a.io(trial_fairlead_);
  for (auto* v : {&seg_f_, &seg_u_, &bend_f_, &node_q_, &sweep_y_, &sweep_w_, &wave_u0_, &wave_a0_, &wave_u1_, &wave_a1_})
    a.io(*v);
  for (auto* v : {&seg_l_, &node_cn_, &node_ct_, &sweep_s_}) a.io(*v);
  a.io(wave_t1_);
  a.io(fairlead_force_);
  a.io(counters_);
  a.io(tension_);
  a.io(broken_at_s_);
  a.io(relaxed_s_);
}

}  // namespace fowt::mooring
