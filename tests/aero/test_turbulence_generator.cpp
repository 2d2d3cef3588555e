// The turbulence generator (aero/veers_generator.hpp) against IEC 61400-1 ed. 3 and TurbSim's
// summary of the NREL 5 MW deck (data/turbsim/90m_12mps_twr.sum, OpenFAST r-test, Apache-2.0):
// one-point Kaimal spectra per octave band, the u coherence, the NTM intensity, the mean profile,
// the Cholesky factor, reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <cstring>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "aero/turbulence_coherence.hpp"
#include "aero/turbulence_spectrum.hpp"
#include "aero/veers_generator.hpp"
#include "core/error.hpp"

namespace fowt::aero {
namespace {

const IecClass kClassB{50.0, 0.14};

TurbulenceSpec spec(int ny, int nz, double width, double height, double duration, std::uint64_t seed) {
  TurbulenceSpec s;
  s.grid = {ny, nz, width, height, 90.0, 0.05, duration, false};
  s.reference_speed_ms = 12.0;
  s.reference_height_m = 90.0;
  s.shear_exponent = 0.2;
  s.sigma_u_ms = iec_sigma1(IecTurbulenceModel::ntm, 12.0, kClassB);
  s.seed = seed;
  return s;
}

/// The fluctuation series of component c at grid point (iz, iy).
std::vector<double> series(const FullFieldData& f, int iz, int iy, int c) {
  std::vector<double> x(f.nt);
  double mean = 0.0;
  for (int it = 0; it < f.nt; ++it) mean += x[it] = f.grid[f.grid_index(it, iz, iy) + c];
  mean /= f.nt;
  for (double& v : x) v -= mean;
  return x;
}

std::vector<std::complex<double>> dft(const std::vector<double>& x) {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);
  return X;
}

TEST(TurbulenceSpectrum, IecValuesOfTheTurbSimDeck) {
  // TurbSim's .sum of 90m_12mps_twr (class B, NTM, 12 m/s at 90 m): "Characteristic value of
  // standard deviation = 2.044 m/s", "hub turbulence intensity = 17.033%", "Turbulence scale =
  // 42.000 m", "u-component integral scale = 340.200 m", "Coherency scale = 340.200 m".
  const double s1 = iec_sigma1(IecTurbulenceModel::ntm, 12.0, kClassB);
  EXPECT_NEAR(s1, 2.044, 5e-4);
  EXPECT_NEAR(100.0 * s1 / 12.0, 17.033, 5e-4);
  EXPECT_DOUBLE_EQ(iec_turbulence_scale(90.0), 42.0);
  const IecKaimalScales k = iec_kaimal_scales(s1, 90.0);
  EXPECT_NEAR(k.length_m[0], 340.2, 1e-9);
  EXPECT_NEAR(k.coherence_scale_m, 340.2, 1e-9);
  EXPECT_NEAR(k.length_m[1], 113.4, 1e-9);  // 2.7 x 42 (IEC table B.1)
  EXPECT_NEAR(k.length_m[2], 27.72, 1e-9);  // 0.66 x 42
  EXPECT_NEAR(k.sigma_ms[1], 0.8 * s1, 1e-12);
  EXPECT_NEAR(k.sigma_ms[2], 0.5 * s1, 1e-12);
  // Lambda_1 = 0.7 z below 60 m (IEC 6.3.1): 35 m at 50 m.
  EXPECT_DOUBLE_EQ(iec_turbulence_scale(50.0), 35.0);
  // TurbSim's "(12.000, 0.353E-03) u-component coherence parameters": a and 0.12 / L_c.
  EXPECT_NEAR(0.12 / k.coherence_scale_m, 0.353e-3, 5e-7);
  // ETM (IEC eq. 19), class IB at 12 m/s: 2 x 0.14 (0.072 (10/2 + 3)(12/2 - 4) + 10) = 3.12256 m/s.
  EXPECT_NEAR(iec_sigma1(IecTurbulenceModel::etm, 12.0, kClassB), 3.12256, 1e-9);
  // Turbulent EWM (6.3.2.1): sigma_1 = 0.11 V_hub; V_e50 = 1.4 V_ref, V_e1 = 0.8 V_e50.
  EXPECT_NEAR(iec_sigma1(IecTurbulenceModel::ewm50, 70.0, kClassB), 7.7, 1e-12);
  EXPECT_NEAR(iec_extreme_speed(IecTurbulenceModel::ewm50, kClassB), 70.0, 1e-12);
  EXPECT_NEAR(iec_extreme_speed(IecTurbulenceModel::ewm1, kClassB), 56.0, 1e-12);
}

TEST(TurbulenceSpectrum, KaimalIntegratesToTheVariance) {
  // The one-sided spectrum integrates to sigma^2 (IEC B.12 normalisation): the closed form over
  // (0, inf), and a Simpson sum of the PSD itself over a band against the closed form.
  EXPECT_NEAR(iec_kaimal_band_variance(0.0, INFINITY, 2.0, 340.2, 12.0), 4.0, 1e-12);
  double sum = 0.0;  // Simpson's rule
  const int n = 20000;
  const double fa = 0.01, fb = 1.0, h = (fb - fa) / n;
  for (int i = 0; i <= n; ++i)
    sum += (i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0) * iec_kaimal_psd(fa + i * h, 2.0, 340.2, 12.0) * h / 3.0;
  EXPECT_NEAR(sum, iec_kaimal_band_variance(fa, fb, 2.0, 340.2, 12.0), 1e-8);
}

TEST(TurbulenceCoherence, CholeskyFactorReproducesTheIecCoherence) {
  // A 6 x 5 grid (dy 8 m, dz 6 m) and two tower points: L L^T = exp(-alpha r) wherever that is
  // above the cutoff, and |L L^T - C| < cutoff elsewhere (the envelope's promise).
  CoherencePoints p;
  for (int k = 2; k >= 1; --k) {
    p.level_start.push_back(p.size());
    p.y_m.push_back(0.0);
    p.z_m.push_back(40.0 - 6.0 * k);
  }
  for (int iz = 0; iz < 5; ++iz) {
    p.level_start.push_back(p.size());
    for (int iy = 0; iy < 6; ++iy) {
      p.y_m.push_back(-20.0 + 8.0 * iy);
      p.z_m.push_back(40.0 + 6.0 * iz);
    }
  }
  p.level_start.push_back(p.size());
  CoherenceFactor f(p);
  for (double f_hz : {0.0, 0.02, 0.1, 0.3, 1.0, 3.0}) {
    const double alpha = iec_coherence_decay(f_hz, 12.0, 340.2);
    f.factor(alpha, 1e-4);
    const Eigen::MatrixXd L = f.dense_factor();
    const Eigen::MatrixXd C = L * L.transpose();
    double worst = 0.0;
    for (int i = 0; i < p.size(); ++i)
      for (int j = 0; j < p.size(); ++j) {
        const double r = std::hypot(p.y_m[i] - p.y_m[j], p.z_m[i] - p.z_m[j]);
        worst = std::max(worst, std::abs(C(i, j) - iec_coherence(f_hz, r, 12.0, 340.2)));
      }
    EXPECT_LT(worst, 1e-4) << "f = " << f_hz << " Hz";
  }
  f.factor(iec_coherence_decay(3.0, 12.0, 340.2), 1e-4);  // nearest pair 6 m: exp(-18) < 1e-4
  EXPECT_TRUE(f.identity());
}

TEST(TurbulenceGenerator, OnePointSpectraMatchIecKaimalPerOctave) {
  // Mean periodogram over 80 seeds x the 4 points of a 2 x 2 grid (5 m) per octave band against
  // the IEC Kaimal spectrum (eq. B.12) at the same frequencies: within 5 % in every band from
  // 1/300 Hz to 8 Hz. v and w have a deterministic amplitude per frequency (no coherence: exact to
  // rounding); u's amplitude at a point is random where the points' coherence is neither 0 nor 1
  // (std <= 0.71 per frequency and record), which leaves about 1.5 % of scatter per band here.
  const int seeds = 80;
  std::vector<std::vector<double>> P(3);
  int N = 0;
  double df = 0.0;
  for (int sd = 1; sd <= seeds; ++sd) {
    const FullFieldData f = generate_turbulence(spec(2, 2, 5.0, 5.0, 600.0, sd));
    N = f.nt;
    df = 1.0 / (N * f.dt_s);
    for (int c = 0; c < 3; ++c) {
      P[c].resize(N / 2, 0.0);
      for (int iz = 0; iz < 2; ++iz)
        for (int iy = 0; iy < 2; ++iy) {
          const auto X = dft(series(f, iz, iy, c));
          for (int k = 1; k < N / 2; ++k) P[c][k] += 2.0 * std::norm(X[k]) / (double(N) * N * df) / (seeds * 4.0);
        }
    }
  }
  ASSERT_EQ(N, 12000);
  const IecKaimalScales sc = iec_kaimal_scales(iec_sigma1(IecTurbulenceModel::ntm, 12.0, kClassB), 90.0);
  double worst[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < 3; ++c) {
    for (double fa = 2.0 * df; fa < 8.0; fa *= 2.0) {
      double sim = 0.0, iec = 0.0;
      for (int k = 1; k < N / 2; ++k) {
        const double fk = k * df;
        if (fk < fa || fk >= 2.0 * fa) continue;
        sim += P[c][k];
        iec += iec_kaimal_psd(fk, sc.sigma_ms[c], sc.length_m[c], 12.0);
      }
      EXPECT_NEAR(sim / iec, 1.0, 0.05) << "component " << c << ", octave from " << fa << " Hz";
      worst[c] = std::max(worst[c], std::abs(sim / iec - 1.0));
    }
  }
  std::printf("worst octave-band error of the one-point spectra: u %.2f %%, v %.2g %%, w %.2g %%\n", 100.0 * worst[0],
              100.0 * worst[1], 100.0 * worst[2]);
}

TEST(TurbulenceGenerator, UCoherenceMatchesIecExponentialModel) {
  // Co-coherence of u between grid points dy = 5, 10, 20 m apart (every such pair of the two rows
  // of a 9 x 2 grid), estimated from the series over 40 seeds and 21 frequency bins around f (each
  // bin weighted by 1 / S_u(f_k), so that the band's slope of S does not favour its low end),
  // against the mean of IEC eq. B.16 (a = 12, L_c = 340.2 m, V = 12 m/s) over the same bins. The
  // estimate's sampling error is
  // about (1 - Coh^2) / sqrt(n) with n >= 40 x 21 x 10 independent-ish products (fewer where the
  // pairs overlap): <= 0.02; the tolerance 0.05 is 2.5 of those.
  const int seeds = 40;
  const std::vector<double> fs = {0.05, 0.1, 0.2};
  const std::vector<int> sep = {1, 2, 4};
  std::vector<double> sxy(fs.size() * sep.size(), 0.0), sxx(sxy.size(), 0.0), syy(sxy.size(), 0.0);
  const IecKaimalScales sc = iec_kaimal_scales(2.044, 90.0);
  const double df = 1.0 / 600.0;
  for (int sd = 1; sd <= seeds; ++sd) {
    const FullFieldData f = generate_turbulence(spec(9, 2, 40.0, 5.0, 600.0, 100 + sd));
    ASSERT_EQ(f.nt, 12000);
    std::vector<std::vector<std::complex<double>>> X;
    for (int iz = 0; iz < 2; ++iz)
      for (int iy = 0; iy < 9; ++iy) X.push_back(dft(series(f, iz, iy, 0)));
    for (std::size_t j = 0; j < sep.size(); ++j)
      for (int iz = 0; iz < 2; ++iz)
        for (int iy = 0; iy + sep[j] < 9; ++iy) {
          const auto& A = X[iz * 9 + iy];
          const auto& B = X[iz * 9 + iy + sep[j]];
          for (std::size_t i = 0; i < fs.size(); ++i) {
            const int k0 = static_cast<int>(std::lround(fs[i] / df));
            const std::size_t q = i * sep.size() + j;
            for (int k = k0 - 10; k <= k0 + 10; ++k) {
              const double w = 1.0 / iec_kaimal_psd(k * df, sc.sigma_ms[0], sc.length_m[0], 12.0);
              sxy[q] += w * (A[k] * std::conj(B[k])).real();
              sxx[q] += w * std::norm(A[k]);
              syy[q] += w * std::norm(B[k]);
            }
          }
        }
  }
  for (std::size_t i = 0; i < fs.size(); ++i)
    for (std::size_t j = 0; j < sep.size(); ++j) {
      const std::size_t q = i * sep.size() + j;
      const double est = sxy[q] / std::sqrt(sxx[q] * syy[q]);
      const int k0 = static_cast<int>(std::lround(fs[i] / df));
      double iec = 0.0;
      for (int k = k0 - 10; k <= k0 + 10; ++k) iec += iec_coherence(k * df, 5.0 * sep[j], 12.0, 340.2) / 21.0;
      EXPECT_NEAR(est, iec, 0.05) << "f = " << fs[i] << " Hz, r = " << 5.0 * sep[j] << " m";
      std::printf("u coherence at %.2f Hz, %2.0f m: %.3f (IEC %.3f)\n", fs[i], 5.0 * sep[j], est, iec);
    }
}

TEST(TurbulenceGenerator, TurbulenceIntensityIsTheClassNtm) {
  // sigma_u over a 600 s periodic record is the Kaimal variance between the lowest and highest
  // frequencies it resolves, sigma_1^2 ((1 + 3 L/(V T))^(-2/3) - (1 + 6 f_N L/V)^(-2/3)) (the
  // closed form of IEC B.12 from 1/(2T) to the Nyquist f_N = 10 Hz): 0.9084 sigma_1^2 here, with
  // sigma_1 = 2.044 m/s the class B NTM value at 12 m/s (TurbSim's .sum). Averaged over the 9 grid
  // points and 3 seeds; the u amplitudes at a point are random only through the mixing of
  // coherent phases (<= 3 % in sigma_u at these separations), so the mean is within 2 %.
  const double s1 = 2.044, T = 600.0, L = 340.2, V = 12.0;
  const double frac = std::pow(1.0 + 3.0 * L / (V * T), -2.0 / 3.0) - std::pow(1.0 + 60.0 * L / V, -2.0 / 3.0);
  EXPECT_NEAR(frac, 0.9084, 5e-4);  // 1.14175^(-2/3) - 1702^(-2/3) = 0.91541 - 0.00701
  double var = 0.0;
  for (int sd = 1; sd <= 3; ++sd) {
    const FullFieldData f = generate_turbulence(spec(3, 3, 60.0, 60.0, T, 40 + sd));
    for (int iz = 0; iz < 3; ++iz)
      for (int iy = 0; iy < 3; ++iy) {
        double v = 0.0;
        for (double x : series(f, iz, iy, 0)) v += x * x;
        var += v / f.nt / 27.0;
      }
  }
  std::printf("sigma_u / U = %.4f, expected %.4f (IEC NTM class B %.4f x sqrt(%.4f))\n", std::sqrt(var) / V,
              s1 * std::sqrt(frac) / V, s1 / V, frac);
  EXPECT_NEAR(std::sqrt(var) / V, s1 * std::sqrt(frac) / V, 0.02 * s1 * std::sqrt(frac) / V);
}

TEST(TurbulenceGenerator, MeanProfileIsThePowerLaw) {
  // TurbSim's .sum mean profile of the same deck (PL, alpha 0.2, 12 m/s at 90 m; grid 145 m, tower
  // line): 162.5 m 13.51, 90 m 12.00, 17.5 m 8.65, and the tower points 12.7 m 8.11, 3.0 m 6.08 m/s.
  TurbulenceSpec s = spec(31, 31, 145.0, 145.0, 20.0, 7);
  s.grid.tower_points = true;
  const FullFieldData f = generate_turbulence(s);
  ASSERT_EQ(f.n_tower, 4);
  auto mean_u = [&](auto&& at) {
    double m = 0.0;
    for (int it = 0; it < f.nt; ++it) m += at(it);
    return m / f.nt;
  };
  EXPECT_NEAR(mean_u([&](int it) { return f.grid[f.grid_index(it, 30, 15)]; }), 13.51, 0.005);
  EXPECT_NEAR(mean_u([&](int it) { return f.grid[f.grid_index(it, 15, 15)]; }), 12.00, 0.005);
  EXPECT_NEAR(mean_u([&](int it) { return f.grid[f.grid_index(it, 0, 0)]; }), 8.65, 0.005);
  EXPECT_NEAR(mean_u([&](int it) { return f.tower[f.tower_index(it, 1)]; }), 8.11, 0.005);
  EXPECT_NEAR(mean_u([&](int it) { return f.tower[f.tower_index(it, 3)]; }), 6.08, 0.005);
  // Every row: the power law to float rounding (the series have no mean of their own).
  for (int iz = 0; iz < 31; ++iz) {
    const double z = f.z_bottom_m + iz * f.dz_m;
    EXPECT_NEAR(mean_u([&](int it) { return f.grid[f.grid_index(it, iz, 7)]; }), 12.0 * std::pow(z / 90.0, 0.2), 1e-4);
    EXPECT_NEAR(mean_u([&](int it) { return f.grid[f.grid_index(it, iz, 7) + 2]; }), 0.0, 1e-4);
  }
  // Tower point 0 is the grid's bottom-centre point (TurbSim's .bts).
  for (int it = 0; it < f.nt; it += 37) EXPECT_EQ(f.tower[f.tower_index(it, 0)], f.grid[f.grid_index(it, 0, 15)]);
  EXPECT_DOUBLE_EQ(f.z_bottom_m, 17.5);
  EXPECT_NEAR(f.dz_m, 145.0 / 30.0, 1e-12);
  EXPECT_TRUE(f.periodic);
  EXPECT_NO_THROW(f.validate());
}

TEST(TurbulenceGenerator, SameSeedSameBitsOtherSeedOtherField) {
  const FullFieldData a = generate_turbulence(spec(4, 3, 30.0, 20.0, 30.0, 5));
  const FullFieldData b = generate_turbulence(spec(4, 3, 30.0, 20.0, 30.0, 5));
  const FullFieldData c = generate_turbulence(spec(4, 3, 30.0, 20.0, 30.0, 6));
  ASSERT_EQ(a.grid.size(), b.grid.size());
  EXPECT_EQ(0, std::memcmp(a.grid.data(), b.grid.data(), a.grid.size() * sizeof(float)));
  EXPECT_NE(0, std::memcmp(a.grid.data(), c.grid.data(), a.grid.size() * sizeof(float)));
}

TEST(TurbulenceGenerator, StepsAreFftFriendly) {
  TurbulenceGridSpec g{3, 3, 10.0, 10.0, 50.0, 0.05, 600.0, false};
  EXPECT_EQ(turbulence_steps(g), 12000);  // 4 x 2^3 3 5^3
  g.duration_s = 630.0;
  EXPECT_EQ(turbulence_steps(g), 12600);  // TurbSim's "Number of time steps in the FFT = 12600"
  g.duration_s = 630.01;
  EXPECT_EQ(turbulence_steps(g), 12800);  // 12601 up to a multiple of 4 whose quarter has factors 2, 3, 5, 7 only: 4 x 2^7 5^2
}

TEST(TurbulenceGenerator, BadSpecsAreInputErrors) {
  TurbulenceSpec s = spec(1, 3, 30.0, 20.0, 30.0, 5);
  EXPECT_THROW(generate_turbulence(s), InputError);
  s = spec(3, 3, 30.0, 20.0, 30.0, 5);
  s.reference_speed_ms = -1.0;
  EXPECT_THROW(generate_turbulence(s), InputError);
  s = spec(3, 3, 30.0, 200.0, 30.0, 5);  // bottom row below the surface
  EXPECT_THROW(generate_turbulence(s), InputError);
}

}  // namespace
}  // namespace fowt::aero
