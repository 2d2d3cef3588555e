// The Rayleigh distribution of the hub-height mean wind (IEC 61400-1 ed. 3, 6.3.1.1) and the bins
// of a load-case table, against the closed form evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "post/wind_distribution.hpp"

using namespace fowt::post;

TEST(WindDistribution, RayleighCdfIsTheIecClosedForm) {
  // Class I: V_ave = 0.2 V_ref = 10 m/s. P_R(V < 10) = 1 - exp(-pi/4) = 0.544061... (pi/4 = 0.785398,
  // exp(-0.785398) = 0.455938).
  EXPECT_NEAR(rayleigh_cdf(10.0, 10.0), 0.5440618, 1e-7);
  // P_R(V < 25) = 1 - exp(-pi 1.25^2) = 1 - exp(-4.908739) = 0.9926182 (exp(-4.908739) = 0.0073818).
  EXPECT_NEAR(rayleigh_cdf(25.0, 10.0), 0.9926182, 1e-7);
  EXPECT_EQ(rayleigh_cdf(0.0, 10.0), 0.0);
  EXPECT_EQ(rayleigh_cdf(-1.0, 10.0), 0.0);
  EXPECT_THROW(rayleigh_cdf(1.0, 0.0), fowt::InputError);
}

TEST(WindDistribution, BinsBetweenCutInAndCutOutSumToTheCdfBetweenThem) {
  // Bins 4, 6, ..., 24 m/s, edges 3, 5, ..., 23, 25 (cut-in 3, cut-out 25), class II (V_ave 8.5).
  std::vector<double> v;
  for (int i = 4; i <= 24; i += 2) v.push_back(i);
  const std::vector<double> e = bin_edges(v, 3.0, 25.0);
  ASSERT_EQ(e.size(), 12u);
  EXPECT_EQ(e[0], 3.0);
  EXPECT_EQ(e[1], 5.0);
  EXPECT_EQ(e[11], 25.0);
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    const double p = rayleigh_bin_probability(e[i], e[i + 1], 8.5);
    // exp(-pi (V1/2Vave)^2) - exp(-pi (V2/2Vave)^2), IEC 61400-1 6.3.1.1 written out.
    const double a = e[i] / 17.0, b = e[i + 1] / 17.0;
    EXPECT_NEAR(p, std::exp(-M_PI * a * a) - std::exp(-M_PI * b * b), 1e-15);
    sum += p;
  }
  // P(3 < V < 25) = exp(-pi (3/17)^2) - exp(-pi (25/17)^2) = 0.9067985 - 0.0011204 = 0.9056781.
  EXPECT_NEAR(sum, 0.9056781, 1e-7);
  EXPECT_NEAR(sum, rayleigh_cdf(25.0, 8.5) - rayleigh_cdf(3.0, 8.5), 1e-14);
  EXPECT_THROW(rayleigh_bin_probability(5.0, 3.0, 8.5), fowt::InputError);
}
