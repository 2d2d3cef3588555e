#include "analysis/simulation.hpp"

#include "control/shutdown_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "aero/steady_wind.hpp"
#include "analysis/run_limits.hpp"
#include "core/error.hpp"
#include "control/baseline_controller.hpp"
#include "control/parked_controller.hpp"
#include "core/rotation.hpp"
#include "analysis/model_stages.hpp"
#include "analysis/static_equilibrium.hpp"
#include "coupling/assembly.hpp"
#include "hydro/wave_kinematics_cache.hpp"

namespace fowt::analysis {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

Simulation::Simulation(const SystemDefinition& def) {
  auto t0 = std::chrono::steady_clock::now();
  const auto lap = [&t0](double& part) {
    const auto t1 = std::chrono::steady_clock::now();
    part = std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  };
  def_ = resolve_model_stages(def);
  lap(setup_.stages_s);
  System sys = build_system(def_);
  platform_ = std::move(sys.platform);
  lap(setup_.build_s);
  setup_.waves_s = std::min(sys.wave_setup_s, setup_.build_s);
  setup_.build_s -= setup_.waves_s;
  const DynamicState s0 = initial_state();
  const RigidMotion pose0 = FloatingPlatform::unpack(s0.q, s0.v);
  if (def_.rotor) setup_rotor(pose0, std::move(sys.controller));
  lap(setup_.operating_point_s);
  if (def_.sim.equilibrium) {
    const DynamicState s = initial_state();
    try {
      q_equilibrium_ = static_equilibrium(*platform_, s.q, s.v).q;
    } catch (const NumericalError&) {
      // Newton starts from the case's pose, the hull's own z = 0 on the mean sea level. A tide above
      // the freeboard leaves it no waterline there (columns under water, no heave stiffness): then
      // start again with the hull risen by the tide, its z = 0 on the still-water level.
      if (def_.sea.mean_level_m == 0.0) throw;
      VecX q = s.q;
      q(2) += def_.sea.mean_level_m;
      q_equilibrium_ = static_equilibrium(*platform_, q, s.v).q;
    }
  }
  if (q_equilibrium_) {  // dynamic lines were built at the case's pose: at rest where the run starts
    const DynamicState s = initial_state();
    platform_->settle(s.q, s.v);
  }
  if (platform_->n_blade_dofs() > 0) relax_blades();
  lap(setup_.equilibrium_s);
  std::vector<std::string> names = def_.out.channels.empty() ? default_channel_names(*platform_) : def_.out.channels;
  channels_ = select_channels(*platform_, names, "outputs.channels");
  lap(setup_.channels_s);
  wave_setup_wall_s_ = setup_.constructor_s();
}

void Simulation::setup_rotor(const RigidMotion& pose0, std::unique_ptr<control::Controller> ctrl) {
  const RotorSetup& rs = *def_.rotor;
  RotorCoupling* rc = platform_->rotor();
  double omega0 = rs.initial_rotor_speed_rads, pitch0 = rs.initial_pitch_rad, torque0 = 0.0;
  const auto* baseline = dynamic_cast<const control::BaselineController*>(ctrl.get());
  const VecX zero = VecX::Zero(platform_->n_tower());
  if (baseline && baseline->params().min_speed_pitch_optimal && baseline->params().min_pitch_schedule.empty()) {
    // The power-maximising pitch at the minimum speed, tabulated against the hub-height wind from
    // this rotor in the case's steady wind profile (uniform at the hub for other winds), becomes the
    // controller's minimum-pitch schedule; the steady start below then uses the same table.
    const aero::RotorKinematics kin = rc->kinematics(pose0, *platform_->tower(), zero, zero, 0.0, 0.0, 0.0);
    aero::SteadyWindParams wp;
    if (const auto* sw = dynamic_cast<const aero::SteadyWind*>(&rc->wind())) {
      wp = sw->params();
    } else {
      wp.reference_height_m = std::max(1.0, kin.hub_position_m.z());
    }
    control::BaselineControllerParams p = baseline->params();
    p.min_pitch_schedule = optimal_min_pitch_schedule(
        rc->rotor(), kin, wp, steady_control_law(*baseline, rs.drivetrain.gearbox_ratio));
    ctrl = std::make_unique<control::BaselineController>(p);
    baseline = dynamic_cast<const control::BaselineController*>(ctrl.get());
  }
  if (rs.steady_start && baseline) {
    const SteadyControlLaw law = steady_control_law(*baseline, rs.drivetrain.gearbox_ratio);
    const aero::RotorKinematics kin = rc->kinematics(pose0, *platform_->tower(), zero, zero, 0.0, 0.0, 0.0);
    start_op_ = steady_operating_point(rc->rotor(), kin, rc->wind(), 0.0, law);
    omega0 = start_op_->rotor_speed_rads;
    pitch0 = start_op_->pitch_rad;
    torque0 = start_op_->gen_torque_Nm;
  }
  // A parked rotor starts (and finds its equilibrium) feathered, as its controller holds it from
  // the first sample: not at the case's initial pitch, which would load the tower with the
  // thrust of unfeathered blades and release it at t = 0.
  bool brake0 = false;
  if (const auto* parked = dynamic_cast<const control::ParkedController*>(ctrl.get())) {
    pitch0 = parked->params().feather_pitch_rad;
    torque0 = 0.0;
    brake0 = parked->params().brake_on;
  }
  start_rotor_speed_rads_ = omega0;
  rc->set_demands(torque0, pitch0, brake0);
  // `rotor.shutdown` (a grid loss, DLC 2.1): the operating controller wrapped, after the steady
  // start above has read it.
  if (ctrl && rs.shutdown) ctrl = std::make_unique<control::ShutdownController>(std::move(ctrl), *rs.shutdown);
  if (ctrl) control_ = std::make_unique<ControlLoop>(std::move(ctrl), *rc);
}

DynamicState Simulation::initial_state() const {
  DynamicState s;
  const Vec6& d = def_.sim.initial_displacement;
  const VecX pose = FloatingPlatform::pack_position(d.head<3>(), rotation_from_euler(d(3), d(4), d(5)));
  const int nt = platform_ ? platform_->n_tower() : 0;
  s.q = VecX::Zero(7 + nt);
  s.q.head<7>() = pose;
  s.v = VecX::Zero(6 + nt);
  s.v.head<6>() = def_.sim.initial_velocity;
  if (q_equilibrium_) {
    s.q = *q_equilibrium_;
    // A displacement given with the equilibrium is an offset from it (a free decay about the
    // operating point): translations added, the rotation applied on top of the equilibrium's.
    if (!d.isZero()) {
      VecX dq = VecX::Zero(platform_->n_vel());
      dq.head<3>() = d.head<3>();
      const Mat3 Rd = rotation_from_euler(d(3), d(4), d(5));
      dq.segment<3>(3) = vector_from_rotation(Rd);
      VecX q1;
      platform_->increment_pos(q1, s.q, dq);
      s.q = q1;
    }
    s.v.conservativeResize(platform_->n_vel());
    if (platform_->rotor()) s.v(platform_->rotor_vel_index()) = start_rotor_speed_rads_;
  } else if (platform_ && platform_->rotor()) {
    s.q.conservativeResize(platform_->n_pos());
    s.v.conservativeResize(platform_->n_vel());
    s.q(platform_->rotor_pos_index()) = 0.0;
    s.v(platform_->rotor_vel_index()) = start_rotor_speed_rads_;
  }
  if (platform_ && platform_->n_blade_dofs() > 0) {  // elastic blades: at rest, deflected as relax_blades found
    const int nb = platform_->n_blade_dofs(), ib = platform_->blade_vel_index();
    s.q.segment(ib + 1, nb) = blade_q0_.size() == nb ? blade_q0_ : VecX::Zero(nb);
    s.v.segment(ib, nb).setZero();
  }
  s.a = VecX::Zero(s.v.size());
  if (nt > 0 && !q_equilibrium_) {
    // The first fore-aft and side-side modes carry the initial tower-top deflection (ElastoDyn's
    // TTDspFA / TTDspSS initial conditions do the same).
    const auto& modes = platform_->tower()->tower().modes();
    bool fa = false, ss = false;
    for (int k = 0; k < nt; ++k) {
      if (!fa && modes[static_cast<std::size_t>(k)].kind == structure::ModeKind::bending_x) {
        s.q(7 + k) = def_.sim.initial_tower_fa_m;
        fa = true;
      }
      if (!ss && modes[static_cast<std::size_t>(k)].kind == structure::ModeKind::bending_y) {
        s.q(7 + k) = def_.sim.initial_tower_ss_m;
        ss = true;
      }
    }
  }
  return s;
}

void Simulation::relax_blades() {
  // The blades' modal coordinates at the start: the static deflection under the start's loads
  // (aerodynamic, gravity at the start azimuth, centrifugal), K_bb q = F_b(q) by a few Newton
  // steps on the blade rows (the aerodynamic loads follow the deflection: the flapwise slope, the
  // element positions), so the run does not begin with the blades released from straight.
  const int nb = platform_->n_blade_dofs(), ib = platform_->blade_vel_index();
  blade_q0_ = VecX::Zero(nb);
  for (int it = 0; it < 8; ++it) {
    const DynamicState s = initial_state();
    platform_->evaluate(0.0, s.q, s.v, M_, F_);
    MatX C, K;
    platform_->tangent(0.0, s.q, s.v, C, K);
    const VecX dq = K.block(ib, ib, nb, nb).partialPivLu().solve(F_.segment(ib, nb));
    if (!dq.allFinite()) throw NumericalError("elastic blades: singular blade stiffness at the start");
    blade_q0_ += dq;
    if (dq.cwiseAbs().maxCoeff() < 1e-6) break;
  }
}

void Simulation::write_row(OutputSink& sink, const DynamicState& s, std::vector<double>& row) {
  platform_->evaluate(s.t_s, s.q, s.v, M_, F_);  // the snapshot at exactly this state
  const PlatformSnapshot& snap = platform_->snapshot();
  for (std::size_t i = 0; i < channels_.size(); ++i) row[i] = channels_[i].value(snap, s.a);
  sink.row(row);
}

/// The loop's state between steps: the integrator (HHT or ARKODE), the state reached, the counters.
struct Simulation::Stepper {
  std::variant<std::monostate, HhtIntegrator, ArkodeIntegrator> integ;
  DynamicState s;
  OutputSink* sink = nullptr;
  std::vector<double> row;
  RunSummary sum;
  std::chrono::steady_clock::time_point t0;
  long n = 0;  ///< steps taken
  long n_steps = 0;
  int dec = 1;
  std::size_t n_events = 0, n_flood_events = 0;
  bool over = false, finished = false;
  RunLimits limits;  ///< the states the run stops at (analysis/run_limits.hpp)

  void step(double h) {
    std::visit([&](auto& i) {
      if constexpr (!std::is_same_v<std::decay_t<decltype(i)>, std::monostate>) i.step(s, h);
    }, integ);
  }
  IntegratorStats stats() const {
    return std::visit([](const auto& i) -> IntegratorStats {
      if constexpr (std::is_same_v<std::decay_t<decltype(i)>, std::monostate>) return {};
      else return i.stats();
    }, integ);
  }
};

Simulation::~Simulation() = default;

double Simulation::rotor_speed(const DynamicState& s) const {
  return platform_->rotor() ? s.v(platform_->rotor_vel_index()) : 0.0;
}

bool Simulation::done() const { return stepper_ && stepper_->over; }
double Simulation::time_s() const { return stepper_ ? stepper_->s.t_s : 0.0; }

const DynamicState& Simulation::state() const {
  if (!stepper_) throw std::logic_error("Simulation::state: not started");
  return stepper_->s;
}

void Simulation::channel_values(std::vector<double>& out) {
  if (!stepper_) throw std::logic_error("Simulation::channel_values: not started");
  const DynamicState& s = stepper_->s;
  platform_->evaluate(s.t_s, s.q, s.v, M_, F_);
  const PlatformSnapshot& snap = platform_->snapshot();
  out.resize(channels_.size());
  for (std::size_t i = 0; i < channels_.size(); ++i) out[i] = channels_[i].value(snap, s.a);
}

void Simulation::override_torque(std::optional<double> torque) {
  if (!platform_->rotor()) throw InputError("override of the generator torque: the case has no rotor");
  if (torque && !std::isfinite(*torque)) throw InputError("override of the generator torque: not a finite number");
  torque_override_ = torque;
  apply_overrides();
}

void Simulation::override_pitch(std::optional<BladePitch> pitch) {
  if (!platform_->rotor()) throw InputError("override of the blade pitch: the case has no rotor");
  if (pitch)
    for (double p : *pitch)
      if (!std::isfinite(p)) throw InputError("override of the blade pitch: not a finite number");
  pitch_override_ = pitch;
  apply_overrides();
}

void Simulation::apply_overrides() {
  RotorCoupling* rc = platform_->rotor();
  if (!rc || (!torque_override_ && !pitch_override_)) return;
  rc->set_demands(torque_override_.value_or(rc->gen_torque_Nm()), pitch_override_.value_or(rc->pitch_rad()),
                  rc->brake_on());
}

void Simulation::start(OutputSink* sink) { begin(sink, nullptr); }

void Simulation::resume(StateArchive& a, OutputSink* sink) {
  if (const std::string why = checkpoint_refusal(); !why.empty()) throw InputError("restart: " + why);
  begin(sink, &a);
}

std::string Simulation::checkpoint_refusal() const {
  if (def_.sim.integrator != IntegratorKind::hht)
    return "a run with the ARKODE integrator cannot be checkpointed (SUNDIALS keeps its history to itself): use "
           "simulation.integrator: {type: hht}";
  if (def_.rotor && std::holds_alternative<control::DisconParams>(def_.rotor->controller))
    return "a run with a DISCON controller cannot be checkpointed: the library keeps its states to itself (no "
           "restart call in the Bladed interface fowtsim uses)";
  return "";
}

long Simulation::steps_taken() const { return stepper_ ? stepper_->n : 0; }

void Simulation::save_state(StateArchive& a) {
  if (!stepper_) throw std::logic_error("Simulation::save_state: not started");
  if (const std::string why = checkpoint_refusal(); !why.empty()) throw InputError("checkpoint: " + why);
  checkpoint(a);
}

namespace {
void checkpoint(StateArchive& a, std::optional<double>& x) {
  bool has = x.has_value();
  double v = x.value_or(0.0);
  a.io(has);
  a.io(v);
  x = has ? std::optional<double>(v) : std::nullopt;
}
void checkpoint(StateArchive& a, std::optional<BladePitch>& x) {
  bool has = x.has_value();
  BladePitch v = x.value_or(BladePitch{});
  a.io(has);
  a.io(v);
  x = has ? std::optional<BladePitch>(v) : std::nullopt;
}
}  // namespace

void Simulation::checkpoint(StateArchive& a) {
  Stepper& st = *stepper_;
  a.section("simulation");
  DynamicState& s = st.s;
  a.io(s.t_s);
  a.expect_size(static_cast<std::size_t>(platform_->n_pos()), "positions q");
  a.io(s.q);
  a.expect_size(static_cast<std::size_t>(platform_->n_vel()), "velocities v");
  a.io(s.v);
  a.io(s.a);
  a.io(st.n);
  a.io(st.n_events);
  a.io(st.n_flood_events);
  a.io(st.over);
  a.io(st.sum.ended_by);
  fowt::coupling::checkpoint(a, st.sum.event_log);
  a.io(st.sum.events);
  analysis::checkpoint(a, torque_override_);
  analysis::checkpoint(a, pitch_override_);
  std::get<HhtIntegrator>(st.integ).checkpoint(a);
  a.expect_size(control_ ? 1 : 0, "controllers");
  if (control_) control_->checkpoint(a);
  platform_->checkpoint(a);
  a.section("end");
  a.expect_end();
}

void Simulation::begin(OutputSink* sink, StateArchive* restore) {
  if (stepper_) throw std::logic_error("Simulation::start: already started");
  stepper_ = std::make_unique<Stepper>();
  Stepper& st = *stepper_;
  st.t0 = std::chrono::steady_clock::now();
  st.sum.wave_setup_wall_s = wave_setup_wall_s_;
  st.sum.setup = setup_;
  st.sink = sink;
  std::vector<ChannelInfo> info;
  for (const auto& c : channels_) info.push_back(c.info);
  if (sink) sink->begin(info);
  st.row.resize(channels_.size());
  st.s = initial_state();
  st.limits = run_limits(def_, FloatingPlatform::unpack(st.s.q, st.s.v));
  const double dt = def_.sim.dt_s;
  st.n_steps = static_cast<long>(std::llround(def_.sim.t_end_s / dt));
  st.dec = std::max(1, def_.out.decimation);
  if (def_.sim.integrator == IntegratorKind::hht) st.integ.emplace<HhtIntegrator>(*platform_, def_.sim.hht);
  else st.integ.emplace<ArkodeIntegrator>(*platform_, def_.sim.arkode);
  DynamicState& s = st.s;
  try {
    if (control_) {
      platform_->evaluate(s.t_s, s.q, s.v, M_, F_);
      control_->start(s.t_s, rotor_speed(s), platform_->snapshot().rotor.hub_wind_ms);
    }
    apply_overrides();
    std::visit([&](auto& i) {
      if constexpr (!std::is_same_v<std::decay_t<decltype(i)>, std::monostate>) i.initialise(s);
    }, st.integ);
    platform_->begin_run(s.t_s, s.q, s.v);
    if (restore) {
      // Everything the steps so far made, over what the start made (the next step reads nothing
      // else: no evaluation here, the snapshot's warm starts are among the states).
      checkpoint(*restore);
      apply_overrides();
    } else if (sink) {
      write_row(*sink, s, st.row);
    }
  } catch (const NumericalError&) {
    st.over = true;
    if (sink) sink->flush();
    throw;
  }
  st.sum.setup.start_s = seconds_since(st.t0);
}

void Simulation::after_step(Stepper& st) {
  DynamicState& s = st.s;
  auto log = [&](RunEvent e) {
    std::ostringstream o;
    o << "t = " << e.time_s << " s: " << e.detail;
    st.sum.events.push_back(o.str());
    st.sum.event_log.push_back(std::move(e));
    if (on_event_) on_event_(st.sum.events.back());
  };
  if (control_) {
    if (auto e = control_->after_step(s.t_s, rotor_speed(s), platform_->snapshot().rotor.hub_wind_ms,
                                      s.q(platform_->rotor_pos_index()))) {
      st.sum.events.push_back(*e);
      st.sum.event_log.push_back({s.t_s, "controller", *e});
      if (on_event_) on_event_(*e);
    }
    apply_overrides();
  }
  if (const mooring::MooringModel* m = platform_->mooring(); m && m->events().size() > st.n_events) {
    for (; st.n_events < m->events().size(); ++st.n_events) {
      const mooring::LineEvent& e = m->events()[st.n_events];
      log({e.time_s, "line_break",
           "mooring line " + std::to_string(e.line + 1) + " broke (" +
               (e.cause == mooring::LineEvent::Cause::time ? "at its break time" : "tension above its breaking strength") +
               ", fairlead tension " + std::to_string(e.tension_N) + " N)"});
    }
  }
  if (const FloodingCoupling* f = platform_->flooding())
    for (; st.n_flood_events < f->events().size(); ++st.n_flood_events) log(f->events()[st.n_flood_events]);
}

bool Simulation::step() {
  if (!stepper_) start();
  Stepper& st = *stepper_;
  if (st.over) return false;
  if (st.n >= st.n_steps) {
    st.over = true;
    return false;
  }
  DynamicState& s = st.s;
  try {
    const long n = ++st.n;
    const double t_target = n * def_.sim.dt_s;
    // Held induction (HhtOptions::hold_induction) within the step's Newton iterations only.
    RotorCoupling* rc = platform_->rotor();
    const bool hold = rc && def_.sim.integrator == IntegratorKind::hht && def_.sim.hht.hold_induction;
    if (hold) rc->set_hold_induction(true);
    try {
      st.step(t_target - s.t_s);
    } catch (...) {
      if (hold) rc->set_hold_induction(false);
      throw;
    }
    if (hold) rc->set_hold_induction(false);
    s.t_s = t_target;  // no drift of the output time grid
    platform_->accept_step(s.t_s, s.q, s.v);
    after_step(st);
    if (platform_->run_ended()) {  // a capsize: the run's result, not a failure
      if (st.sink) write_row(*st.sink, s, st.row);
      st.sum.ended_by = st.sum.events.empty() ? "ended" : st.sum.events.back();
      st.over = true;
      return false;
    }
    for (int i = 0; i < s.v.size(); ++i)
      if (!std::isfinite(s.v(i))) throw NumericalError("non-finite velocity at t = " + std::to_string(s.t_s) + " s");
    if (std::string why = broken_limit(st.limits, FloatingPlatform::unpack(s.q, s.v), s.t_s); !why.empty()) {
      if (st.sink) write_row(*st.sink, s, st.row);  // the state it stopped at, whatever the decimation
      throw NumericalError(why);
    }
    if (st.sink && n % st.dec == 0) write_row(*st.sink, s, st.row);
  } catch (const NumericalError&) {
    st.over = true;
    if (st.sink) st.sink->flush();
    throw;
  }
  if (st.n >= st.n_steps) st.over = true;
  return true;
}

bool Simulation::advance_to(double t_s) {
  if (!stepper_) start();
  // On the step grid: the first step time at or after t_s (within round-off of a grid point).
  const double dt = def_.sim.dt_s;
  while (!stepper_->over && stepper_->s.t_s < t_s - 1e-9 * dt) step();
  return !stepper_->over;
}

RunSummary Simulation::finish() {
  if (!stepper_) throw std::logic_error("Simulation::finish: not started");
  Stepper& st = *stepper_;
  if (st.finished) throw std::logic_error("Simulation::finish: already finished");
  st.finished = true;
  st.over = true;
  st.sum.stats = st.stats();
  const DynamicState& s = st.s;
  if (control_) control_->finish(s.t_s, rotor_speed(s), platform_->snapshot().rotor.hub_wind_ms);
  if (st.sink) st.sink->flush();
  st.sum.t_reached_s = s.t_s;
  st.sum.wall_s = seconds_since(st.t0);
  if (const hydro::WaveKinematicsCache* c = platform_->wave_cache()) {
    st.sum.wave_table = {c->blocks_made(), c->block_samples(), c->size(), c->block_wall_s(), c->table_bytes()};
  }
  return st.sum;
}

RunSummary Simulation::run(OutputSink& sink, const std::function<void(double)>& progress,
                           const std::function<bool()>& stop) {
  return run(sink, progress, stop, {});
}

RunSummary Simulation::run(OutputSink& sink, const std::function<void(double)>& progress,
                           const std::function<bool()>& stop, const std::function<void()>& after_row) {
  start(&sink);
  return run_resumed(progress, stop, after_row);
}

RunSummary Simulation::run_resumed(const std::function<void(double)>& progress, const std::function<bool()>& stop,
                                   const std::function<void()>& after_row) {
  if (!stepper_) throw std::logic_error("Simulation::run_resumed: not started");
  const long n_steps = stepper_->n_steps;
  bool interrupted = false;
  while (step()) {
    if (progress && stepper_->n % 200 == 0) progress(static_cast<double>(stepper_->n) / static_cast<double>(n_steps));
    const bool row = stepper_->n % stepper_->dec == 0;
    if (after_row && row && !done()) after_row();
    // Asked on output steps only: an interrupted run ends on its last row (decimation's grid).
    if (stop && !done() && row && stop()) {
      interrupted = true;
      break;
    }
  }
  RunSummary sum = finish();
  sum.interrupted = interrupted;
  if (progress && !interrupted) progress(1.0);
  return sum;
}

}  // namespace fowt::analysis
