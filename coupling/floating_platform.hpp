#pragma once
/// \file The floating platform as a SecondOrderSystem: a 6-DOF rigid body carrying the hull, the
/// mooring, any additional linear/quadratic loads and optionally a flexible tower.
/// q = [x y z | qw qx qy qz | eta_1..eta_n] (reference point position, body-to-global unit
/// quaternion, tower modal coordinates), v = [vx vy vz | wx wy wz | eta'_1..eta'_n], global frame.
#include <array>
#include <memory>
#include <optional>

#include "coupling/flooding_coupling.hpp"
#include "aero/windage.hpp"
#include "coupling/ramp.hpp"
#include "coupling/rotor_coupling.hpp"
#include "coupling/second_order_system.hpp"
#include "coupling/tower_coupling.hpp"
#include "core/rigid_motion.hpp"
#include "hydro/hull.hpp"
#include "hydro/wave_drift.hpp"
#include "hydro/wave_field.hpp"
#include "hydro/wave_kinematics_cache.hpp"
#include "mooring/mooring_model.hpp"
#include "structure/rigid_body.hpp"

namespace fowt::coupling {

/// Loads users add by hand, as in HydroDyn (AddF0, AddCLin, AddBLin, AddBQuad): about the
/// reference point, global frame, on the displacement from the undisplaced pose (origin, upright).
struct AdditionalLoads {
  Vec6 preload = Vec6::Zero();             ///< [N, N m]
  Mat6 stiffness = Mat6::Zero();           ///< [N/m, N/rad, N m/m, N m/rad]
  Mat6 damping = Mat6::Zero();             ///< linear [N s/m ...]
  Mat6 quadratic_damping = Mat6::Zero();   ///< F = -Bq (|v| v) componentwise
};

/// Everything known after the last `evaluate`: for outputs.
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
  Wrench drift;               ///< second-order slow-drift loads (attach_wave_drift), global, about the reference point
  Wrench windage;       ///< wind drag on the above-water hull and topsides (attach_windage), about the reference point, global; zero without
};

class FloatingPlatform : public SecondOrderSystem {
 public:
  FloatingPlatform(structure::RigidBody body, std::shared_ptr<const hydro::Hull> hull, hydro::WaveField waves,
                   std::shared_ptr<const hydro::WaveKinematicsCache> cache, hydro::CurrentProfile current,
                   std::unique_ptr<mooring::MooringModel> mooring, AdditionalLoads extra, Ramp ramp,
                   std::array<bool, 6> free_dofs);

  /// Attach a flexible tower (its rigid masses must already be in the body's mass properties).
  void attach_tower(std::shared_ptr<const TowerCoupling> tower);
  const TowerCoupling* tower() const { return tower_.get(); }
  /// Number of tower modal DOFs (0 without a flexible tower); they follow the platform's six.
  int n_tower() const { return tower_ ? tower_->n() : 0; }
  /// Attach a rotor on the tower top (needs a tower, possibly with no modes: a rigid one). Its DOF
  /// (azimuth in q, rotor speed in v) comes after the tower's.
  void attach_rotor(std::shared_ptr<RotorCoupling> rotor);
  RotorCoupling* rotor() { return rotor_.get(); }
  const RotorCoupling* rotor() const { return rotor_.get(); }
  int n_rotor() const { return rotor_ ? 1 : 0; }
  /// Attach the second-order slow-drift loads (tabulated for this platform's sea), scaled by the
  /// square of the wave ramp, none in still water.
  void attach_wave_drift(std::shared_ptr<const hydro::WaveDrift> drift) { drift_ = std::move(drift); }
  const hydro::WaveDrift* wave_drift() const { return drift_.get(); }
  /// Attach compartments (internal water, openings, flooding; its state is the water volumes).
  void attach_flooding(std::shared_ptr<FloodingCoupling> flooding);
  FloodingCoupling* flooding() { return flooding_.get(); }
  const FloodingCoupling* flooding() const { return flooding_.get(); }
  /// Whether a model ended the run (capsize) at the last accepted step.
  bool run_ended() const { return ended_; }
  /// The sea surface height (global z) above (x, y) at t: mean level + ramped wave elevation.
  double outside_level(double x_m, double y_m, double t_s) const;
  int rotor_pos_index() const { return 7 + n_tower(); }
  int rotor_vel_index() const { return 6 + n_tower(); }
  /// Wind drag on the above-water parts of the platform (aero::Windage) in `wind` (null = still
  /// air), above the still-water level at global z = `waterline_z_m`. Not ramped (as the rotor).
  void attach_windage(std::shared_ptr<const aero::Windage> windage, std::shared_ptr<const aero::WindField> wind,
                      double waterline_z_m = 0.0);
  const aero::Windage* windage() const { return windage_.get(); }

  int n_pos() const override { return 7 + n_tower() + n_rotor(); }
  int n_vel() const override { return 6 + n_tower() + n_rotor(); }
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
  const hydro::Hull& hull() const { return *hull_; }
  const hydro::WaveField& waves() const { return waves_; }
  const hydro::WaveKinematicsCache* wave_cache() const { return cache_.get(); }
  const hydro::CurrentProfile& current() const { return current_; }
  mooring::MooringModel* mooring() { return mooring_.get(); }
  const mooring::MooringModel* mooring() const { return mooring_.get(); }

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
  /// lines, line failure by tension).
  void accept_step(double t_s, const VecX& q, const VecX& v);

  /// Linearisation of every load about a pose in still water (for the Jacobian and linear analysis).
  LinearContribution linearise(const RigidMotion& pose);

 private:
  double static_load_fraction() const { return still_water_ ? static_load_fraction_ : 1.0; }

  structure::RigidBody body_;
  std::shared_ptr<const hydro::Hull> hull_;
  hydro::WaveField waves_;
  std::shared_ptr<const hydro::WaveKinematicsCache> cache_;
  hydro::CurrentProfile current_;
  std::unique_ptr<mooring::MooringModel> mooring_;
  AdditionalLoads extra_;
  Ramp ramp_;
  std::array<bool, 6> free_;
  Vec3 x0_ = Vec3::Zero();       // undisplaced pose: the reference of AdditionalLoads
  Mat3 R0_ = Mat3::Identity();
  std::shared_ptr<const TowerCoupling> tower_;
  std::shared_ptr<RotorCoupling> rotor_;
  std::shared_ptr<FloodingCoupling> flooding_;
  FloodingCoupling::OutsideLevel outside_;
  std::shared_ptr<const hydro::WaveDrift> drift_;
  // Windage (attach_windage).
  std::shared_ptr<const aero::Windage> windage_;
  std::shared_ptr<const aero::WindField> windage_wind_;
  double windage_waterline_z_m_ = 0.0;
  bool still_water_ = false;
  double static_load_fraction_ = 1.0;
  bool ended_ = false;
  PlatformSnapshot snap_;
};

}  // namespace fowt::coupling
