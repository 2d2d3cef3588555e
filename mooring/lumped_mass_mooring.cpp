#include "mooring/lumped_mass_mooring.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace fowt::mooring {

LumpedMassMooring::LumpedMassMooring(std::vector<MooringLine> lines, const MooringEnvironment& env,
                                     const LumpedMassOptions& options, const RigidMotion& initial_pose,
                                     FluidVelocity fluid, double t0_s)
    : wants_waves_(options.waves), env_(env), options_(options), fluid_(fluid), placed_at_(initial_pose) {
  ErrorList errors;
  lines_.reserve(lines.size());
  statics_.resize(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    MooringLine& ln = lines[i];
    if (ln.name.empty()) ln.name = "mooring.lines[" + std::to_string(i) + "]";
    try {
      lines_.emplace_back(ln, env, options, initial_pose, fluid, t0_s);
      bool heavy = true;  // every segment heavier than water: a quasi-static model exists
      if (ln.segments.empty()) heavy = ln.type.wet_weight_per_length(env) > 0.0;
      for (const LineSegment& sg : ln.segments) heavy = heavy && sg.type.wet_weight_per_length(env) > 0.0;
      if (heavy) {  // its catenary at rest, which must reach the anchor: every line's problem is said
        MooringLine qs = ln;
        qs.seabed_friction = 0.0;
        qs.failure = {};
        statics_[i].emplace(std::vector<MooringLine>{qs}, env, initial_pose);
      }
    } catch (const InputError& e) {
      errors.add(e.what());
    }
  }
  errors.throw_if_any();
  defs_ = lines;
  break_time_s_.resize(lines_.size());
  break_tension_N_.resize(lines_.size());
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    break_time_s_[i] = lines[i].failure.break_time_s;
    break_tension_N_[i] = lines[i].failure.breaking_strength_N;
  }
  tensions_.resize(lines_.size());
  for (std::size_t i = 0; i < lines_.size(); ++i) tensions_[i] = lines_[i].tension();
}

Wrench LumpedMassMooring::loads(double t_s, const RigidMotion& body) {
  Wrench total;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (!lines_[i].broken() && t_s >= break_time_s_[i]) {  // breaks at this step: no load
      tensions_[i] = {0.0, lines_[i].tension().anchor_N};
      continue;
    }
    total += lines_[i].loads(t_s, body);
    tensions_[i] = lines_[i].tension();
  }
  return total;
}

Wrench LumpedMassMooring::static_loads(double t_s, const RigidMotion& body) {
  Wrench total;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (lines_[i].broken() || t_s >= break_time_s_[i]) {
      tensions_[i] = {0.0, lines_[i].tension().anchor_N};
      continue;
    }
    if (statics_[i]) {
      total += statics_[i]->loads(t_s, body);
      tensions_[i] = statics_[i]->tensions().front();
    } else {
      total += lines_[i].loads(t_s, body);
      tensions_[i] = lines_[i].tension();
    }
  }
  return total;
}

void LumpedMassMooring::settle(const RigidMotion& body) {
  if (body.position_m == placed_at_.position_m && body.orientation == placed_at_.orientation) return;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (lines_[i].broken()) continue;
    lines_[i] = LumpedMassLine(defs_[i], env_, options_, body, fluid_, lines_[i].time_s());
    if (waves_) lines_[i].set_wave_kinematics(waves_);
    tensions_[i] = lines_[i].tension();
  }
  placed_at_ = body;
}

void LumpedMassMooring::commit(double t_s, const RigidMotion& body) {
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    LumpedMassLine& ln = lines_[i];
    ln.commit(t_s, body);
    if (!ln.broken()) {
      if (ln.time_s() >= break_time_s_[i])
        do_break(i, LineEvent::Cause::time);
      else if (ln.tension().fairlead_N > break_tension_N_[i])
        do_break(i, LineEvent::Cause::tension);
    }
    tensions_[i] = ln.tension();
  }
}

void LumpedMassMooring::set_wave_kinematics(const WaveKinematics& waves) {
  waves_ = waves;
  for (LumpedMassLine& ln : lines_) ln.set_wave_kinematics(waves);
  for (std::size_t i = 0; i < lines_.size(); ++i) tensions_[i] = lines_[i].tension();
}

void LumpedMassMooring::do_break(std::size_t i, LineEvent::Cause cause) {
  const double T = lines_[i].tension().fairlead_N;
  lines_[i].break_line();
  LineEvent ev;
  ev.line = i;
  ev.time_s = lines_[i].time_s();
  ev.tension_N = T;
  ev.cause = cause;
  events_.push_back(ev);
  tensions_[i] = lines_[i].tension();
}

static void check_index(std::size_t i, std::size_t n) {
  if (i >= n) {
    std::ostringstream os;
    os << "lumped-mass mooring: line index " << i << " out of range (" << n << " lines)";
    throw InputError(os.str());
  }
}

void LumpedMassMooring::break_line(std::size_t i) {
  check_index(i, lines_.size());
  if (!lines_[i].broken()) do_break(i, LineEvent::Cause::time);
}

void LumpedMassMooring::schedule_break(std::size_t i, double time_s) {
  check_index(i, lines_.size());
  break_time_s_[i] = time_s;
}

void LumpedMassMooring::set_breaking_tension(std::size_t i, double tension_N) {
  check_index(i, lines_.size());
  if (!(tension_N > 0.0))
    throw InputError(lines_[i].name() + ".breaking_tension_N: expected a tension > 0 N");
  break_tension_N_[i] = tension_N;
}

LinearContribution LumpedMassMooring::linearise(const RigidMotion& body) {
  LinearContribution lin;
  for (std::size_t i = 0; i < lines_.size(); ++i)
    if (!lines_[i].broken() && statics_[i]) lin += statics_[i]->linearise(body);
  return lin;
}

void LumpedMassMooring::checkpoint(StateArchive& a) {
  a.expect_size(lines_.size(), "mooring lines");
  for (LumpedMassLine& l : lines_) l.checkpoint(a);
  a.io(break_time_s_);
  a.io(break_tension_N_);
  a.io(tensions_);
  a.io(events_);
}

}  // namespace fowt::mooring
