#pragma once
/// \file One time-domain run: builds the models from a SystemDefinition (coupling/assembly.hpp),
/// integrates, writes rows.
#include "analysis/coupling_types.hpp"
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coupling/channels.hpp"
#include "coupling/control_loop.hpp"
#include "analysis/steady_operating_point.hpp"
#include "coupling/floating_platform.hpp"
#include "coupling/output_sink.hpp"
#include "coupling/system_definition.hpp"

namespace fowt::analysis {

struct RunSummary {
  double t_reached_s = 0.0;
  double wall_s = 0.0;
  double wave_setup_wall_s = 0.0;
  IntegratorStats stats;
  std::vector<std::string> events;  ///< discrete events (line breaks ...), in order, with their time
  std::vector<RunEvent> event_log;  ///< the same, structured (for the events table)
  std::string ended_by;             ///< empty, or the event that ended the run early (capsize)
};

class Simulation {
 public:
  /// Builds and validates every model (throws InputError).
  explicit Simulation(const SystemDefinition& def);

  FloatingPlatform& platform() { return *platform_; }
  const std::vector<Channel>& channels() const { return channels_; }

  /// Integrates from 0 to t_end, sending a row to `sink` every `decimation` steps. `progress`
  /// (optional) is called with the fraction done. A NumericalError is rethrown after the rows so
  /// far are flushed.
  RunSummary run(OutputSink& sink, const std::function<void(double)>& progress = {});

  /// Called with each event's description as it happens (the CLI logs them to stderr).
  void on_event(std::function<void(const std::string&)> f) { on_event_ = std::move(f); }

  /// The initial state (pose from the initial displacement, velocity; rotor at its start speed).
  DynamicState initial_state() const;

  /// The rotor's operating point at the start (steady state of the mean wind, or as given).
  const std::optional<SteadyOperatingPoint>& start_operating_point() const { return start_op_; }
  /// The static equilibrium the run starts from (when the case asks for it).
  const std::optional<VecX>& equilibrium() const { return q_equilibrium_; }

 private:
  void write_row(OutputSink& sink, const DynamicState& s, std::vector<double>& row);
  void setup_rotor(const RigidMotion& pose0, std::unique_ptr<control::Controller> ctrl);

  SystemDefinition def_;
  std::unique_ptr<FloatingPlatform> platform_;
  std::vector<Channel> channels_;
  double wave_setup_wall_s_ = 0.0;
  std::function<void(const std::string&)> on_event_;
  std::unique_ptr<ControlLoop> control_;
  std::optional<SteadyOperatingPoint> start_op_;
  std::optional<VecX> q_equilibrium_;
  double start_rotor_speed_rads_ = 0.0;
  MatX M_;  // output workspace (no allocation per row)
  VecX F_;
};

}  // namespace fowt::analysis
