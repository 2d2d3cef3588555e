// Waves from a measured elevation record (hydro/elevation_record.hpp, `elevation_series`; issue #23
// item 4): the DFT finds the cosines a record was made of, the components reproduce the record at
// its samples, propagate with the dispersion relation, and give Airy's kinematics. Every reference
// is a closed form written next to its assertion.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"
#include "hydro/elevation_record.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/wave_field.hpp"
#include "hydro/wave_kinematics_cache.hpp"

namespace fowt::hydro {
namespace {

constexpr double g0 = 9.80665;

struct Cosine {
  long j;  // frequency index on the record's grid, omega = 2 pi j / (N dt)
  double a, phase;
};

// eta_k = mean + sum a cos(2 pi j k / N + phase), the record the test writes.
std::vector<double> synthetic(std::size_t n, double mean, const std::vector<Cosine>& cs) {
  std::vector<double> eta(n, mean);
  for (std::size_t k = 0; k < n; ++k)
    for (const Cosine& c : cs)
      eta[k] += c.a * std::cos(2.0 * kPi * static_cast<double>(c.j * static_cast<long>(k) % static_cast<long>(n)) /
                                   static_cast<double>(n) +
                               c.phase);
  return eta;
}

SeaEnvironment sea(double depth) {
  SeaEnvironment e;
  e.depth_m = depth;
  e.gravity_ms2 = g0;
  return e;
}

WaveSystem series(std::shared_ptr<const ElevationRecord> r, double dir = 0.0, double xr = 0.0, double yr = 0.0) {
  WaveSystem s;
  s.kind = WaveKind::elevation_series;
  s.record = std::move(r);
  s.direction_rad = dir;
  s.reference_x_m = xr;
  s.reference_y_m = yr;
  return s;
}

// (a) Three known cosines on the grid of a record of N = 400 samples (Eigen's FFT: 400 = 2^4 5^2)
// and of N = 401 (a prime: Bluestein's transform), with a mean of 0.2 m. The components found are
// the three (amplitude and phase to 1e-12), everything else is rounding, and the sum of the
// components at t_k = k dt equals eta_k - mean to 1e-12 of max |eta|.
TEST(ElevationRecord, FindsTheCosinesItWasMadeOfAndReproducesTheSamples) {
  const std::vector<Cosine> cs = {{5, 1.0, 0.3}, {17, 0.4, -1.2}, {40, 0.15, 2.5}};
  for (std::size_t n : {400u, 401u}) {
    const double dt = 0.25;
    const std::vector<double> eta = synthetic(n, 0.2, cs);
    const auto rec = make_elevation_record(eta, dt, "synthetic");
    EXPECT_NEAR(rec->mean_m(), 0.2, 1e-13);  // X_0 / N: the mean, dropped from the waves
    const std::vector<WaveComponent> c = discretise({series(rec)}, sea(1000.0), Discretisation{});
    const double dw = 2.0 * kPi / (static_cast<double>(n) * dt);
    std::size_t found = 0;
    for (const WaveComponent& w : c) {
      const long j = std::lround(w.omega_rads / dw);
      EXPECT_NEAR(w.omega_rads, static_cast<double>(j) * dw, 1e-14 * w.omega_rads);
      const Cosine* known = nullptr;
      for (const Cosine& k : cs)
        if (k.j == j) known = &k;
      if (!known) {
        EXPECT_LT(w.amplitude_m, 1e-12) << "N " << n << " j " << j;  // rounding only
        continue;
      }
      ++found;
      EXPECT_NEAR(w.amplitude_m, known->a, 1e-12) << "N " << n << " j " << j;
      EXPECT_NEAR(std::remainder(w.phase_rad - known->phase, 2.0 * kPi), 0.0, 1e-12) << "N " << n << " j " << j;
    }
    EXPECT_EQ(found, 3u);
    const WaveField field(c, sea(1000.0), Stretching::vertical);
    double peak = 0.0;
    for (double e : eta) peak = std::max(peak, std::abs(e));
    for (std::size_t k = 0; k < n; ++k)
      ASSERT_NEAR(field.elevation(static_cast<double>(k) * dt, 0.0, 0.0), eta[k] - 0.2, 1e-12 * peak)
          << "N " << n << " sample " << k;
  }
}

// The Nyquist term of an even N, 0.3 (-1)^k, is one cosine of amplitude 0.3 at omega = pi / dt
// (X_{N/2} = 0.3 N is real: a = |X| / N, not 2 |X| / N), and the record is reproduced exactly.
TEST(ElevationRecord, KeepsTheNyquistTermOfAnEvenRecord) {
  const std::size_t n = 64;
  const double dt = 0.5;
  std::vector<double> eta = synthetic(n, 0.0, {{3, 0.5, 0.7}});
  for (std::size_t k = 0; k < n; ++k) eta[k] += (k % 2 ? -0.3 : 0.3);
  const auto rec = make_elevation_record(eta, dt, "nyquist");
  const std::vector<WaveComponent> c = discretise({series(rec)}, sea(1000.0), Discretisation{});
  const WaveComponent* top = nullptr;
  for (const WaveComponent& w : c)
    if (std::abs(w.omega_rads - kPi / dt) < 1e-12) top = &w;
  ASSERT_NE(top, nullptr);
  EXPECT_NEAR(top->amplitude_m, 0.3, 1e-13);
  EXPECT_NEAR(std::cos(top->phase_rad), 1.0, 1e-13);
  const WaveField field(c, sea(1000.0), Stretching::vertical);
  for (std::size_t k = 0; k < n; ++k)
    ASSERT_NEAR(field.elevation(static_cast<double>(k) * dt, 0.0, 0.0), eta[k], 1e-13) << k;
}

// The cut-offs drop the components outside [lo, hi] (HydroDyn's WvLowCOff / WvHiCOff), and a
// time offset shifts the record: the sea at simulation time t is the record at t + offset.
TEST(ElevationRecord, CutOffsAndTimeOffset) {
  const std::size_t n = 400;
  const double dt = 0.25, T = 100.0;  // omega_j = 2 pi j / 100 s
  const std::vector<Cosine> cs = {{5, 1.0, 0.3}, {17, 0.4, -1.2}, {40, 0.15, 2.5}};
  const auto rec = make_elevation_record(synthetic(n, 0.0, cs), dt, "cut");
  WaveSystem s = series(rec);
  s.omega_min_rads = 2.0 * kPi * 0.1;  // 0.1 .. 0.3 Hz keeps j = 17 (0.17 Hz) only
  s.omega_max_rads = 2.0 * kPi * 0.3;
  s.time_offset_s = 12.5;
  std::vector<WaveComponent> c = discretise({s}, sea(1000.0), Discretisation{});
  double kept = 0.0;
  for (const WaveComponent& w : c) {
    EXPECT_GE(w.omega_rads, s.omega_min_rads * (1.0 - 1e-12));  // a bin on a cut-off (0.1, 0.3 Hz) is kept
    EXPECT_LE(w.omega_rads, s.omega_max_rads * (1.0 + 1e-12));
    kept = std::max(kept, w.amplitude_m);
  }
  EXPECT_NEAR(kept, 0.4, 1e-12);
  const WaveField field(c, sea(1000.0), Stretching::vertical);
  for (double t : {0.0, 3.1, 47.0}) {
    // 0.4 cos(2 pi 17 (t + 12.5) / T - 1.2), plus rounding of the dropped-but-tiny rest
    EXPECT_NEAR(field.elevation(t, 0.0, 0.0), 0.4 * std::cos(2.0 * kPi * 17.0 * (t + 12.5) / T - 1.2), 1e-12) << t;
  }
}

// (b) Downstream of the reference point the record's waves arrive as Airy waves: one cosine of
// wavelength lambda (k = 2 pi / lambda) and omega from the dispersion relation in closed form,
// omega^2 = g k tanh(k h) (deep water, h = 5000 m: tanh(k h) = 1 in double; finite depth h = 20 m,
// k h = 1.26), recorded at (10, -5) over exactly 10 periods. At a point L = 37 m further along
// the direction theta = 30 deg: eta = a cos(omega t - k L + phi).
TEST(ElevationRecord, PropagatesDownstreamWithTheDispersionRelation) {
  for (double h : {5000.0, 20.0}) {
    const double lambda = 100.0, k = 2.0 * kPi / lambda;
    const double omega = std::sqrt(g0 * k * std::tanh(k * h));
    const std::size_t n = 400;
    const double dt = 10.0 * (2.0 * kPi / omega) / static_cast<double>(n);  // j = 10 on the grid
    const double a = 0.8, phi = -0.4, theta = 30.0 * kDegToRad, xr = 10.0, yr = -5.0, L = 37.0;
    const auto rec = make_elevation_record(synthetic(n, 0.0, {{10, a, phi}}), dt, "prop");
    const std::vector<WaveComponent> c = discretise({series(rec, theta, xr, yr)}, sea(h), Discretisation{});
    const WaveField field(c, sea(h), Stretching::vertical);
    const double x = xr + L * std::cos(theta), y = yr + L * std::sin(theta);
    for (double t : {0.0, 1.7, 23.4, 80.0}) {
      EXPECT_NEAR(field.elevation(t, x, y), a * std::cos(omega * t - k * L + phi), 1e-11) << "h " << h << " t " << t;
      EXPECT_NEAR(field.elevation(t, xr, yr), a * std::cos(omega * t + phi), 1e-11) << "h " << h << " t " << t;
    }
  }
}

// (c) Velocity and acceleration at depth of one recorded cosine against Airy's closed form
// (e.g. DNV-RP-C205 Table 3-1): with theta = omega t - k x + phi,
//   u = a omega cosh(k(z+h))/sinh(kh) cos(theta),  w = -a omega sinh(k(z+h))/sinh(kh) sin(theta),
//   du/dt = -a omega^2 cosh(k(z+h))/sinh(kh) sin(theta),  p = rho g a cosh(k(z+h))/cosh(kh) cos(theta),
// h = 30 m, lambda = 80 m, z = -12 m, x = 15 m downstream of the reference point (the origin).
TEST(ElevationRecord, KinematicsAtDepthAreAiry) {
  const double h = 30.0, lambda = 80.0, k = 2.0 * kPi / lambda;
  const double omega = std::sqrt(g0 * k * std::tanh(k * h));
  const std::size_t n = 256;
  const double dt = 8.0 * (2.0 * kPi / omega) / static_cast<double>(n);
  const double a = 1.1, phi = 0.9, z = -12.0, x = 15.0;
  const auto rec = make_elevation_record(synthetic(n, 0.0, {{8, a, phi}}), dt, "airy");
  SeaEnvironment env = sea(h);
  const std::vector<WaveComponent> c = discretise({series(rec)}, env, Discretisation{});
  const WaveField field(c, env, Stretching::vertical);
  for (double t : {0.3, 5.0, 11.1}) {
    const double th = omega * t - k * x + phi;
    const FluidKinematics kin = field.kinematics(t, Vec3(x, 0.0, z));
    const double ch = std::cosh(k * (z + h)) / std::sinh(k * h), sh = std::sinh(k * (z + h)) / std::sinh(k * h);
    EXPECT_NEAR(kin.velocity_ms.x(), a * omega * ch * std::cos(th), 1e-11) << t;
    EXPECT_NEAR(kin.velocity_ms.y(), 0.0, 1e-12) << t;
    EXPECT_NEAR(kin.velocity_ms.z(), -a * omega * sh * std::sin(th), 1e-11) << t;
    EXPECT_NEAR(kin.acceleration_ms2.x(), -a * omega * omega * ch * std::sin(th), 1e-11) << t;
    EXPECT_NEAR(kin.dynamic_pressure_Pa,
                env.density_kgm3 * g0 * a * std::cosh(k * (z + h)) / std::cosh(k * h) * std::cos(th), 1e-7)
        << t;
  }
}

// A 3 h record at 0.25 s (N = 43200 = 2^6 3^3 5^2) of Gaussian noise: its 21600 components give
// the record back at its samples; cut at 0.5 Hz (5400 components, as a case would cut a measured
// record) they take the kinematics table's FFT path: the FFT length is N itself (>= T / dt and
// >= 2 n_max + 1), so the table step is the record's, dt = T / N, and a run of 4 h stores one
// period (8 float channels per point). At the grid times the table holds the exact sum rounded
// to float (2^-24 relative per value): 1e-6 of the range.
TEST(ElevationRecord, ALongRecordTakesTheCachesFftPath) {
  const std::size_t n = 43200;
  const double dt = 0.25, T = static_cast<double>(n) * dt;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> eta(n);
  for (double& e : eta) e = gauss(rng);
  const auto rec = make_elevation_record(eta, dt, "long");
  const double mean = rec->mean_m();
  double peak = 0.0;
  for (double e : eta) peak = std::max(peak, std::abs(e - mean));
  const std::vector<WaveComponent> all = discretise({series(rec)}, sea(200.0), Discretisation{});
  EXPECT_EQ(all.size(), n / 2);
  const WaveField full(all, sea(200.0), Stretching::vertical);
  for (std::size_t k : {0u, 1u, 777u, 20000u, 43199u})
    EXPECT_NEAR(full.elevation(static_cast<double>(k) * dt, 0.0, 0.0), eta[k] - mean, 1e-10 * peak) << k;

  WaveSystem cut = series(rec);
  cut.omega_max_rads = 2.0 * kPi * 0.5;
  const std::vector<WaveComponent> c = discretise({cut}, sea(200.0), Discretisation{});
  EXPECT_EQ(c.size(), 5400u);
  const WaveField field(c, sea(200.0), Stretching::vertical);
  const WaveKinematicsCache cache(field, {CachePoint{Vec3(0.0, 0.0, -10.0)}, CachePoint{Vec3(0.0, 0.0, 0.0)}},
                                  4.0 * 3600.0, dt);
  // T / n_fft with n_fft = N; the table finds the step from differences of the frequencies (up to
  // pi rad/s, ulp 4e-16, over a step of 5.8e-4 rad/s): 1e-12 relative.
  EXPECT_NEAR(cache.dt(), dt, 1e-12 * dt);
  EXPECT_EQ(cache.table_bytes(), 2u * (n + 3u) * 8u * sizeof(float));  // one period, not 4 h
  double range = 0.0;
  for (double t = 0.0; t < 200.0; t += dt) range = std::max(range, std::abs(field.elevation(t, 0.0, 0.0)));
  for (std::size_t k : {0u, 1u, 777u, 20000u, 43199u}) {
    const double t = static_cast<double>(k) * dt;
    EXPECT_NEAR(cache.elevation(1, t), field.elevation(t, 0.0, 0.0), 1e-6 * range) << k;
    if (t + T < 4.0 * 3600.0) {  // within the run: the sea repeats with period N dt
      EXPECT_NEAR(cache.elevation(1, t + T), cache.elevation(1, t), 1e-6 * range) << k;
    }
  }
}

TEST(ElevationRecord, RejectsBadRecords) {
  EXPECT_THROW(make_elevation_record(std::vector<double>(7, 0.0), 0.1, "short"), InputError);
  std::vector<double> e(10, 0.0);
  e[3] = std::nan("");
  EXPECT_THROW(make_elevation_record(e, 0.1, "nan"), InputError);
  std::vector<double> t(10), v(10, 0.0);
  for (std::size_t k = 0; k < 10; ++k) t[k] = 0.1 * static_cast<double>(k);
  EXPECT_NO_THROW(make_elevation_record(t, v, "uniform"));
  t[4] += 0.0005;  // 0.5 % of a step: printed round-off, accepted
  EXPECT_NO_THROW(make_elevation_record(t, v, "rounded"));
  t[4] += 0.002;  // 2.5 %: not uniform
  try {
    make_elevation_record(t, v, "jitter.txt", std::vector<long>{3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
    ADD_FAILURE() << "no error";
  } catch (const InputError& ex) {
    const std::string m = ex.what();
    EXPECT_NE(m.find("jitter.txt"), std::string::npos) << m;
    EXPECT_NE(m.find("sample 5 (line 7)"), std::string::npos) << m;
  }
  t[4] = t[3];  // not increasing
  EXPECT_THROW(make_elevation_record(t, v, "flat"), InputError);
}

}  // namespace
}  // namespace fowt::hydro
