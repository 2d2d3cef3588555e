// Damage-equivalent loads and Miner damage (post/fatigue.hpp) against closed forms: constant-
// amplitude loading, MLife's lifetime sum, and the narrow-band Gaussian (Rayleigh) DEL.
#include "post/fatigue.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "post/rainflow.hpp"
#include "synthetic_signals.hpp"

namespace fowt::post {
namespace {

/// n crests of a sine of amplitude a: x = a cos(2 pi t / T) sampled densely over n periods.
std::vector<double> sine(double a, int n_periods, int per_period) {
  std::vector<double> x;
  for (int k = 0; k <= n_periods * per_period; ++k) x.push_back(a * std::cos(test::kTwoPi * k / per_period));
  return x;
}

TEST(Fatigue, ConstantAmplitudeDelIsTheRangeScaledByCycleCount) {
  // A sine of amplitude 3 over 100 periods: 100 cycles of range 6 (ASTM counting: 99 closed or
  // paired halves plus the two end halves of the same range). Over N_eq = 100: DEL = 6 for every m;
  // over N_eq = 1000 (a 1 Hz DEL of a 0.1 Hz load over 1000 s): 6 (100/1000)^(1/m).
  const std::vector<Cycle> c = rainflow(sine(3.0, 100, 40));
  for (double m : {3.0, 4.0, 10.0}) {
    EXPECT_NEAR(damage_equivalent_load(c, m, 100.0), 6.0, 1e-12) << "m = " << m;
    EXPECT_NEAR(damage_equivalent_load(c, m, 1000.0), 6.0 * std::pow(0.1, 1.0 / m), 1e-12) << "m = " << m;
  }
}

TEST(Fatigue, MinerDamageOfConstantAmplitudeIsCyclesOverLife) {
  // 100 cycles of range 6 on N(S) = 1e6 (100/S)^3: N(6) = 1e6 (100/6)^3 = 4.6296e9 cycles, so
  // D = 100 / 4.6296e9 = 2.16e-8 (Palmgren-Miner).
  const std::vector<Cycle> c = rainflow(sine(3.0, 100, 40));
  const SnCurve sn{3.0, 100.0, 1e6};
  EXPECT_NEAR(miner_damage(c, sn), 100.0 / (1e6 * std::pow(100.0 / 6.0, 3.0)), 1e-20);
}

TEST(Fatigue, LifetimeDelIsTheWeightedPowerMeanOfShortTermDels) {
  // MLife Theory Manual eq. for the lifetime DEL: with each record's DEL over f_eq T_j, the lifetime
  // DEL over f_eq T_life is (sum_j w_j DEL_j^m)^(1/m). Two 600 s records: 600 cycles of range 2
  // (DEL_1 = 2 at 1 Hz) and 60 cycles of range 10 (DEL_2 = 10 (0.1)^(1/m)), weights 0.7 and 0.3.
  const double m = 4.0, T = 600.0, life = 20.0 * 365.25 * 86400.0;
  const std::vector<Cycle> c1(600, Cycle{2.0, 0.0, 1.0});
  const std::vector<Cycle> c2(60, Cycle{10.0, 0.0, 1.0});
  const double del1 = damage_equivalent_load(c1, m, T), del2 = damage_equivalent_load(c2, m, T);
  EXPECT_NEAR(del1, 2.0, 1e-12);
  EXPECT_NEAR(del2, 10.0 * std::pow(0.1, 0.25), 1e-12);
  const std::vector<LifetimeShare> shares{{range_moment(c1, m), T, 0.7}, {range_moment(c2, m), T, 0.3}};
  EXPECT_NEAR(lifetime_del(shares, m, life, life), std::pow(0.7 * std::pow(del1, m) + 0.3 * std::pow(del2, m), 1.0 / m), 1e-12);
  // Damage on N(S) = 2e6 (10/S)^4 over the life: cycles of range 2: 0.7 life/600 * 600, of range 10:
  // 0.3 life/600 * 60; D = sum n / N(S).
  const SnCurve sn{4.0, 10.0, 2e6};
  const double n1 = 0.7 * life, n2 = 0.3 * life / 10.0;
  EXPECT_NEAR(lifetime_damage(shares, sn, life) / (n1 / (2e6 * std::pow(10.0 / 2.0, 4.0)) + n2 / 2e6), 1.0, 1e-12);
}

TEST(Fatigue, NarrowBandGaussianDelMatchesTheRayleighClosedForm) {
  // A narrow-band Gaussian load (flat spectrum over 0.98-1.02 Hz): its ranges are twice Rayleigh-
  // distributed amplitudes, at the mean up-crossing rate nu0 = sqrt(m2/m0), so over N_eq = T
  // (1 Hz): DEL^m = nu0 E[S^m] = nu0 (2 sqrt(2) sigma)^m Gamma(1 + m/2) (e.g. DNV-RP-C203 (2016)
  // eq. D.3-1 for a Rayleigh stress-range distribution; Wirsching & Light 1980). The issue asks
  // for 2 %. Over seeds 1-8 this record (40 000 s, 40 000 cycles, sampled 40 points a period, which
  // misses crests by at most 0.3 %) gave ratios 0.9967-1.0028 for m = 3 and 0.9932-1.0070 for m = 4;
  // seed 7, used here, 0.9967 and 0.9932.
  const double f0 = 1.0, half_band = 0.02, T = 40000.0, dt = 1.0 / 40.0;
  const auto n = static_cast<std::size_t>(T / dt);
  const double df = 1.0 / T;
  const auto comps = test::random_phase_components([](double) { return 1.0; }, df,
                                                   static_cast<std::size_t>((f0 - half_band) * T),
                                                   static_cast<std::size_t>((f0 + half_band) * T), 7u);
  double m0 = 0.0, m2 = 0.0;
  for (const auto& c : comps) {
    m0 += 0.5 * c.amplitude * c.amplitude;
    m2 += 0.5 * c.amplitude * c.amplitude * c.f_Hz * c.f_Hz;
  }
  const double sigma = std::sqrt(m0), nu0 = std::sqrt(m2 / m0);
  const std::vector<Cycle> cycles = rainflow(test::synthesize(comps, dt, n));
  for (double m : {3.0, 4.0}) {
    const double rayleigh = std::pow(nu0, 1.0 / m) * 2.0 * std::sqrt(2.0) * sigma * std::pow(std::tgamma(1.0 + 0.5 * m), 1.0 / m);
    EXPECT_NEAR(damage_equivalent_load(cycles, m, T) / rayleigh, 1.0, 0.02) << "m = " << m;
  }
}

TEST(Fatigue, BadParametersAreInputErrors) {
  const std::vector<Cycle> c{{1.0, 0.0, 1.0}};
  EXPECT_THROW(damage_equivalent_load(c, 0.0, 1.0), InputError);
  EXPECT_THROW(damage_equivalent_load(c, 3.0, -1.0), InputError);
  EXPECT_THROW(miner_damage(c, SnCurve{3.0, 0.0, 1e6}), InputError);
  EXPECT_THROW(lifetime_del({}, 3.0, 1.0, 1.0), InputError);
  const std::vector<LifetimeShare> bad{{1.0, 0.0, 1.0}};
  EXPECT_THROW(lifetime_del(bad, 3.0, 1.0, 1.0), InputError);
}

}  // namespace
}  // namespace fowt::post
