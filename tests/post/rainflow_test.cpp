// Rainflow counting (post/rainflow.hpp) against ASTM E1049-85's worked example and histories whose
// cycles are known by hand.
#include "post/rainflow.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

namespace fowt::post {
namespace {

/// (range, mean, count) sorted, for comparing multisets of cycles.
std::vector<std::tuple<double, double, double>> sorted(const std::vector<Cycle>& c) {
  std::vector<std::tuple<double, double, double>> v;
  for (const Cycle& x : c) v.emplace_back(x.range, x.mean, x.count);
  std::sort(v.begin(), v.end());
  return v;
}

TEST(Rainflow, AstmE1049WorkedExample) {
  // ASTM E1049-85 (2017), Fig. 6 and Table 4 (rainflow counting, section 5.4.4): the history
  // -2 1 -3 5 -1 3 -4 4 -2 counts to range 3: 0.5, range 4: 1.5, range 6: 0.5, range 8: 1.0,
  // range 9: 0.5 cycles. Cycle by cycle (the standard's Fig. 6b-6i): the half cycles -2/1, 1/-3,
  // -3/5, 5/-4, the full cycle -1/3, and the residue's -4/4, 4/-2 halves.
  const std::vector<double> x{-2, 1, -3, 5, -1, 3, -4, 4, -2};
  const std::vector<Cycle> c = rainflow(x);
  std::map<double, double> by_range;
  for (const Cycle& k : c) by_range[k.range] += k.count;
  const std::map<double, double> table4{{3.0, 0.5}, {4.0, 1.5}, {6.0, 0.5}, {8.0, 1.0}, {9.0, 0.5}};
  EXPECT_EQ(by_range, table4);
  // The cycles with their means, in the order the standard counts them.
  const std::vector<std::tuple<double, double, double>> expected{
      {3.0, -0.5, 0.5}, {4.0, -1.0, 0.5}, {4.0, 1.0, 1.0}, {8.0, 1.0, 0.5}, {9.0, 0.5, 0.5}, {8.0, 0.0, 0.5}, {6.0, 1.0, 0.5}};
  ASSERT_EQ(c.size(), expected.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_DOUBLE_EQ(c[i].range, std::get<0>(expected[i])) << "cycle " << i;
    EXPECT_DOUBLE_EQ(c[i].mean, std::get<1>(expected[i])) << "cycle " << i;
    EXPECT_DOUBLE_EQ(c[i].count, std::get<2>(expected[i])) << "cycle " << i;
  }
}

TEST(Rainflow, TurningPointsDropRampsAndPlateaus) {
  // By hand: 0 up to 2 (through 1 and a plateau at 2), down to -1, up to 3, flat to the end.
  const std::vector<double> x{0, 1, 2, 2, 2, 0, -1, -1, 3, 3};
  EXPECT_EQ(turning_points(x), (std::vector<double>{0, 2, -1, 3}));
  EXPECT_TRUE(turning_points(std::vector<double>{}).empty());
  EXPECT_EQ(turning_points(std::vector<double>{5, 5, 5}), (std::vector<double>{5}));
}

TEST(Rainflow, ConstantAmplitudeSignalIsItsCycles) {
  // A sine of amplitude 2 sampled on its crests and troughs, 0 2 -2 2 -2 ... 2 0 (n crests):
  // the reduced history has the ranges 0/2, then 2n - 2 ranges of 4, then 2/0; every range is one
  // half cycle of its own size (closed cycles are two of them), so n - 1 cycles of range 4 and one
  // of range 2 (the end quarters, half each).
  const int n = 10;
  std::vector<double> x{0.0};
  for (int i = 0; i < n; ++i) {
    x.push_back(2.0);
    if (i + 1 < n) x.push_back(-2.0);
  }
  x.push_back(0.0);
  double cycles4 = 0.0, cycles2 = 0.0;
  for (const Cycle& c : rainflow(x)) (c.range == 4.0 ? cycles4 : cycles2) += c.count;
  EXPECT_DOUBLE_EQ(cycles4, (2.0 * n - 2.0) / 2.0);  // 2n - 2 reversal-to-reversal ranges of 4
  EXPECT_DOUBLE_EQ(cycles2, 1.0);                    // the two end quarters, half each
}

TEST(Rainflow, ASmallCycleInsideALargeOneClosesFirst) {
  // 0 10 4 6 0 (Downing & Socie's classic): the excursion 4/6 closes a full cycle of range 2, mean 5;
  // the rest, 0/10 and 10/0, are two halves of range 10.
  const std::vector<Cycle> c = rainflow(std::vector<double>{0, 10, 4, 6, 0});
  EXPECT_EQ(sorted(c), (std::vector<std::tuple<double, double, double>>{{2.0, 5.0, 1.0}, {10.0, 5.0, 0.5}, {10.0, 5.0, 0.5}}));
}

TEST(Rainflow, EveryRangeIsCountedOnce) {
  // Whatever the history, ASTM 5.4.4 counts N - 1 halves from N reversals: a full cycle takes two
  // points away and counts two halves, a half cycle one and one, and a residue of r points r - 1.
  std::vector<double> x;
  unsigned s = 12345u;
  for (int i = 0; i < 5000; ++i) {
    s = s * 1103515245u + 12345u;
    x.push_back(static_cast<double>((s >> 16) & 0x7fff) / 32768.0);
  }
  const std::size_t reversals = turning_points(x).size();
  double halves = 0.0;
  for (const Cycle& c : rainflow(x)) halves += 2.0 * c.count;
  EXPECT_DOUBLE_EQ(halves, static_cast<double>(reversals - 1));
}

}  // namespace
}  // namespace fowt::post
