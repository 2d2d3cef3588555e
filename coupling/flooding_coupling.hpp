#pragma once
/// \file Flooding in the time domain: the water in each compartment is state the coupling carries
/// (its volume), integrated after every accepted step from the orifice flows on the instantaneous
/// heads (the local sea surface, waves and platform motion included, against the internal level);
/// its weight and inertia act on the platform at the water's instantaneous centre. Events (damage,
/// compartment full, downflooding, capsize) are logged with their time.
#include <functional>
#include <string>
#include <vector>

#include "core/state_archive.hpp"
#include "core/rigid_motion.hpp"
#include "core/wrench.hpp"
#include "hydro/flooding.hpp"

namespace fowt::coupling {

/// One discrete event of a run.
struct RunEvent {
  double time_s = 0.0;
  std::string kind;    ///< damage, full, downflooding, capsize, sinking, line_break, controller
  std::string detail;  ///< human-readable
};

/// Saves or restores a list of events (checkpoints: the run's log so far).
void checkpoint(StateArchive& a, std::vector<RunEvent>& events);
/// Saves or restores a pose with its velocities and accelerations.
void checkpoint(StateArchive& a, RigidMotion& m);

/// What the outputs see of the flooding after the last evaluation / accepted step.
struct FloodingSnapshot {
  std::vector<hydro::InternalWater> water;  ///< per compartment, at the last evaluated pose
  std::vector<double> rate_m3s;             ///< net inflow per compartment at the last accepted step
  double sea_inflow_m3s = 0.0;              ///< inflow from the sea through all openings [m^3/s]
  Wrench gravity;                           ///< weight of the internal water about the reference point
  std::size_t n_events = 0;
};

class FloodingCoupling {
 public:
  /// `outside_level(x, y, t)`: the sea surface height (global z) above the point (x, y) at t,
  /// waves (ramped) and the mean level included.
  FloodingCoupling(hydro::FloodingDefinition def, double density_kgm3, double gravity_ms2);

  const hydro::FloodingDefinition& definition() const { return def_; }
  std::size_t n() const { return comps_.size(); }
  const std::vector<hydro::Compartment>& compartments() const { return comps_; }
  const std::vector<double>& volumes() const { return volume_; }
  /// Replace the water volumes (the static analyses; a restart).
  void set_volumes(const std::vector<double>& v);
  double density() const { return rho_; }

  /// The water's weight, inertia (point masses at the water centres) and gyroscopic bias at `body`,
  /// added to M (6x6, about the reference point, global) and f; fills snap.water / snap.gravity.
  void add_loads(const RigidMotion& body, Mat6& M, Vec6& f, FloodingSnapshot& snap);
  /// The water's gravity stiffness at `body` (point masses moving with the body, less the
  /// free-surface term rho g i of each partly filled compartment), added to K.
  void add_stiffness(const RigidMotion& body, Mat6& K) const;

  using OutsideLevel = std::function<double(double x_m, double y_m, double t_s)>;
  /// At the start of a run: flows at (t0, body) for the first step.
  void start(double t0_s, const RigidMotion& body, const OutsideLevel& outside);
  /// After an accepted step at (t, body): integrates the volumes over the step (Heun: the flows at
  /// the step's start and at its end with the predicted volumes; prescribed rates exactly), then
  /// logs the events of the step. Returns true when the run must end (capsize, sinking).
  bool accept(double t_s, const RigidMotion& body, const OutsideLevel& outside, FloodingSnapshot& snap);

  const std::vector<RunEvent>& events() const { return events_; }
  /// Saves or restores the volumes, levels, openings and events (checkpoints).
  void checkpoint(StateArchive& a);

 private:
  /// Net inflow per compartment at (t, body) with volumes `v`; sea inflow total to `sea`.
  void rates(double t_s, const RigidMotion& body, const std::vector<double>& v, const OutsideLevel& outside,
             std::vector<double>& q, double& sea);

  hydro::FloodingDefinition def_;
  std::vector<hydro::Compartment> comps_;
  double rho_, g_;
  std::vector<double> volume_, hint_, q_last_, work_v_, work_q_, pres_;
  std::vector<hydro::InternalWater> water_;
  double t_last_ = 0.0, sea_last_ = 0.0;
  RigidMotion body_last_;
  std::vector<bool> opened_, full_, under_, started_, ended_prescribed_;
  std::vector<double> dry_since_;  ///< per downflooding point: the last time it was under water
  std::vector<RunEvent> events_;
  bool ended_ = false;
};

}  // namespace fowt::coupling
