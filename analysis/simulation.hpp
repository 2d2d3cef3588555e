#pragma once
/// \file One time-domain run: builds the models from a SystemDefinition (coupling/assembly.hpp),
/// integrates, writes rows.
#include "analysis/coupling_types.hpp"
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/channels.hpp"
#include "coupling/control_loop.hpp"
#include "analysis/steady_operating_point.hpp"
#include "coupling/floating_platform.hpp"
#include "coupling/output_sink.hpp"
#include "coupling/system_definition.hpp"
#include "core/state_archive.hpp"

namespace fowt::analysis {

/// Wall time of the set-up of a run, before its first step [s], by part.
struct SetupTimes {
  double stages_s = 0.0;             ///< model stages (the slender-body drift's RAOs)
  double waves_s = 0.0;              ///< the sea's components and the kinematics table's plan (no samples yet)
  double build_s = 0.0;              ///< the other models (hull, mooring, tower, rotor, ...)
  double operating_point_s = 0.0;    ///< the rotor's steady operating point and pitch schedule
  double equilibrium_s = 0.0;        ///< the static equilibrium
  double channels_s = 0.0;           ///< the output channels
  double start_s = 0.0;              ///< start(): controller, integrator, first row (the first kinematics block)
  double constructor_s() const { return stages_s + waves_s + build_s + operating_point_s + equilibrium_s + channels_s; }
  double total_s() const { return constructor_s() + start_s; }
};

/// The kinematics table's blocks (hydro/wave_kinematics_cache.hpp), made during the run.
struct WaveTableStats {
  std::size_t blocks = 0, block_samples = 0, points = 0;
  double wall_s = 0.0;          ///< making them (inside the run's wall time)
  std::size_t bytes = 0;        ///< held at most
};

struct RunSummary {
  double t_reached_s = 0.0;
  double wall_s = 0.0;             ///< start() to finish(): the steps, the first row, the blocks of kinematics
  double wave_setup_wall_s = 0.0;  ///< the Simulation's constructor (= setup.constructor_s())
  SetupTimes setup;
  WaveTableStats wave_table;
  IntegratorStats stats;
  std::vector<std::string> events;  ///< discrete events (line breaks ...), in order, with their time
  std::vector<RunEvent> event_log;  ///< the same, structured (for the events table)
  std::string ended_by;             ///< empty, or the event that ended the run early (capsize)
  bool interrupted = false;         ///< run(): `stop` asked for the end before t_end
};

class Simulation {
 public:
  /// Builds and validates every model (throws InputError).
  explicit Simulation(const SystemDefinition& def);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  FloatingPlatform& platform() { return *platform_; }
  const std::vector<Channel>& channels() const { return channels_; }

  /// Integrates from 0 to t_end, sending a row to `sink` every `decimation` steps. `progress`
  /// (optional) is called with the fraction done. A NumericalError is rethrown after the rows so
  /// far are flushed. `stop` (optional), asked after every step that writes a row, ends the run
  /// there when it returns true (RunSummary::interrupted; a signal, a wall-time limit). The same as start(&sink), step()
  /// until it returns false or `stop` is true, finish().
  RunSummary run(OutputSink& sink, const std::function<void(double)>& progress = {},
                 const std::function<bool()>& stop = {});
  /// The same, continuing a run restored by resume() (not start()): the rows after its time go
  /// to the sink it was given. `after_row` (optional) is called after every step that sent a row,
  /// before `stop` is asked (a checkpoint is written there).
  RunSummary run_resumed(const std::function<void(double)>& progress, const std::function<bool()>& stop,
                         const std::function<void()>& after_row);
  RunSummary run(OutputSink& sink, const std::function<void(double)>& progress, const std::function<bool()>& stop,
                 const std::function<void()>& after_row);

  // Checkpoints (io/checkpoint_file.hpp): the whole state between two steps, and back.

  /// Why this case cannot be checkpointed ("" when it can): an ARKODE integrator (SUNDIALS keeps
  /// its history to itself) or a DISCON controller (its library keeps its states).
  std::string checkpoint_refusal() const;
  /// Saves every state of the run reached (after start(), between steps: after a step and its
  /// row): the time, q, v, a and the counters, the integrator's history, the controller's states,
  /// every load module's (LoadModule::checkpoint). Throws InputError when checkpoint_refusal().
  void save_state(StateArchive& a);
  /// Instead of start(): sets up the run as start() does without writing a first row, then
  /// restores what save_state() saved (from a Simulation of the same definition), so that the
  /// following steps are those of the run that saved it, bit for bit. `sink` (optional) gets
  /// begin() and the rows from the next step on. InputError when the archive does not fit.
  void resume(StateArchive& a, OutputSink* sink = nullptr);
  /// Steps taken so far (the row of step n is the (n / decimation + 1)-th).
  long steps_taken() const;

  // Step by step (co-simulation, a controller outside, a debugger): start() once, then step() or
  // advance_to(t), reading the state and channels between steps, then finish().

  /// The initial state set up, the controller started and the first row sent to `sink` (optional:
  /// without one no rows are kept). Throws std::logic_error when already started.
  void start(OutputSink* sink = nullptr);
  /// One step of the case's dt (the row every `decimation` steps to the sink). Returns false, and
  /// does nothing, once the run is over: t_end reached or a capsize (summary().ended_by). A
  /// NumericalError leaves the run over, the rows so far flushed. Starts first if needed.
  bool step();
  /// Steps until the time is t_s or later (on the case's step grid), or the run is over; false then.
  bool advance_to(double t_s);
  /// Flushes the sink, calls the controller's last call, and returns the summary (once).
  RunSummary finish();
  bool started() const { return static_cast<bool>(stepper_); }
  bool done() const;
  double time_s() const;
  /// The state reached (position q: 7 pose entries, tower modes, rotor azimuth; velocity v).
  const DynamicState& state() const;
  /// The channels' values at the state reached (evaluates the models there), one per channels().
  void channel_values(std::vector<double>& out);

  /// Demands held on the rotor from now on in place of the controller's (which keeps sampling but
  /// is overridden), until cleared: generator torque [N m], blade pitches [rad]. InputError when
  /// the case has no rotor or a value is not finite.
  void override_torque(std::optional<double> gen_torque_Nm);
  void override_pitch(std::optional<BladePitch> pitch_rad);

  /// Called with each event's description as it happens (the CLI logs them to stderr).
  void on_event(std::function<void(const std::string&)> f) { on_event_ = std::move(f); }

  /// The initial state (pose from the initial displacement, velocity; rotor at its start speed).
  DynamicState initial_state() const;

  /// The rotor's operating point at the start (steady state of the mean wind, or as given).
  const std::optional<SteadyOperatingPoint>& start_operating_point() const { return start_op_; }
  /// The static equilibrium the run starts from (when the case asks for it).
  const std::optional<VecX>& equilibrium() const { return q_equilibrium_; }

 private:
  struct Stepper;  // the integrator and the loop's counters (simulation.cpp)

  void write_row(OutputSink& sink, const DynamicState& s, std::vector<double>& row);
  void setup_rotor(const RigidMotion& pose0, std::unique_ptr<control::Controller> ctrl);
  /// start() and resume(): the loop's state made, the controller started; the first row unless resuming.
  void begin(OutputSink* sink, StateArchive* restore);
  void checkpoint(StateArchive& a);
  void after_step(Stepper& st);
  void apply_overrides();
  double rotor_speed(const DynamicState& s) const;  ///< [rad/s], 0 without a rotor

  SystemDefinition def_;
  std::unique_ptr<FloatingPlatform> platform_;
  std::vector<Channel> channels_;
  double wave_setup_wall_s_ = 0.0;
  SetupTimes setup_;
  std::function<void(const std::string&)> on_event_;
  std::unique_ptr<ControlLoop> control_;
  std::optional<SteadyOperatingPoint> start_op_;
  std::optional<VecX> q_equilibrium_;
  /// Elastic blades: their modal coordinates at the start, quasi-static under the start's loads
  /// (relax_blades; empty: zero).
  VecX blade_q0_;
  void relax_blades();
  double start_rotor_speed_rads_ = 0.0;
  std::optional<double> torque_override_;
  std::optional<BladePitch> pitch_override_;
  std::unique_ptr<Stepper> stepper_;
  MatX M_;  // output workspace (no allocation per row)
  VecX F_;
};

}  // namespace fowt::analysis
