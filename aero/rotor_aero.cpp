#include "aero/rotor_aero.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "aero/dynamic_inflow.hpp"
#include "aero/first_order_lag.hpp"
#include "core/error.hpp"

namespace fowt::aero {

Mat3 shaft_orientation(double yaw_rad, double tilt_up_rad) {
  // Ry(t) tips x_s down by t for t > 0: the upwind (rotor) end of the shaft is up.
  const Mat3 rz = Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 ry = Eigen::AngleAxisd(tilt_up_rad, Vec3::UnitY()).toRotationMatrix();
  return rz * ry;
}

double RotorAeroLinearisation::dthrust_dv_axial(const Mat3& shaft) const {
  return jacobian.block<1, 3>(6, 0).dot(shaft.col(0));
}

RotorAero::RotorAero(RotorDefinition def) : def_(std::move(def)) {
  ErrorList errs;
  const char* w = "rotor";
  errs.check(def_.n_blades >= 1 && def_.n_blades <= kMaxBlades, w, "n_blades", def_.n_blades, "1 .. 8");
  errs.check(std::isfinite(def_.hub_radius_m) && def_.hub_radius_m >= 0.0, w, "hub_radius_m", def_.hub_radius_m, ">= 0");
  errs.check(std::isfinite(def_.precone_rad) && std::abs(def_.precone_rad) < 0.25 * kPi, w, "precone_rad",
             def_.precone_rad, "|precone| < 45 deg");
  errs.check(def_.air_density_kgm3 > 0.0 && std::isfinite(def_.air_density_kgm3), w, "air_density_kgm3",
             def_.air_density_kgm3, "> 0");
  errs.check(def_.kinematic_viscosity_m2s > 0.0 && std::isfinite(def_.kinematic_viscosity_m2s), w,
             "kinematic_viscosity_m2s", def_.kinematic_viscosity_m2s, "> 0");
  if (def_.airfoils.empty()) errs.add("rotor.airfoils: none given; expected at least one polar");
  errs.throw_if_any();
  def_.blade.validate(def_.airfoils.size(), "rotor.blade");
  def_.bem.validate("rotor.bem");
  def_.dynamic_inflow.validate("rotor.bem.dynamic_inflow");
  def_.dynamic_stall.validate("rotor.bem.dynamic_stall");
  def_.tower.validate("rotor.tower");
  if (def_.dynamic_stall.model == DynamicStallModel::oye)
    for (const AirfoilPolar& p : def_.airfoils) separation_.emplace_back(p, def_.dynamic_stall);
  if (def_.dynamic_stall.model == DynamicStallModel::beddoes_leishman)
    for (const AirfoilPolar& p : def_.airfoils) bl_.emplace_back(p, def_.dynamic_stall.speed_of_sound_mps);
  if (def_.hub_radius_m + def_.blade.nodes.front().span_m <= 0.0)
    throw InputError("rotor: the first blade node is on the shaft axis (hub radius + span = 0); expected > 0");
  const auto& n = def_.blade.nodes;
  const std::size_t N = n.size();
  weight_m_.assign(N, 0.0);
  for (std::size_t j = 0; j + 1 < N; ++j) {
    const double h = n[j + 1].span_m - n[j].span_m;
    weight_m_[j] += 0.5 * h;
    weight_m_[j + 1] += 0.5 * h;
  }
}

RotorAeroOutput RotorAero::make_output() const {
  RotorAeroOutput out;
  out.n_blades = def_.n_blades;
  out.n_nodes = static_cast<int>(def_.blade.nodes.size());
  out.nodes.assign(static_cast<std::size_t>(out.n_blades * out.n_nodes), BladeNodeOutput{});
  if (!bl_.empty()) out.bl.assign(out.nodes.size(), BeddoesLeishmanState{});
  return out;
}

namespace {

struct BladeFrame {
  Vec3 e_r, e_s, e_n, e_t;
};

BladeFrame blade_frame(const Mat3& S, double psi, double precone) {
  const Vec3 xs = S.col(0), ys = S.col(1), zs = S.col(2);
  BladeFrame f;
  f.e_r = std::cos(psi) * zs - std::sin(psi) * ys;
  const double cb = std::cos(precone), sb = std::sin(precone);
  f.e_s = cb * f.e_r + sb * xs;
  f.e_n = cb * xs - sb * f.e_r;
  f.e_t = xs.cross(f.e_r);
  return f;
}

/// Aerodynamic-centre offset from the pitch axis, pitched: at zero pitch crv along e_n, swp along
/// -e_t; pitch turns them about -e_s (e_t -> cos e_t - sin e_n).
Vec3 ac_offset(const BladeFrame& f, const BladeNode& n, double pitch) {
  const double c = std::cos(pitch), s = std::sin(pitch);
  return c * (n.crv_ac_m * f.e_n - n.swp_ac_m * f.e_t) + s * (n.crv_ac_m * f.e_t + n.swp_ac_m * f.e_n);
}

double local_radius(const Vec3& r, const Vec3& xs) { return (r - r.dot(xs) * xs).norm(); }

}  // namespace

void RotorAero::evaluate(const RotorKinematics& kin, const WindField& wind, double t_s, RotorAeroOutput& out) const {
  evaluate_impl(kin, wind, t_s, nullptr, false, out);
}

void RotorAero::check_state(const UnsteadyAeroState& state) const {
  if (state.n_blades != def_.n_blades || state.n_nodes != static_cast<int>(def_.blade.nodes.size()) ||
      state.nodes.size() != static_cast<std::size_t>(state.n_blades * state.n_nodes) ||
      state.bl.size() != (bl_.empty() ? 0 : state.nodes.size()))
    throw Error("RotorAero::evaluate: the state was not made by this rotor's make_state()");
}

void RotorAero::evaluate(const RotorKinematics& kin, const WindField& wind, double t_s, const UnsteadyAeroState& state,
                         RotorAeroOutput& out) const {
  check_state(state);
  evaluate_impl(kin, wind, t_s, &state, false, out);
}

void RotorAero::evaluate_held(const RotorKinematics& kin, const WindField& wind, double t_s,
                              RotorAeroOutput& out) const {
  evaluate_impl(kin, wind, t_s, nullptr, out.holds_solution, out);
}

void RotorAero::evaluate_held(const RotorKinematics& kin, const WindField& wind, double t_s,
                              const UnsteadyAeroState& state, RotorAeroOutput& out) const {
  check_state(state);
  evaluate_impl(kin, wind, t_s, &state, out.holds_solution, out);
}

UnsteadyAeroState RotorAero::make_state() const {
  UnsteadyAeroState st;
  st.n_blades = def_.n_blades;
  st.n_nodes = static_cast<int>(def_.blade.nodes.size());
  st.nodes.assign(static_cast<std::size_t>(st.n_blades * st.n_nodes), UnsteadyNodeState{});
  if (!bl_.empty()) st.bl.assign(st.nodes.size(), BeddoesLeishmanState{});
  return st;
}

void RotorAero::advance(UnsteadyAeroState& state, const RotorAeroOutput& accepted) const {
  if (state.nodes.size() != accepted.nodes.size())
    throw Error("RotorAero::advance: the state and the output are not of this rotor (make_state, make_output)");
  for (std::size_t i = 0; i < state.nodes.size(); ++i) state.nodes[i] = accepted.nodes[i].unsteady;
  if (state.bl.size() != accepted.bl.size())
    throw Error("RotorAero::advance: the state and the output are not of this rotor (make_state, make_output)");
  state.bl = accepted.bl;
  state.time_s = accepted.time_s;
  state.initialised = true;
}

void RotorAero::evaluate_impl(const RotorKinematics& kin, const WindField& wind, double t_s,
                              const UnsteadyAeroState* state, bool hold, RotorAeroOutput& out) const {
  const int B = def_.n_blades;
  const int N = static_cast<int>(def_.blade.nodes.size());
  if (out.n_blades != B || out.n_nodes != N || out.nodes.size() != static_cast<std::size_t>(B * N) ||
      out.bl.size() != (bl_.empty() ? 0 : out.nodes.size()))
    throw Error("RotorAero::evaluate: the output was not made by this rotor's make_output()");
  if (def_.tower.influences_inflow() && (kin.tower.top_m - kin.tower.base_m).norm() < 1e-6)
    throw Error("RotorAero::evaluate: tower influence is on but kin.tower (the tower's axis) is not set");
  out.time_s = t_s;
  const DiscInflow disc = node_inflow(kin, wind, t_s, out);
  const double a_sum = hold ? hold_induction(kin, out) : solve_induction(kin, disc.skew_dir, out);
  // The unsteady models only: the induction and the lift from the states (only read).
  const bool dbemt = def_.dynamic_inflow.on() && state != nullptr;
  const bool dstall = def_.dynamic_stall.on() && state != nullptr;
  if (dbemt || dstall) {
    const DynamicInflowOptions& di = def_.dynamic_inflow;
    const double tau1 = di.tau1_const_s > 0.0
                            ? di.tau1_const_s
                            : oye_tau1_s(a_sum / (B * N), disc.r_tip_blade1_m, out.v_avg_xh_ms);
    out.tau1_s = dbemt ? tau1 : 0.0;
    apply_unsteady(kin, t_s, *state, dbemt, dstall, tau1, out);
  } else {
    out.tau1_s = 0.0;
  }
  integrate_loads(kin, out);
  rotor_coefficients(kin, disc.r_tip_blade1_m, out);
}

// Pass 1: kinematics and undisturbed relative wind at every node (with the tower's influence on
// the inflow if on); disc average (AeroDyn V_DiskAvg, from the undisturbed wind).
RotorAero::DiscInflow RotorAero::node_inflow(const RotorKinematics& kin, const WindField& wind, double t_s,
                                             RotorAeroOutput& out) const {
  const int B = def_.n_blades;
  const int N = static_cast<int>(def_.blade.nodes.size());
  const Mat3& S = kin.shaft_orientation;
  const Vec3 xs = S.col(0);
  const Vec3 omega_rot = kin.rotor_speed_rads * xs;
  const auto& nodes = def_.blade.nodes;
  const bool tower_on = def_.tower.influences_inflow();
  DiscInflow disc;
  Vec3 v_sum = Vec3::Zero();
  for (int k = 0; k < B; ++k) {
    const double psi = kin.azimuth_rad + 2.0 * kPi * k / B;
    const BladeFrame f = blade_frame(S, psi, def_.precone_rad);
    for (int j = 0; j < N; ++j) {
      const BladeNode& n = nodes[static_cast<std::size_t>(j)];
      Vec3 r = (def_.hub_radius_m + n.span_m) * f.e_s + ac_offset(f, n, kin.pitch_rad[static_cast<std::size_t>(k)]);
      Vec3 e_n = f.e_n, v_def = Vec3::Zero();
      if (kin.deflection) {  // the elastic blade: deflected position, its rate, the flapwise slope
        const BladeNodeDeflection& d = kin.deflection->node(k, j);
        r += d.d_n_m * f.e_n + d.d_t_m * f.e_t;
        v_def = d.v_n_ms * f.e_n + d.v_t_ms * f.e_t;
        e_n = (f.e_n - d.slope_n * f.e_s).normalized();
      }
      const Vec3 x = kin.hub_position_m + r;
      const Vec3 v_struct = kin.hub_velocity_ms + kin.hub_omega_rads.cross(r) + omega_rot.cross(r) + v_def;
      const Vec3 v_wind = wind.velocity(t_s, x);
      Vec3 v_rel = v_wind - v_struct;
      BladeNodeOutput& o = out.node(k, j);
      o.position_m = x;
      v_sum += v_rel;
      o.tower_disturbance_ms = Vec3::Zero();
      if (tower_on) {
        o.tower_disturbance_ms = tower_inflow_disturbance(def_.tower, kin.tower, x, wind, t_s);
        v_rel += o.tower_disturbance_ms;
      }
      o.vx_ms = v_rel.dot(e_n);
      o.vy_ms = -v_rel.dot(f.e_t);
      if (k == 0 && j == N - 1) disc.r_tip_blade1_m = local_radius(r, xs);
    }
  }
  const Vec3 v_avg = v_sum / static_cast<double>(B * N);
  out.v_avg_xh_ms = v_avg.dot(xs);
  const Vec3 v_ip = v_avg - out.v_avg_xh_ms * xs;
  const double v_ip_norm = v_ip.norm();
  out.skew_rad = std::atan2(v_ip_norm, out.v_avg_xh_ms);
  disc.skew_dir = v_ip_norm > 1e-12 ? Vec3(v_ip / v_ip_norm) : Vec3::Zero();
  return disc;
}

// Pass 2: the quasi-steady induction solve of every element, blade k at its own pitch.
double RotorAero::solve_induction(const RotorKinematics& kin, const Vec3& skew_dir, RotorAeroOutput& out) const {
  const int B = def_.n_blades;
  const int N = static_cast<int>(def_.blade.nodes.size());
  const Mat3& S = kin.shaft_orientation;
  const Vec3 xs = S.col(0);
  const auto& nodes = def_.blade.nodes;
  out.n_not_converged = 0;
  const bool warm = def_.bem.warm_start && out.holds_solution;
  double a_sum = 0.0;
  for (int k = 0; k < B; ++k) {
    const double psi = kin.azimuth_rad + 2.0 * kPi * k / B;
    const double pitch = kin.pitch_rad[static_cast<std::size_t>(k)];
    const BladeFrame f = blade_frame(S, psi, def_.precone_rad);
    const double r_hub = local_radius(def_.hub_radius_m * f.e_s, xs);
    const double r_tip = local_radius(out.node(k, N - 1).position_m - kin.hub_position_m, xs);
    const double skew_az = std::atan2(skew_dir.dot(f.e_t), skew_dir.dot(f.e_r));
    for (int j = 0; j < N; ++j) {
      const BladeNode& n = nodes[static_cast<std::size_t>(j)];
      BladeNodeOutput& o = out.node(k, j);
      ElementGeometry g;
      g.r_m = local_radius(o.position_m - kin.hub_position_m, xs);
      g.r_tip_m = r_tip;
      g.r_hub_m = r_hub;
      g.chord_m = n.chord_m;
      g.theta_rad = n.twist_rad + pitch;
      g.n_blades = B;
      ElementInflow in;
      in.vx_ms = o.vx_ms;
      in.vy_ms = o.vy_ms;
      in.skew_rad = out.skew_rad;
      in.skew_azimuth_rad = skew_az;
      std::optional<double> guess;
      if (warm && (o.region == BemRegion::momentum || o.region == BemRegion::high_induction ||
                   o.region == BemRegion::propeller_brake))
        guess = o.phi_root_q1_rad;
      const ElementSolution s =
          solve_element(g, in, def_.airfoils[static_cast<std::size_t>(n.airfoil)], def_.bem, guess);
      if (!s.converged()) ++out.n_not_converged;
      o.alpha_rad = s.alpha_rad;
      o.phi_rad = s.phi_rad;
      o.phi_root_rad = s.phi_root_rad;
      o.phi_root_q1_rad = s.phi_root_q1_rad;
      o.a = o.a_qs = s.a;
      o.ap = o.ap_qs = s.ap;
      o.vrel_ms = s.w_ms;
      o.cl = s.cl;
      o.cd = s.cd;
      o.cm = s.cm;
      o.residual = s.residual;
      o.region = s.region;
      o.r_over_R = g.r_m / r_tip;
      a_sum += s.a;
    }
  }
  out.holds_solution = true;
  return a_sum;
}

// Pass 2, held (evaluate_held): each element keeps its induction factors and follows the new inflow.
double RotorAero::hold_induction(const RotorKinematics& kin, RotorAeroOutput& out) const {
  const int B = def_.n_blades;
  const int N = static_cast<int>(def_.blade.nodes.size());
  const Vec3 xs = kin.shaft_orientation.col(0);
  const auto& nodes = def_.blade.nodes;
  double a_sum = 0.0;
  for (int k = 0; k < B; ++k) {
    const double pitch = kin.pitch_rad[static_cast<std::size_t>(k)];
    const double r_tip = local_radius(out.node(k, N - 1).position_m - kin.hub_position_m, xs);
    for (int j = 0; j < N; ++j) {
      const BladeNode& n = nodes[static_cast<std::size_t>(j)];
      BladeNodeOutput& o = out.node(k, j);
      // a_qs, ap_qs are 0 where the solve found no induction (or fell back to none): then
      // phi = atan2(Vx, Vy) and W = |V|, as the solve gives there.
      const double a = o.a_qs, ap = o.ap_qs;
      const double ux = o.vx_ms * (1.0 - a), uy = o.vy_ms * (1.0 + ap);
      o.phi_rad = std::atan2(ux, uy);
      o.vrel_ms = std::hypot(ux, uy);
      o.alpha_rad = wrap_to_pi(o.phi_rad - (n.twist_rad + pitch));
      const AirfoilCoefficients co = def_.airfoils[static_cast<std::size_t>(n.airfoil)].at(o.alpha_rad);
      o.cl = co.cl;
      o.cd = co.cd;
      o.cm = co.cm;
      o.a = a;
      o.ap = ap;
      o.r_over_R = local_radius(o.position_m - kin.hub_position_m, xs) / r_tip;
      a_sum += a;
    }
  }
  return a_sum;
}

// Pass 3 (unsteady models only): the induction and the lift from the states, integrated exactly
// from state.time_s to t_s with this evaluation's quasi-steady values.
void RotorAero::apply_unsteady(const RotorKinematics& kin, double t_s, const UnsteadyAeroState& state, bool dbemt,
                               bool dstall, double tau1, RotorAeroOutput& out) const {
  const int B = def_.n_blades;
  const int N = static_cast<int>(def_.blade.nodes.size());
  const auto& nodes = def_.blade.nodes;
  const bool init = state.initialised;
  const double h = init ? std::max(0.0, t_s - state.time_s) : 0.0;
  for (int k = 0; k < B; ++k) {
    const double pitch = kin.pitch_rad[static_cast<std::size_t>(k)];
    for (int j = 0; j < N; ++j) {
      const BladeNode& n = nodes[static_cast<std::size_t>(j)];
      BladeNodeOutput& o = out.node(k, j);
      const UnsteadyNodeState& prev = state.nodes[static_cast<std::size_t>(k * N + j)];
      UnsteadyNodeState& now = o.unsteady;
      now.w_qs_ms = {-o.a_qs * o.vx_ms, o.ap_qs * o.vy_ms};
      if (dbemt) {
        dynamic_inflow_node(n, pitch, prev, init, h, tau1, o);
      } else {
        now.w_int_ms = now.w_ms = now.w_qs_ms;
      }
      if (dstall && !bl_.empty()) {
        now.f_st = now.f = 0.0;
        beddoes_leishman_node(n, static_cast<std::size_t>(k * N + j), state, h, o, out);
      } else if (dstall) {
        dynamic_stall_node(n, prev, init, h, o);
      } else {
        now.f_st = now.f = 0.0;
      }
    }
  }
}

// Øye's dynamic inflow at one element: the induced velocities lagged from `prev`, then the inflow
// angle, the relative speed and the polar's coefficients from them.
void RotorAero::dynamic_inflow_node(const BladeNode& n, double pitch, const UnsteadyNodeState& prev, bool init,
                                    double h, double tau1, BladeNodeOutput& o) const {
  const DynamicInflowOptions& di = def_.dynamic_inflow;
  UnsteadyNodeState& now = o.unsteady;
  const double tau2 = oye_tau2_s(tau1, o.r_over_R);
  for (int c = 0; c < 2; ++c) {
    const std::size_t cc = static_cast<std::size_t>(c);
    if (!init) {
      now.w_int_ms[cc] = now.w_ms[cc] = now.w_qs_ms[cc];
    } else {
      const OyeLagValues v =
          oye_lag_step(prev.w_int_ms[cc], prev.w_ms[cc], prev.w_qs_ms[cc], now.w_qs_ms[cc], h, tau1, tau2, di.k);
      now.w_int_ms[cc] = v.w_int;
      now.w_ms[cc] = v.w;
    }
  }
  const double vx = o.vx_ms + now.w_ms[0], vy = o.vy_ms + now.w_ms[1];
  const double phi = std::atan2(vx, vy);
  const double w = std::hypot(vx, vy);
  o.a = std::abs(o.vx_ms) > 1e-9 ? -now.w_ms[0] / o.vx_ms : 0.0;
  o.ap = std::abs(o.vy_ms) > 1e-9 ? now.w_ms[1] / o.vy_ms : 0.0;
  o.phi_rad = phi;
  o.vrel_ms = w;
  o.alpha_rad = wrap_to_pi(phi - (n.twist_rad + pitch));
  const AirfoilCoefficients co = def_.airfoils[static_cast<std::size_t>(n.airfoil)].at(o.alpha_rad);
  o.cl = co.cl;
  o.cd = co.cd;
  o.cm = co.cm;
}

// Øye's dynamic stall at one element: the separation function lagged from `prev` on the chord's
// convection time at the element's relative speed, and the lift from it.
void RotorAero::dynamic_stall_node(const BladeNode& n, const UnsteadyNodeState& prev, bool init, double h,
                                   BladeNodeOutput& o) const {
  UnsteadyNodeState& now = o.unsteady;
  const SeparationValues sv = separation_[static_cast<std::size_t>(n.airfoil)].at(o.alpha_rad);
  now.f_st = sv.f_st;
  if (!init) {
    now.f = sv.f_st;
  } else {
    const double tau = def_.dynamic_stall.tau_factor * n.chord_m / std::max(o.vrel_ms, 1e-3);
    now.f = lag_step(prev.f, prev.f_st, sv.f_st, h, tau);
  }
  o.cl = SeparationPolar::dynamic_cl(o.cl, now.f, sv);
}

// Beddoes-Leishman at one element: one step of the model from the committed state over h (the
// first step from an uninitialised state starts it at the static polar, as AeroDyn's first pass).
void RotorAero::beddoes_leishman_node(const BladeNode& n, std::size_t i, const UnsteadyAeroState& state, double h,
                                      BladeNodeOutput& o, RotorAeroOutput& out) const {
  const BeddoesLeishman& m = bl_[static_cast<std::size_t>(n.airfoil)];
  const BeddoesLeishmanState& prev = state.initialised ? state.bl[i] : BeddoesLeishmanState{};
  const BeddoesLeishmanResult r = m.step(prev, o.alpha_rad, o.vrel_ms, n.chord_m, h, out.bl[i]);
  o.cl = r.cl;
  o.cd = r.cd;
  o.cm = r.cm;
}

// Pass 4: loads per length and their integration over the span (trapezoidal): the hub wrench and
// each blade's root moments.
void RotorAero::integrate_loads(const RotorKinematics& kin, RotorAeroOutput& out) const {
  const int B = def_.n_blades;
  const int N = static_cast<int>(def_.blade.nodes.size());
  const Mat3& S = kin.shaft_orientation;
  const auto& nodes = def_.blade.nodes;
  const double rho = def_.air_density_kgm3;
  Wrench total;
  for (int k = 0; k < B; ++k) {
    const double psi = kin.azimuth_rad + 2.0 * kPi * k / B;
    const BladeFrame f = blade_frame(S, psi, def_.precone_rad);
    const Vec3 r_root = def_.hub_radius_m * f.e_s;
    Vec3 m_root = Vec3::Zero();
    for (int j = 0; j < N; ++j) {
      const BladeNode& n = nodes[static_cast<std::size_t>(j)];
      BladeNodeOutput& o = out.node(k, j);
      const Vec3 r = o.position_m - kin.hub_position_m;
      const double sp = std::sin(o.phi_rad), cp = std::cos(o.phi_rad);
      const double cn = o.cl * cp + o.cd * sp, ct = o.cl * sp - o.cd * cp;
      const double q = 0.5 * rho * o.vrel_ms * o.vrel_ms;
      o.fn_Nm = q * n.chord_m * cn;
      o.ft_Nm = q * n.chord_m * ct;
      o.mp_Nmm = q * n.chord_m * n.chord_m * o.cm;
      const double wj = weight_m_[static_cast<std::size_t>(j)];
      const Vec3 e_n = kin.deflection ? Vec3((f.e_n - kin.deflection->node(k, j).slope_n * f.e_s).normalized()) : f.e_n;
      const Vec3 fvec = wj * (o.fn_Nm * e_n + o.ft_Nm * f.e_t);
      const Vec3 mvec = wj * o.mp_Nmm * f.e_s;
      total.force_N += fvec;
      total.moment_Nm += r.cross(fvec) + mvec;
      m_root += (r - r_root).cross(fvec) + mvec;
    }
    out.root_oop_moment_Nm[static_cast<std::size_t>(k)] = -m_root.dot(f.e_t);
    out.root_ip_moment_Nm[static_cast<std::size_t>(k)] = m_root.dot(f.e_n);
  }
  for (int k = B; k < kMaxBlades; ++k) {
    out.root_oop_moment_Nm[static_cast<std::size_t>(k)] = 0.0;
    out.root_ip_moment_Nm[static_cast<std::size_t>(k)] = 0.0;
  }
  out.hub_wrench = total;
}

// The rotor's totals along the shaft and its coefficients on the disc-averaged wind.
void RotorAero::rotor_coefficients(const RotorKinematics& kin, double r_tip_blade1, RotorAeroOutput& out) const {
  const Vec3 xs = kin.shaft_orientation.col(0);
  const double rho = def_.air_density_kgm3;
  const Wrench& total = out.hub_wrench;
  out.thrust_N = total.force_N.dot(xs);
  out.torque_Nm = total.moment_Nm.dot(xs);
  out.power_W = out.torque_Nm * kin.rotor_speed_rads;
  out.swept_area_m2 = kPi * r_tip_blade1 * r_tip_blade1;
  const double v = out.v_avg_xh_ms;
  if (std::abs(v) > 1e-6) {
    const double qa = 0.5 * rho * out.swept_area_m2 * v * v;
    out.ct = out.thrust_N / qa;
    out.cp = out.power_W / (qa * v);
    out.tsr = kin.rotor_speed_rads * r_tip_blade1 / v;
  } else {
    out.ct = out.cp = out.tsr = 0.0;
  }
}

RotorAeroLinearisation RotorAero::linearise(const RotorKinematics& kin0, const WindField& wind, double t_s,
                                            RotorAeroOutput& work, int n_azimuth) const {
  if (n_azimuth < 1) n_azimuth = 1;
  RotorAeroLinearisation lin;
  auto outputs = [&](const RotorKinematics& k) {
    evaluate(k, wind, t_s, work);
    Eigen::Matrix<double, 8, 1> y;
    y << work.hub_wrench.force_N, work.hub_wrench.moment_Nm, work.thrust_N, work.torque_Nm;
    return y;
  };
  // Steps: small against the wind and tip speeds, large against the solver tolerance (1e-10 rad).
  const double hv = 1e-3, hw = 1e-4, hr = 1e-4, hp = 1e-4;
  for (int ia = 0; ia < n_azimuth; ++ia) {
    RotorKinematics kin = kin0;
    kin.azimuth_rad = kin0.azimuth_rad + 2.0 * kPi / def_.n_blades * ia / n_azimuth;
    for (int i = 0; i < 8; ++i) {
      RotorKinematics kp = kin, km = kin;
      double h = 0.0;
      if (i < 3) {
        h = hv;
        kp.hub_velocity_ms[i] += h;
        km.hub_velocity_ms[i] -= h;
      } else if (i < 6) {
        h = hw;
        kp.hub_omega_rads[i - 3] += h;
        km.hub_omega_rads[i - 3] -= h;
      } else if (i == 6) {
        h = hr;
        kp.rotor_speed_rads += h;
        km.rotor_speed_rads -= h;
      } else {
        h = hp;
        for (int b = 0; b < def_.n_blades; ++b) {
          kp.pitch_rad[static_cast<std::size_t>(b)] += h;
          km.pitch_rad[static_cast<std::size_t>(b)] -= h;
        }
      }
      lin.jacobian.col(i) += (outputs(kp) - outputs(km)) / (2.0 * h * n_azimuth);
    }
  }
  evaluate(kin0, wind, t_s, work);  // leave the operating point's loads in `work`
  return lin;
}

}  // namespace fowt::aero
