#include "post/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"

namespace fowt::post {

ChannelComparison compare_channel(std::span<const double> t_ref, std::span<const double> ref,
                                  std::span<const double> t_run, std::span<const double> run, const TimeWindow& w) {
  if (t_ref.size() != ref.size() || t_run.size() != run.size())
    throw InputError("compare: a channel's length differs from its time column's");
  if (t_run.size() < 2) throw InputError("compare: the run has fewer than 2 samples");
  std::vector<double> a, b;
  std::size_t k = 0;
  for (std::size_t i = 0; i < t_ref.size(); ++i) {
    const double t = t_ref[i];
    if (t < w.t_start_s || t > w.t_end_s || t < t_run.front() || t > t_run.back()) continue;
    while (k + 2 < t_run.size() && t_run[k + 1] < t) ++k;
    const double h = t_run[k + 1] - t_run[k];
    const double s = h > 0.0 ? std::clamp((t - t_run[k]) / h, 0.0, 1.0) : 0.0;
    a.push_back(ref[i]);
    b.push_back((1.0 - s) * run[k] + s * run[k + 1]);
  }
  if (a.size() < 2) throw InputError("compare: fewer than 2 reference samples lie in the window and in the run's time span");
  ChannelComparison c;
  c.n = a.size();
  const double n = static_cast<double>(c.n);
  double amax = 0.0, bmax = 0.0;
  for (std::size_t i = 0; i < c.n; ++i) {
    c.mean_ref += a[i];
    c.mean_run += b[i];
    amax = std::max(amax, std::abs(a[i]));
    bmax = std::max(bmax, std::abs(b[i]));
  }
  c.mean_ref /= n;
  c.mean_run /= n;
  double saa = 0, sbb = 0, sab = 0, sd = 0;
  for (std::size_t i = 0; i < c.n; ++i) {
    const double da = a[i] - c.mean_ref, db = b[i] - c.mean_run;
    saa += da * da;
    sbb += db * db;
    sab += da * db;
    sd += (b[i] - a[i]) * (b[i] - a[i]);
  }
  c.std_ref = std::sqrt(saa / n);
  c.std_run = std::sqrt(sbb / n);
  // A series constant to rounding (its spread below 1e-13 of its size) has no correlation.
  const auto varies = [n](double s2, double xmax) { return s2 > n * (1e-13 * xmax) * (1e-13 * xmax) && s2 > 0.0; };
  c.correlation = varies(saa, amax) && varies(sbb, bmax) ? sab / std::sqrt(saa * sbb) : std::numeric_limits<double>::quiet_NaN();
  c.rms_difference = std::sqrt(sd / n);
  return c;
}

}  // namespace fowt::post
