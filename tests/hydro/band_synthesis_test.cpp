// BandSynthesis (chirp-z blocks of a band-limited periodic series) against the direct sum
// x[s] = sum_n Y[n] e^{2 pi i n s / N}, evaluated here term by term (the closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "hydro/band_synthesis.hpp"

namespace fowt::hydro {
namespace {

std::complex<double> direct(const std::vector<std::complex<double>>& y, long h, long n_period, long s) {
  std::complex<double> x = 0.0;
  for (long n = -h; n <= h; ++n) {
    const long k = ((n * s) % n_period + n_period) % n_period;  // the phase's integer, reduced exactly
    x += y[static_cast<std::size_t>(n + h)] * std::polar(1.0, 2.0 * 3.14159265358979323846 * k / n_period);
  }
  return x;
}

// Blocks anywhere (the start, across the period's end, many periods on) equal the direct sum to
// 1e-12 of sum |Y| (double rounding of the two FFTs; the kinematics table's floats are 6e-8).
TEST(BandSynthesis, BlocksEqualTheDirectSumAnywhereInThePeriod) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (const auto& [n_period, h, block] : std::vector<std::tuple<long, long, std::size_t>>{
           {1000, 60, 97}, {14400, 1260, 259}, {7, 3, 5}, {4096, 1, 1}}) {
    std::vector<std::complex<double>> y(static_cast<std::size_t>(2 * h + 1));
    double norm = 0.0;
    for (auto& c : y) {
      c = {g(rng), g(rng)};
      norm += std::abs(c);
    }
    const BandSynthesis bs(static_cast<std::size_t>(n_period), static_cast<std::size_t>(h), block);
    EXPECT_GE(bs.fft_length(), bs.band() + block - 1);
    BandSynthesis::Work w;
    BandSynthesis::Phases ph;
    std::vector<std::complex<double>> out(block);
    for (long s0 : {0L, 5L, n_period - 2, 3 * n_period + 11, 1000003L}) {
      bs.phases(static_cast<std::size_t>(s0), ph);
      bs.synthesise(y.data(), ph, w, out.data());
      for (std::size_t r = 0; r < block; ++r) {
        const std::complex<double> ref = direct(y, h, n_period, s0 + static_cast<long>(r));
        EXPECT_LT(std::abs(out[r] - ref), 1e-12 * norm) << "N " << n_period << " s0 " << s0 << " r " << r;
      }
    }
  }
}

TEST(BandSynthesis, RefusesABandWiderThanThePeriod) {
  EXPECT_THROW(BandSynthesis(10, 5, 4), std::exception);  // 2h + 1 = 11 > N
  EXPECT_THROW(BandSynthesis(10, 2, 0), std::exception);
  EXPECT_EQ(smooth_fft_length(97.0), 100u);
  EXPECT_EQ(smooth_fft_length(3.0, 64), 64u);
}

}  // namespace
}  // namespace fowt::hydro
