#pragma once
/// \file Rainflow cycle counting of a load history (ASTM E1049-85 (2017), section 5.4.4, the
/// three-point method with half cycles), as MLife and pCrunch count.
///
/// The history is first reduced to its reversals (turning_points). Then, reading reversals one by
/// one onto a stack, with X the range of the newest two and Y the range of the two before them:
///   while there are three or more points and X >= Y:
///     if Y contains the stack's first point S: count Y as a half cycle and drop S;
///     else: count Y as one cycle and drop its two points.
/// At the end every range left between consecutive points is a half cycle.
/// The ASTM worked example (Fig. 6, Table 4), -2 1 -3 5 -1 3 -4 4 -2, gives one cycle of range 4
/// and half cycles of ranges 3, 4, 6, 8, 8, 9.
#include <span>
#include <vector>

namespace fowt::post {

/// One counted cycle: range = |peak - valley| and mean = (peak + valley)/2 [channel unit],
/// count = 1 (a closed cycle) or 0.5 (a half cycle).
struct Cycle {
  double range = 0.0;
  double mean = 0.0;
  double count = 1.0;
};

/// The reversals of `x`: its first and last samples and every sample where the slope changes sign
/// (a plateau counts once, at its first sample). Non-finite samples are the caller's to refuse.
std::vector<double> turning_points(std::span<const double> x);

/// The rainflow cycles of the history `x` (reversals taken by turning_points), in the order they
/// close; the residue's half cycles last, from the oldest. Fewer than two reversals: none.
std::vector<Cycle> rainflow(std::span<const double> x);

}  // namespace fowt::post
