#pragma once
/// \file The rotor's share of the coupled equations: one drivetrain DOF (rotor azimuth psi, speed
/// Omega, rigid shaft through a gearbox of ratio N) after the platform's six and the tower's modal
/// DOFs, and the aerodynamic loads of the BEM rotor on the tower top and the platform.
///
/// Kinematics (global frame): the apex rides on the tower-top node (platform pose, tower deflection
/// and top rotation), the shaft frame is the tower-top frame times the tilt; RotorAero gets the
/// apex's velocity and the shaft frame's angular velocity, so platform and tower motion change the
/// inflow and aerodynamic damping follows.
///
/// Dynamics. The rotor's and the generator's inertia about the shaft are part of the RNA rigid body
/// for the platform and tower rows; the spin adds, from T = 1/2 J (Omega + w . x_s)^2 + 1/2 J_g N^2 Omega^2,
///   M[psi, psi] = J + N^2 J_g,   M[psi, rot] = J x_s^T (global),   M[psi, eta] = J x_s^T R Phi_rot,top
/// (symmetric), the gyroscopic moment -w_s x (J Omega x_s) on the shaft frame, and
///   F[psi] = Q_aero - N Q_gen  (+ brake).
/// The aerodynamic hub wrench is applied at the apex: to the platform about its reference point and
/// to the tower modes as a generalised force at the top node. The controller's demands (generator
/// torque, the three blades' pitch) are held between controller samples (set_demands); blade k of
/// the BEM takes pitch k (individual pitch control; a collective demand sets the three equal, and
/// the BEM's arithmetic per blade is the same either way). The rotor's unsteady
/// aerodynamic states (if on) are read at every evaluation and committed once per accepted step
/// (accept). The tower's current axis (base and deflected top, with their velocities) goes to the
/// rotor with the kinematics, for its tower-influence option.
#include <array>
#include <limits>
#include <memory>
#include <optional>

#include "aero/rotor_aero.hpp"
#include "aero/wind_field.hpp"
#include "control/induction_generator.hpp"
#include "core/rigid_motion.hpp"
#include "core/state_archive.hpp"
#include "coupling/elastic_blades.hpp"
#include "coupling/tower_coupling.hpp"

namespace fowt::coupling {

/// A pitch angle per blade, + to feather [rad]: the controller interface's three
/// (control::ControllerOutput::pitch_demand_rad); a rotor has at most three blades here.
using BladePitch = std::array<double, 3>;

/// The drivetrain and where the rotor sits on the tower top.
struct DrivetrainDefinition {
  double rotor_inertia_kgm2 = 0.0;      ///< blades + hub about the shaft [kg m^2]
  double generator_inertia_kgm2 = 0.0;  ///< about the high-speed shaft [kg m^2]
  double gearbox_ratio = 1.0;           ///< N = generator speed / rotor speed [-]
  double generator_efficiency = 1.0;    ///< electrical / mechanical power [-]
  Vec3 apex_from_tower_top_m = Vec3::Zero();  ///< rotor apex in tower-top axes [m]
  double shaft_tilt_up_rad = 0.0;       ///< upwind end up (NREL 5 MW: 5 deg) [rad]
  /// Full torque of the high-speed-shaft brake [N m] (ServoDyn HSSBrTqF; NREL 5 MW 28,116.2),
  /// >= 0; 0 = no brake. Applied when the controller asks for it (a parked, braked rotor), as a
  /// Coulomb friction regularised over brake_slip_rads on the rotor speed: Q = -N Q_b tanh(Omega / slip).
  double brake_torque_hss_Nm = 0.0;
  double brake_slip_rads = 1e-3;        ///< regularisation of the brake's stick [rad/s], > 0
  /// Nacelle drag (AeroDyn NacelleDrag): drag area Cd A [m^2] (>= 0; 0 = none) acting at a point in
  /// tower-top axes, F = 1/2 rho Cd A |V| V on the wind relative to that point.
  double nacelle_cd_area_m2 = 0.0;
  Vec3 nacelle_drag_point_m = Vec3::Zero();
  /// A generator on the grid without a torque controller (ServoDyn VSContrl 0, GenModel 1 or 2;
  /// control/induction_generator.hpp): its torque is the law of the generator speed at every
  /// evaluation (implicit in the step), in place of a held controller demand; none = the demand.
  std::optional<control::InductionGeneratorDefinition> generator;
  bool operator==(const DrivetrainDefinition&) const = default;
};

/// Rotor state and loads at the last evaluation, for outputs and the controller.
struct RotorSnapshot {
  double azimuth_rad = 0.0;
  double rotor_speed_rads = 0.0;
  double gen_torque_Nm = 0.0;     ///< HSS: the held demand, or the generator law's (drivetrain.generator)
  BladePitch pitch_rad{};         ///< per blade, the held demand (the blades follow it: ideal actuator)
  double hub_wind_ms = 0.0;       ///< undisturbed wind speed at the apex
  Vec3 hub_wind_vector_ms = Vec3::Zero();  ///< undisturbed wind at the apex, global
  aero::RotorKinematics kin;
  aero::RotorAeroOutput aero;
  Wrench on_structure;            ///< what the rotor puts on the tower top, at the apex, global (aero + gyroscopic)
  Wrench tower_drag;              ///< the wind's drag on the tower and the nacelle (tower_influence.drag, nacelle_drag), about the platform reference point, global
  ElasticBladeSnapshot blades;    ///< elastic blades only (n_blades 0 otherwise)
  bool operator==(const RotorSnapshot&) const = default;
};

class RotorCoupling {
 public:
  RotorCoupling(std::shared_ptr<const aero::RotorAero> rotor, DrivetrainDefinition drive,
                std::shared_ptr<const aero::WindField> wind);

  const aero::RotorAero& rotor() const { return *rotor_; }
  const DrivetrainDefinition& drivetrain() const { return drive_; }
  const aero::WindField& wind() const { return *wind_; }
  /// J + N^2 J_g: the drivetrain's inertia on the rotor shaft [kg m^2].
  double drivetrain_inertia() const {
    return drive_.rotor_inertia_kgm2 + drive_.gearbox_ratio * drive_.gearbox_ratio * drive_.generator_inertia_kgm2;
  }
  /// J + N J_g: what couples the spin with the shaft frame's rotation [kg m^2].
  double spin_coupling_inertia() const {
    return drive_.rotor_inertia_kgm2 + drive_.gearbox_ratio * drive_.generator_inertia_kgm2;
  }

  /// Rotor kinematics from the platform motion and the tower's deflection state, blade k at pitch[k].
  aero::RotorKinematics kinematics(const RigidMotion& body, const TowerCoupling& tower, const Eigen::Ref<const VecX>& eta,
                                   const Eigen::Ref<const VecX>& eta_dot, double azimuth, double rotor_speed,
                                   const BladePitch& pitch) const;
  /// The same with every blade at one (collective) pitch.
  aero::RotorKinematics kinematics(const RigidMotion& body, const TowerCoupling& tower, const Eigen::Ref<const VecX>& eta,
                                   const Eigen::Ref<const VecX>& eta_dot, double azimuth, double rotor_speed,
                                   double pitch) const {
    return kinematics(body, tower, eta, eta_dot, azimuth, rotor_speed, BladePitch{pitch, pitch, pitch});
  }

  /// Adds the mass terms of the drivetrain DOF (index `i_psi`) with the platform (rows 0..5) and the
  /// tower modes (from `i_eta`).
  void add_mass(const Mat3& R, const TowerCoupling& tower, MatX& M, int i_eta, int i_psi) const;

  /// Aerodynamic, gyroscopic and drivetrain forces; fills `snap`. With elastic blades, `q_b`, `v_b`
  /// (n_blade_dofs() entries each) are their modal coordinates and rates, their DOFs from velocity
  /// index `i_b`: the BEM sees the deflected, moving blades, the blade rows get their forces and
  /// the hub the blades' reaction (elastic_blades.hpp). Without them (null) the blades are
  /// evaluated undeflected and their rows are left alone (the linearisation's rotor forces).
  void add_forces(double t_s, const RigidMotion& body, const TowerCoupling& tower, const Eigen::Ref<const VecX>& eta,
                  const Eigen::Ref<const VecX>& eta_dot, double azimuth, double rotor_speed, VecX& F, int i_eta,
                  int i_psi, RotorSnapshot& snap, const double* q_b = nullptr, const double* v_b = nullptr,
                  int i_b = -1) const;

  /// The elastic blades (null: rigid), set by the builder before the rotor is added to a platform.
  void set_elastic_blades(std::shared_ptr<const ElasticBlades> b);
  const ElasticBlades* elastic_blades() const { return blades_.get(); }
  int n_blade_dofs() const { return blades_ ? blades_->n_dofs() : 0; }
  /// The blades' mass terms (their own and their coupling with the platform, the tower modes and
  /// the azimuth) at the last add_forces with blade DOFs (its kinematics in `snap`).
  void add_blade_mass(const RigidMotion& body, const TowerCoupling& tower, const Eigen::Ref<const VecX>& eta,
                      const RotorSnapshot& snap, MatX& M, int i_eta, int i_psi, int i_b) const;
  /// The blades' stiffness and structural damping on their rows (the Newton tangent).
  void add_blade_tangent(const aero::RotorKinematics& kin, MatX& C, MatX& K, int i_b) const;

  /// After an accepted step: commits the rotor's unsteady aerodynamic states (dynamic inflow,
  /// dynamic stall) that the last evaluation, `snap.aero`, integrated to its time (no-op when
  /// those models are off).
  void accept(const RotorSnapshot& snap) {
    if (rotor_->has_unsteady_states()) rotor_->advance(unsteady_, snap.aero);
  }
  const aero::UnsteadyAeroState& unsteady_state() const { return unsteady_; }
  /// The held demands and the unsteady aerodynamic states, saved or restored (checkpoints).
  void checkpoint(StateArchive& a);

  /// The controller's held demands, a pitch per blade (entries past the rotor's blades are not read).
  void set_demands(double gen_torque_Nm, const BladePitch& pitch_rad, bool brake_on = false) {
    gen_torque_Nm_ = gen_torque_Nm;
    pitch_rad_ = pitch_rad;
    brake_on_ = brake_on;
  }
  /// The same with one collective pitch (the steady, parked and initial operating points).
  void set_demands(double gen_torque_Nm, double pitch_rad, bool brake_on = false) {
    set_demands(gen_torque_Nm, BladePitch{pitch_rad, pitch_rad, pitch_rad}, brake_on);
  }
  /// Held induction (HhtOptions::hold_induction; the Simulation turns it on around each HHT time
  /// step): the first evaluation at a new time solves every element's BEM induction, the
  /// following ones at the same time (the step's later Newton iterations) hold it
  /// (RotorAero::evaluate_held). Off: every evaluation solves (the equilibrium, the linearisation,
  /// the output rows).
  void set_hold_induction(bool on) {
    hold_induction_ = on;
    if (!on) induction_t_s_ = std::numeric_limits<double>::quiet_NaN();
  }
  bool brake_on() const { return brake_on_; }
  /// Brake torque on the low-speed shaft at rotor speed `omega` [N m] (0 when released).
  double brake_torque_lss(double omega) const;
  /// -d(brake torque)/d(omega) [N m s/rad], for the Newton Jacobian (the brake is stiff).
  double brake_damping(double omega) const;
  double gen_torque_Nm() const { return gen_torque_Nm_; }
  /// -d(generator torque on the rotor shaft)/d(omega) = N^2 dT/dOmega_gen [N m s/rad] of the
  /// generator law (0 without one), for the Newton Jacobian.
  double generator_damping(double omega) const;
  /// The electrical power of the snapshot [W]: the generator law's, else the efficiency times the
  /// shaft power of the held torque.
  double electrical_power_W(const RotorSnapshot& s) const;
  /// The held pitch of each blade [rad] (what the blades are at: ideal actuator).
  const BladePitch& pitch_rad() const { return pitch_rad_; }

 private:
  /// The wind's drag on the nacelle on the platform rows and the tower modes (top node).
  void add_nacelle_drag(double t_s, const RigidMotion& body, const TowerCoupling& tower, VecX& F, int i_eta,
                        RotorSnapshot& s) const;
  /// The wind's drag on the tower (TwrAero) on the platform rows and the tower modes.
  void add_tower_drag(double t_s, const RigidMotion& body, const TowerCoupling& tower, const Eigen::Ref<const VecX>& eta,
                      const Eigen::Ref<const VecX>& eta_dot, VecX& F, int i_eta, RotorSnapshot& s) const;

  std::shared_ptr<const aero::RotorAero> rotor_;
  DrivetrainDefinition drive_;
  std::shared_ptr<const aero::WindField> wind_;
  Mat3 shaft_in_top_ = Mat3::Identity();  // shaft axes in tower-top axes (tilt)
  double gen_torque_Nm_ = 0.0;
  BladePitch pitch_rad_{};
  bool brake_on_ = false;
  aero::UnsteadyAeroState unsteady_;  // read by add_forces (trial states), committed by accept()
  // Held induction: on, and the time of the last evaluation that solved the induction (NaN: none).
  bool hold_induction_ = false;
  mutable double induction_t_s_ = std::numeric_limits<double>::quiet_NaN();
  // Elastic blades: the model, and the scratch of the last evaluation (the BEM's kinematics point
  // to the deflection).
  std::shared_ptr<const ElasticBlades> blades_;
  mutable aero::BladeDeflection deflection_;
  mutable ElasticBladeTerms terms_;
};

}  // namespace fowt::coupling
