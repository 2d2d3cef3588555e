#pragma once
/// \file Line failure of quasi-static mooring lines: when a line breaks, and the record of it.
///
/// A line breaks at a given time (`break_time_s`) or when its fairlead tension at an *accepted*
/// state exceeds its breaking strength (`breaking_strength_N`). From then on it exerts no load and
/// reports zero tensions. `MooringModel::loads` is called at trial states inside a time step, so a
/// tension-triggered break is decided only in `MooringModel::accept` (after each accepted step); a
/// time-triggered break applies in `loads` as soon as t >= break_time_s, without changing state, so
/// a rejected and retried step sees the same loads.
#include <cstddef>
#include <limits>

namespace fowt::mooring {

/// When a line fails; both infinite = never.
struct LineFailureSpec {
  double break_time_s = std::numeric_limits<double>::infinity();         ///< [s]
  double breaking_strength_N = std::numeric_limits<double>::infinity();  ///< fairlead tension [N]
  bool operator==(const LineFailureSpec&) const = default;
};

/// One failure, as logged and written to the output.
struct LineEvent {
  enum class Cause { time, tension };
  std::size_t line = 0;      ///< 0-based line index
  double time_s = 0.0;       ///< time of the break [s] (break_time_s, or the accepted step's time)
  double tension_N = 0.0;    ///< fairlead tension just before the break [N]
  Cause cause = Cause::time;
  bool operator==(const LineEvent&) const = default;
};

/// True when a line with `spec` is broken at time t_s by the time criterion alone.
inline bool broken_by_time(const LineFailureSpec& spec, double t_s) { return t_s >= spec.break_time_s; }

}  // namespace fowt::mooring
