#pragma once
/// \file BEM loads of a rigid rotor moving with its shaft (AeroDyn v15 with Wake_Mod 1, BEM_Mod 1):
/// quasi-steady by default; options (RotorDefinition, all off by default): Øye's dynamic inflow
/// (DBEMT, dynamic_inflow.hpp), Øye's dynamic stall (UA_Mod 6 style, dynamic_stall.hpp), whose
/// states live in an UnsteadyAeroState (unsteady_aero_state.hpp), and the tower's potential flow and
/// shadow on the inflow (tower_influence.hpp). The element solve is warm-started from the previous
/// evaluation held in the output (BemOptions::warm_start).
///
/// Each node's position and velocity come from the shaft frame's motion plus the rotation about the shaft, so platform and tower motion give
/// aerodynamic damping without a coefficient.
///
/// Frames (global frame as docs/conventions.md: x downwind nominal, z up):
/// - Shaft frame (non-rotating), columns of `shaft_orientation`: x_s along the shaft pointing
///   downwind (from the rotor towards the nacelle; OpenFAST's xs), z_s the direction of blade 1 at
///   azimuth 0 without precone (up for an untilted, unyawed rotor), y_s = z_s x x_s.
///   For yaw psi_y and a tilt t (upwind end up, docs/conventions.md), shaft_orientation = Rz(psi_y) Ry(t).
/// - The rotor spins about +x_s (clockwise looking downwind); blade k (0-based) is at azimuth
///   psi + 2 pi k / B, radial direction e_r = cos(psi_k) z_s - sin(psi_k) y_s (azimuth 0 = blade 1 up).
/// - Precone beta (OpenFAST's PreCone sign: + tips downwind; the NREL 5 MW has -2.5 deg):
///   span axis e_s = cos(beta) e_r + sin(beta) x_s, out-of-plane normal e_n = cos(beta) x_s - sin(beta) e_r,
///   in-plane e_t = x_s x e_r (the direction the blade moves). Blade pitch (+ to feather) turns the
///   section about -e_s; it turns the AC offsets (BlCrvAC along e_n, BlSwpAC along -e_t at zero pitch) too.
#include <array>
#include <vector>

#include "aero/airfoil_polar.hpp"
#include "aero/beddoes_leishman.hpp"
#include "aero/blade_deflection.hpp"
#include "aero/bem_element.hpp"
#include "aero/blade_definition.hpp"
#include "aero/dynamic_inflow.hpp"
#include "aero/dynamic_stall.hpp"
#include "aero/tower_aero_definition.hpp"
#include "aero/tower_influence.hpp"
#include "aero/unsteady_aero_state.hpp"
#include "aero/wind_field.hpp"
#include "core/types.hpp"
#include "core/wrench.hpp"

namespace fowt::aero {

inline constexpr int kMaxBlades = 8;

/// The rotor as data (validated by RotorAero's constructor).
struct RotorDefinition {
  int n_blades = 3;                          ///< 1 .. kMaxBlades
  double hub_radius_m = 0.0;                 ///< apex to blade root along the span axis [m] (HubRad), >= 0
  double precone_rad = 0.0;                  ///< OpenFAST sign, + tips downwind [rad] (PreCone), |.| < 45 deg
  BladeDefinition blade;                     ///< the same for every blade
  std::vector<AirfoilPolar> airfoils;        ///< indexed by BladeNode::airfoil
  double air_density_kgm3 = 1.225;           ///< (AirDens) > 0
  double kinematic_viscosity_m2s = 1.464e-5; ///< (KinVisc) > 0; kept for Reynolds-number outputs/tables
  BemOptions bem;
  DynamicInflowOptions dynamic_inflow;       ///< Øye's dynamic inflow (DBEMT_Mod); default none
  DynamicStallOptions dynamic_stall;         ///< Øye's (UA_Mod 6) or Beddoes-Leishman's (UA_Mod 3) dynamic stall; default none
  TowerAeroDefinition tower;                 ///< tower geometry; potential flow / shadow on the blade inflow (default off)
  bool operator==(const RotorDefinition&) const = default;
};

/// Motion of the rotor, global frame.
struct RotorKinematics {
  Vec3 hub_position_m = Vec3::Zero();        ///< rotor apex [m]
  Mat3 shaft_orientation = Mat3::Identity(); ///< columns x_s, y_s, z_s (see the file comment)
  Vec3 hub_velocity_ms = Vec3::Zero();       ///< velocity of the apex, non-rotating shaft frame motion [m/s]
  Vec3 hub_omega_rads = Vec3::Zero();        ///< angular velocity of the shaft frame (platform + tower) [rad/s]
  double azimuth_rad = 0.0;                  ///< blade 1 azimuth, 0 = up [rad]
  double rotor_speed_rads = 0.0;             ///< about +x_s [rad/s]
  std::array<double, kMaxBlades> pitch_rad{};///< per blade, + to feather [rad]
  TowerAxis tower;                           ///< the tower's current axis (only read with tower influence on)
  /// The elastic blades' deflection at the nodes (blade_deflection.hpp), not owned; null: rigid
  /// blades. Sized for this rotor (n_blades x the blade's nodes) when set.
  const BladeDeflection* deflection = nullptr;

  void set_collective_pitch(double pitch_rad_all) { pitch_rad.fill(pitch_rad_all); }
  bool operator==(const RotorKinematics&) const = default;
};

/// Shaft orientation for a yaw angle (about z) and a tilt, upwind end up (NREL 5 MW: 5 deg).
Mat3 shaft_orientation(double yaw_rad, double tilt_up_rad);

/// One node of one blade.
struct BladeNodeOutput {
  double alpha_rad = 0.0, phi_rad = 0.0;  ///< angle of attack, inflow angle [rad]
  double phi_root_rad = 0.0;              ///< root of the BEM residual before the skew correction [rad]
  double phi_root_q1_rad = 0.0;           ///< the same mirrored into the first quadrant of (Vx, Vy): the warm start's guess [rad]
  double a = 0.0, ap = 0.0;               ///< axial, tangential induction used for the loads [-]
  double a_qs = 0.0, ap_qs = 0.0;         ///< quasi-steady BEM induction (= a, ap without dynamic inflow) [-]
  double r_over_R = 0.0;                  ///< local radius / tip radius [-]
  double vrel_ms = 0.0;                   ///< relative speed with induction [m/s]
  double vx_ms = 0.0, vy_ms = 0.0;        ///< inflow components without induction (see ElementInflow) [m/s]
  double cl = 0.0, cd = 0.0, cm = 0.0;    ///< [-]
  double fn_Nm = 0.0;                     ///< force per length along e_n (out of plane, + downwind) [N/m]
  double ft_Nm = 0.0;                     ///< force per length along e_t (in plane, + driving) [N/m]
  double mp_Nmm = 0.0;                    ///< pitching moment per length about e_s (+ nose up) [N m/m]
  double residual = 0.0;                  ///< |BEM residual| at the solution [-]
  BemRegion region = BemRegion::no_induction;
  Vec3 position_m = Vec3::Zero();         ///< aerodynamic centre, global [m]
  Vec3 tower_disturbance_ms = Vec3::Zero();  ///< tower potential flow + shadow added to the inflow, global [m/s]
  UnsteadyNodeState unsteady;             ///< the unsteady states integrated to this evaluation (RotorAero::advance commits them)
  bool operator==(const BladeNodeOutput&) const = default;
};

/// Everything one evaluation produces. Make it with RotorAero::make_output() (sized there; the
/// evaluation itself does not allocate).
struct RotorAeroOutput {
  Wrench hub_wrench;               ///< aerodynamic force and moment about the apex, global [N, N m]
  double thrust_N = 0.0;           ///< force along x_s (RtAeroFxh) [N]
  double torque_Nm = 0.0;          ///< moment about x_s (RtAeroMxh), + driving [N m]
  double power_W = 0.0;            ///< torque x rotor speed (RtAeroPwr) [W]
  double v_avg_xh_ms = 0.0;        ///< disc-averaged relative wind along x_s (RtVAvgxh), without the tower's disturbance [m/s]
  double cp = 0.0, ct = 0.0;       ///< on v_avg_xh and the swept area pi R_tip^2 (RtAeroCp, RtAeroCt) [-]
  double tsr = 0.0;                ///< Omega R_tip / v_avg_xh (RtTSR) [-]
  double skew_rad = 0.0;           ///< chi0 (RtSkew) [rad]
  double swept_area_m2 = 0.0;      ///< pi R_tip^2 with R_tip the tip's local radius [m^2]
  std::array<double, kMaxBlades> root_oop_moment_Nm{};  ///< about -e_t at the root, + bending downwind [N m]
  std::array<double, kMaxBlades> root_ip_moment_Nm{};   ///< about e_n at the root, + from driving forces [N m]
  int n_blades = 0, n_nodes = 0;
  double time_s = 0.0;             ///< time of the evaluation [s]
  double tau1_s = 0.0;             ///< Øye's tau1 of this evaluation (0 without dynamic inflow) [s]
  int n_not_converged = 0;         ///< elements whose solve fell back to no induction (expected 0)
  /// The nodes hold the roots of a previous evaluate(), used as the guesses of the next one when
  /// BemOptions::warm_start (the root nearest the previous one: continuous loads between nearby
  /// states). false after make_output(); set it false to force cold solves.
  bool holds_solution = false;
  std::vector<BladeNodeOutput> nodes;  ///< blade-major: node(k, j) = nodes[k * n_nodes + j]
  /// The Beddoes-Leishman states this evaluation stepped to, blade-major (advance commits them;
  /// sized by make_output only with that model on).
  std::vector<BeddoesLeishmanState> bl;

  const BladeNodeOutput& node(int blade, int j) const { return nodes[static_cast<std::size_t>(blade * n_nodes + j)]; }
  BladeNodeOutput& node(int blade, int j) { return nodes[static_cast<std::size_t>(blade * n_nodes + j)]; }
  bool operator==(const RotorAeroOutput&) const = default;
};

/// Derivatives of the loads about an operating point (central finite differences; the induction is
/// re-solved at every perturbation: the quasi-steady, "equilibrium wake" derivative).
/// y = [Fx Fy Fz Mx My Mz (hub wrench, global, about the apex), thrust, torque],
/// u = [hub velocity (3, global), hub angular velocity (3, global), rotor speed, collective pitch].
struct RotorAeroLinearisation {
  Eigen::Matrix<double, 8, 8> jacobian = Eigen::Matrix<double, 8, 8>::Zero();  ///< dy/du
  /// Aerodynamic damping about the apex: dW = -C [dv; domega] (the LinearContribution convention).
  Mat6 damping() const { return -jacobian.topLeftCorner<6, 6>(); }
  double dthrust_dv_axial(const Mat3& shaft) const;  ///< dT / d(v . x_s) [N s/m]
  double dtorque_drotor_speed() const { return jacobian(7, 6); }  ///< [N m s/rad]
  double dtorque_dpitch() const { return jacobian(7, 7); }        ///< [N m/rad]
  double dthrust_dpitch() const { return jacobian(6, 7); }        ///< [N/rad]
  bool operator==(const RotorAeroLinearisation&) const = default;
};

class RotorAero {
 public:
  /// Validates the definition (throws InputError listing every problem) and precomputes the
  /// integration weights (trapezoidal rule over the span, as AeroDyn's line-to-point load mapping
  /// of piecewise-linear loads).
  explicit RotorAero(RotorDefinition def);

  /// An output sized for this rotor (the only allocation).
  RotorAeroOutput make_output() const;

  /// Loads at time `t_s` for the motion `kin` in `wind`. Writes `out` (from make_output()); no heap
  /// allocation. Elements that cannot be solved (none are expected) fall back to no induction and
  /// are counted in out.n_not_converged. With BemOptions::warm_start and out.holds_solution, each
  /// element's solve starts from its previous root (out.node(k, j).phi_root_q1_rad): reuse one output
  /// along a path of nearby states (time steps, Newton iterations, finite differences) for
  /// continuity and speed.
  void evaluate(const RotorKinematics& kin, const WindField& wind, double t_s, RotorAeroOutput& out) const;

  /// The same with the unsteady models (dynamic inflow, dynamic stall) on: the induced velocities
  /// and separation functions are integrated exactly from `state` (at state.time_s) to `t_s` with
  /// this evaluation's quasi-steady values varying linearly in between (first_order_lag.hpp), and
  /// the loads use them; they are written to out.node(k, j).unsteady. `state` is only read, so trial
  /// states (Newton, finite differences) leave it as it is. An uninitialised state (make_state())
  /// is taken at equilibrium with this evaluation's inputs (quasi-steady loads). With the unsteady
  /// models off this is the quasi-steady evaluate(). No heap allocation.
  void evaluate(const RotorKinematics& kin, const WindField& wind, double t_s, const UnsteadyAeroState& state,
                RotorAeroOutput& out) const;

  /// The loads with the induction held, for the Newton iterations of a time step after its first
  /// (RotorCoupling::set_hold_induction): every element keeps the induction factors a, a' of the
  /// quasi-steady solve that `out` holds from a previous evaluate() (a_qs, ap_qs, after the skew
  /// correction) and takes its inflow angle, relative speed and polar coefficients at the new
  /// inflow, phi = atan2(Vx (1 - a), Vy (1 + a')), W = |(Vx (1 - a), Vy (1 + a'))|, without
  /// solving the BEM residual (about a tenth of the cost). At the inflow the induction was solved
  /// for, the loads are those of evaluate() to the solver's tolerance (the BEM's fixed point); the
  /// roots (the next warm start) and the residuals are left as the solve wrote them. Without a held
  /// solution (out.holds_solution false) it solves, as evaluate(). No heap allocation.
  void evaluate_held(const RotorKinematics& kin, const WindField& wind, double t_s, RotorAeroOutput& out) const;
  /// The same with the unsteady models: their quasi-steady inputs from the held induction.
  void evaluate_held(const RotorKinematics& kin, const WindField& wind, double t_s, const UnsteadyAeroState& state,
                     RotorAeroOutput& out) const;

  /// Unsteady states sized for this rotor, uninitialised (the only allocation).
  UnsteadyAeroState make_state() const;

  /// Once per accepted time step: commits the states that `accepted` (the evaluation at the end of
  /// the step, from `state`) integrated to accepted.time_s; marks the state initialised. Exact for
  /// any step (exponential integration of the lags), so stable for any dt.
  void advance(UnsteadyAeroState& state, const RotorAeroOutput& accepted) const;

  /// true if dynamic inflow or dynamic stall is on (the state matters).
  bool has_unsteady_states() const { return def_.dynamic_inflow.on() || def_.dynamic_stall.on(); }

  /// Finite-difference derivatives at `kin`, averaged over `n_azimuth` rotor positions spread
  /// evenly over one blade passage (1 = at kin.azimuth_rad only). `work` is scratch (make_output()).
  RotorAeroLinearisation linearise(const RotorKinematics& kin, const WindField& wind, double t_s,
                                   RotorAeroOutput& work, int n_azimuth = 1) const;

  const RotorDefinition& definition() const { return def_; }
  /// Tip radius from the apex along the span axis, hub radius + last span [m].
  double tip_radius_m() const { return def_.hub_radius_m + def_.blade.length_m(); }

 private:
  /// The passes of one evaluation (rotor_aero.cpp), in order.
  void evaluate_impl(const RotorKinematics& kin, const WindField& wind, double t_s, const UnsteadyAeroState* state,
                     bool hold, RotorAeroOutput& out) const;
  void check_state(const UnsteadyAeroState& state) const;
  struct DiscInflow {
    double r_tip_blade1_m = 0.0;    ///< local radius of blade 1's tip [m]
    Vec3 skew_dir = Vec3::Zero();   ///< unit in-plane direction of the disc-averaged wind (0 without skew)
    bool operator==(const DiscInflow&) const = default;
  };
  /// Node positions and inflow without induction; the disc average (v_avg_xh_ms, skew_rad).
  DiscInflow node_inflow(const RotorKinematics& kin, const WindField& wind, double t_s, RotorAeroOutput& out) const;
  /// The quasi-steady induction of every element; returns the sum of the axial inductions.
  double solve_induction(const RotorKinematics& kin, const Vec3& skew_dir, RotorAeroOutput& out) const;
  /// The same with every element's induction held from the last solve (evaluate_held).
  double hold_induction(const RotorKinematics& kin, RotorAeroOutput& out) const;
  /// Dynamic inflow and/or dynamic stall of every element from `state` to t_s.
  void apply_unsteady(const RotorKinematics& kin, double t_s, const UnsteadyAeroState& state, bool dbemt, bool dstall,
                      double tau1, RotorAeroOutput& out) const;
  void dynamic_inflow_node(const BladeNode& n, double pitch, const UnsteadyNodeState& prev, bool init, double h,
                           double tau1, BladeNodeOutput& o) const;
  void dynamic_stall_node(const BladeNode& n, const UnsteadyNodeState& prev, bool init, double h,
                          BladeNodeOutput& o) const;
  /// Beddoes-Leishman at element `i` (blade-major) from state.bl[i] over h; writes out.bl[i].
  void beddoes_leishman_node(const BladeNode& n, std::size_t i, const UnsteadyAeroState& state, double h,
                             BladeNodeOutput& o, RotorAeroOutput& out) const;
  /// Loads per length, the hub wrench and the blades' root moments.
  void integrate_loads(const RotorKinematics& kin, RotorAeroOutput& out) const;
  /// Thrust, torque, power and the rotor coefficients from the hub wrench.
  void rotor_coefficients(const RotorKinematics& kin, double r_tip_blade1, RotorAeroOutput& out) const;

  RotorDefinition def_;
  std::vector<double> weight_m_;  ///< trapezoidal weights per node [m]
  std::vector<SeparationPolar> separation_;  ///< per airfoil, with Øye's dynamic stall on
  std::vector<BeddoesLeishman> bl_;          ///< per airfoil, with Beddoes-Leishman on
};

}  // namespace fowt::aero
