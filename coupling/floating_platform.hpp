#pragma once
/// \file The floating platform as a SecondOrderSystem: a 6-DOF rigid body carrying the hull, the
/// mooring, any additional linear/quadratic loads and optionally a flexible tower.
/// q = [x y z | qw qx qy qz | eta_1..eta_n] (reference point position, body-to-global unit
/// quaternion, tower modal coordinates), v = [vx vy vz | wx wy wz | eta'_1..eta'_n], global frame.
#include <array>
#include <memory>
#include <vector>

#include "aero/windage.hpp"
#include "core/rigid_motion.hpp"
#include "coupling/flooding_coupling.hpp"
#include "coupling/load_module.hpp"
#include "coupling/module_additional.hpp"
#include "coupling/ramp.hpp"
#include "coupling/rotor_coupling.hpp"
#include "coupling/second_order_system.hpp"
#include "coupling/tower_coupling.hpp"
#include "hydro/current_profile.hpp"
#include "hydro/hull.hpp"
#include "hydro/wave_drift.hpp"
#include "hydro/wave_field.hpp"
#include "hydro/wave_kinematics_cache.hpp"
#include "mooring/mooring_model.hpp"
#include "structure/rigid_body.hpp"

namespace fowt::coupling {

/// Everything known after the last `evaluate`: for outputs. Each load module fills its part.
struct PlatformSnapshot {
  double t_s = 0.0;
  double ramp = 0.0;
  RigidMotion body;
  hydro::HullOutput hull;
  Wrench mooring;
  Wrench gravity;
  Wrench additional;
  TowerSnapshot tower;  ///< empty vectors without a flexible tower
  RotorSnapshot rotor;  ///< meaningful only with a rotor
  FloodingSnapshot flooding;  ///< empty without compartments
  Wrench drift;               ///< second-order slow-drift loads, global, about the reference point
  Wrench windage;       ///< wind drag on the above-water hull and topsides, about the reference point, global; zero without
};

class HullModule;
class MooringModule;
class TowerModule;
class RotorModule;
class FloodingModule;
class WaveDriftModule;
class WindageModule;

/// The 6-DOF rigid body and the load modules on it (load_module.hpp), as one second-order system.
/// The platform knows the modules only through their contract; the typed accessors below are
/// for the outputs and analyses of the modules fowtsim has.
class FloatingPlatform : public SecondOrderSystem {
 public:
  /// `waves` (the incident sea; an empty field is still water) is shared with the modules that
  /// feel it. The body's mass properties include every rigid mass (tower and RNA too).
  FloatingPlatform(structure::RigidBody body, std::shared_ptr<const hydro::WaveField> waves, Ramp ramp,
                   std::array<bool, 6> free_dofs);
  ~FloatingPlatform() override;

  /// Adds a load module: it is evaluated in the order of its stage (and after the modules of the
  /// same stage added before it); its DOFs, if any, follow those of the modules before it.
  /// Returns it (the platform owns it).
  LoadModule& add(std::unique_ptr<LoadModule> module);
  const std::vector<std::unique_ptr<LoadModule>>& modules() const { return modules_; }
  /// Every module's states put at rest at (q, v)'s pose (LoadModule::settle): before a run that
  /// starts away from the pose the models were built at (after the static equilibrium).
  void settle(const VecX& q, const VecX& v);

  /// The sea surface height (global z) above (x, y) at t: mean level + ramped wave elevation.
  double outside_level(double x_m, double y_m, double t_s) const;
  /// The same as a function, for the modules that need the sea surface (flooding).
  FloodingCoupling::OutsideLevel sea_surface() const;

  // --- The modules fowtsim has, for outputs and analyses (null / absent when not there).
  const hydro::Hull& hull() const { return *hull_; }
  bool has_hull() const { return hull_ != nullptr; }
  const hydro::WaveKinematicsCache* wave_cache() const;
  const hydro::CurrentProfile& current() const;
  mooring::MooringModel* mooring() { return mooring_; }
  const mooring::MooringModel* mooring() const { return mooring_; }
  const TowerCoupling* tower() const { return tower_; }
  /// Number of tower modal DOFs (0 without a flexible tower); they follow the platform's six.
  int n_tower() const { return tower_ ? tower_->n() : 0; }
  RotorCoupling* rotor() { return rotor_; }
  const RotorCoupling* rotor() const { return rotor_; }
  int n_rotor() const { return rotor_ ? 1 : 0; }
  int rotor_pos_index() const { return 7 + n_tower(); }
  int rotor_vel_index() const { return 6 + n_tower(); }
  /// The elastic blades' DOFs (0: rigid blades), after the azimuth: flap 1, flap 2, edge 1 per blade.
  int n_blade_dofs() const { return rotor_ ? rotor_->n_blade_dofs() : 0; }
  int blade_vel_index() const { return rotor_vel_index() + 1; }
  const hydro::WaveDrift* wave_drift() const { return drift_; }
  FloodingCoupling* flooding() { return flooding_; }
  const FloodingCoupling* flooding() const { return flooding_; }
  const aero::Windage* windage() const { return windage_; }
  /// Whether a module ended the run (capsize) at the last accepted step.
  bool run_ended() const { return ended_; }

  int n_pos() const override { return 1 + n_vel(); }
  int n_vel() const override { return n_vel_; }
  void increment_pos(VecX& q1, const VecX& q0, const VecX& dq) const override;
  VecX difference_pos(const VecX& q1, const VecX& q0) const override;
  void position_rate(const VecX& q, const VecX& v, VecX& qdot) const override;
  void normalise_pos(VecX& q) const override;
  void evaluate(double t_s, const VecX& q, const VecX& v, MatX& M, VecX& F) override;
  void tangent(double t_s, const VecX& q, const VecX& v, MatX& C, MatX& K) override;
  bool dof_free(int i) const override { return i >= 6 || free_[static_cast<std::size_t>(i)]; }
  double acceleration_scale(int i) const override { return i < 3 || i >= 6 ? 1e-4 : 1e-6; }

  /// The 7 pose entries of q (position of the reference point, orientation quaternion); with a
  /// tower, append its n_tower() modal coordinates.
  static VecX pack_position(const Vec3& x_m, const Mat3& R);
  static RigidMotion unpack(const VecX& q, const VecX& v);

  /// The snapshot of the last evaluate() (call evaluate at the state to output first).
  const PlatformSnapshot& snapshot() const { return snap_; }
  structure::RigidBody& body() { return body_; }
  const structure::RigidBody& body() const { return body_; }
  const hydro::WaveField& waves() const { return *waves_; }

  /// Calm water: no waves whatever the time, the current at its full (unramped) speed; for the
  /// static equilibrium before a run and the linearisation about it.
  void set_still_water(bool on) { still_water_ = on; }

  /// In still water, the fraction in [0, 1] of the mean environmental loads applied: the rotor's
  /// aerodynamic loads and the windage times it, the current speed times its square root (so its
  /// drag about in proportion). The static equilibrium's load continuation; 1 otherwise.
  void set_static_load_fraction(double f) { static_load_fraction_ = f; }

  /// Before the first step of a run at (t0, q, v): models with history take their start (flooding).
  void begin_run(double t0_s, const VecX& q, const VecX& v);

  /// After an accepted step at (t, q, v): lets models with history commit it (dynamic mooring
  /// lines, line failure by tension, unsteady aerodynamics, compartment water).
  void accept_step(double t_s, const VecX& q, const VecX& v);

  /// Saves or restores the platform's run state and every module's (LoadModule::checkpoint), in
  /// the modules' order, each in a section named after it.
  void checkpoint(StateArchive& a);

  /// Linearisation of the body and every load about a pose in still water (6 x 6, for the
  /// static equilibrium's Jacobian and the linear analysis).
  LinearContribution linearise(const RigidMotion& pose);

 private:
  double static_load_fraction() const { return still_water_ ? static_load_fraction_ : 1.0; }
  LoadState state_at(double t_s, const VecX& q, const VecX& v, const RigidMotion& body) const;
  void index_module(LoadModule& m);

  structure::RigidBody body_;
  std::shared_ptr<const hydro::WaveField> waves_;
  Ramp ramp_;
  std::array<bool, 6> free_;
  std::vector<std::unique_ptr<LoadModule>> modules_;
  int n_vel_ = 6;
  // Typed views of the modules fowtsim has (index_module).
  const HullModule* hull_module_ = nullptr;
  const hydro::Hull* hull_ = nullptr;
  mooring::MooringModel* mooring_ = nullptr;
  const TowerCoupling* tower_ = nullptr;
  RotorCoupling* rotor_ = nullptr;
  FloodingCoupling* flooding_ = nullptr;
  const hydro::WaveDrift* drift_ = nullptr;
  const aero::Windage* windage_ = nullptr;
  bool still_water_ = false;
  double static_load_fraction_ = 1.0;
  bool ended_ = false;
  PlatformSnapshot snap_;
};

}  // namespace fowt::coupling
