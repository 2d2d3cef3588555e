#pragma once
/// \file Two records of one channel compared, as a code-to-code or model-test comparison reports
/// them: the second record (a run) linearly interpolated onto the first's (the reference's) times
/// within a window, then the means, population standard deviations, Pearson's correlation of the
/// two series and the rms of their difference. `fowtsim compare` (docs/postprocessing.md).
#include <span>

#include "post/statistics.hpp"

namespace fowt::post {

struct ChannelComparison {
  std::size_t n = 0;           ///< reference samples compared
  double mean_ref = 0, mean_run = 0;
  double std_ref = 0, std_run = 0;
  double correlation = 0;      ///< Pearson's r of the two series; NaN when either is constant
  double rms_difference = 0;   ///< sqrt(mean((run - ref)^2)), the means included
};

/// `run` (at times `t_run`, increasing) against `ref` (at `t_ref`, increasing), over the reference's
/// samples inside `w` and inside the run's time span. Throws InputError when fewer than 2 samples
/// remain or the sizes differ from their time vectors.
ChannelComparison compare_channel(std::span<const double> t_ref, std::span<const double> ref,
                                  std::span<const double> t_run, std::span<const double> run, const TimeWindow& w);

}  // namespace fowt::post
