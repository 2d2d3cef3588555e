// post/comparison.hpp against closed forms: Pearson's r of sin and cos over whole periods is 0, of a
// series and an affine map of it +-1; the rms difference of two unit sines phi apart is
// sqrt(2) sin(phi/2) (mean of (sin(t+phi) - sin t)^2 = 2 sin^2(phi/2) * 2 * 1/2); a run sampled
// coarser than the reference and linear in time is interpolated exactly; the window and the run's
// time span trim the reference's samples.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "post/comparison.hpp"

using namespace fowt;

namespace {

constexpr double kTwoPi = 6.283185307179586;

struct Series {
  std::vector<double> t, x;
};

template <class F>
Series sampled(double t0, double t1, std::size_t n, F f) {
  Series s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n - 1);
    s.t.push_back(t);
    s.x.push_back(f(t));
  }
  return s;
}

}  // namespace

TEST(Comparison, SineAgainstCosineAndAffineMaps) {
  // 10 whole periods sampled at 1000 points per period, the last point (a repeat of the first) left out.
  Series a = sampled(0.0, 10.0, 10001, [](double t) { return std::sin(kTwoPi * t); });
  a.t.pop_back();
  a.x.pop_back();
  Series b = a, c = a, d = a;
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    b.x[i] = std::cos(kTwoPi * a.t[i]);
    c.x[i] = 2.0 * a.x[i] + 1.0;
    d.x[i] = -3.0 * a.x[i];
  }
  const post::TimeWindow all;
  const auto ab = post::compare_channel(a.t, a.x, b.t, b.x, all);
  EXPECT_NEAR(ab.correlation, 0.0, 1e-12);
  EXPECT_NEAR(ab.std_ref, std::sqrt(0.5), 1e-12);  // a unit sine's std: 1/sqrt(2)
  EXPECT_NEAR(ab.rms_difference, 1.0, 1e-12);      // phi = 90 deg: sqrt(2) sin(45 deg) = 1
  const auto ac = post::compare_channel(a.t, a.x, c.t, c.x, all);
  EXPECT_NEAR(ac.correlation, 1.0, 1e-12);
  EXPECT_NEAR(ac.mean_run, 1.0, 1e-12);
  EXPECT_NEAR(ac.std_run, 2.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(post::compare_channel(a.t, a.x, d.t, d.x, all).correlation, -1.0, 1e-12);
  EXPECT_EQ(ab.n, 10000u);
}

TEST(Comparison, RmsDifferenceOfShiftedSines) {
  for (double phi : {0.3, 1.0, 2.5}) {
    Series a = sampled(0.0, 5.0, 5001, [](double t) { return std::sin(kTwoPi * t); });
    Series b = sampled(0.0, 5.0, 5001, [phi](double t) { return std::sin(kTwoPi * t + phi); });
    a.t.pop_back(), a.x.pop_back(), b.t.pop_back(), b.x.pop_back();
    const auto c = post::compare_channel(a.t, a.x, b.t, b.x, {});
    EXPECT_NEAR(c.rms_difference, std::sqrt(2.0) * std::sin(phi / 2.0), 1e-12) << phi;
    EXPECT_NEAR(c.correlation, std::cos(phi), 1e-12) << phi;  // r of two sines phi apart: cos(phi)
  }
}

TEST(Comparison, CoarseRunInterpolatedAndWindowTrimmed) {
  const Series ref = sampled(0.0, 10.0, 1001, [](double t) { return 3.0 * t - 1.0; });
  const Series run = sampled(2.0, 8.0, 7, [](double t) { return 3.0 * t - 1.0; });  // every 1 s, on 2..8 s
  const auto c = post::compare_channel(ref.t, ref.x, run.t, run.x, {});
  EXPECT_EQ(c.n, 601u);  // the reference's samples at 2.00 .. 8.00 s
  EXPECT_NEAR(c.rms_difference, 0.0, 1e-12);
  EXPECT_NEAR(c.mean_ref, 3.0 * 5.0 - 1.0, 1e-12);
  post::TimeWindow w;
  w.t_start_s = 4.0;
  w.t_end_s = 6.0;
  EXPECT_EQ(post::compare_channel(ref.t, ref.x, run.t, run.x, w).n, 201u);
  w.t_start_s = 9.0;
  w.t_end_s = 10.0;
  EXPECT_THROW(post::compare_channel(ref.t, ref.x, run.t, run.x, w), InputError);  // outside the run
}

TEST(Comparison, ConstantSeriesHasNoCorrelation) {
  const Series a = sampled(0.0, 1.0, 11, [](double) { return 2.0; });
  const Series b = sampled(0.0, 1.0, 11, [](double t) { return t; });
  EXPECT_TRUE(std::isnan(post::compare_channel(a.t, a.x, b.t, b.x, {}).correlation));
}
