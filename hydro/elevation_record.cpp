/// \file A wave-elevation record, its DFT (direct or Bluestein) and its Airy components.
#include "hydro/elevation_record.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>

#include <unsupported/Eigen/FFT>

#include "core/error.hpp"
#include "core/types.hpp"
#include "hydro/dispersion.hpp"

namespace fowt::hydro {

namespace {

using cd = std::complex<double>;

bool smooth(std::size_t n) {
  for (std::size_t p : {2u, 3u, 5u, 7u})
    while (n % p == 0) n /= p;
  return n == 1;
}

/// Forward DFT of complex `a` (any length) by Eigen's FFT.
std::vector<cd> fft_forward(const std::vector<cd>& a) {
  Eigen::FFT<double> fft;
  std::vector<cd> out;
  fft.fwd(out, a);
  return out;
}

std::vector<cd> fft_inverse_unscaled(const std::vector<cd>& a) {
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);
  std::vector<cd> out;
  fft.inv(out, a);
  return out;
}

/// Bluestein: with w_n = e^{-i pi n^2 / N}, X_j = w_j sum_n (x_n w_n) conj(w_{j-n}), a linear
/// convolution done as a circular one of length M >= 2N - 1 (a power of two). n^2 mod 2N in
/// integers keeps the chirp's angle exact however large n is.
std::vector<cd> bluestein(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < 2 * n - 1) m *= 2;
  std::vector<cd> w(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t q = (static_cast<std::uint64_t>(k) * k) % (2 * static_cast<std::uint64_t>(n));
    w[k] = std::polar(1.0, -kPi * static_cast<double>(q) / static_cast<double>(n));
  }
  std::vector<cd> a(m, cd(0.0, 0.0)), b(m, cd(0.0, 0.0));
  for (std::size_t k = 0; k < n; ++k) a[k] = x[k] * w[k];
  b[0] = std::conj(w[0]);
  for (std::size_t k = 1; k < n; ++k) b[k] = b[m - k] = std::conj(w[k]);
  const std::vector<cd> fa = fft_forward(a), fb = fft_forward(b);
  std::vector<cd> prod(m);
  for (std::size_t k = 0; k < m; ++k) prod[k] = fa[k] * fb[k];
  const std::vector<cd> conv = fft_inverse_unscaled(prod);
  std::vector<cd> out(n / 2 + 1);
  for (std::size_t j = 0; j <= n / 2; ++j) out[j] = w[j] * conv[j] / static_cast<double>(m);
  return out;
}

[[noreturn]] void bad(const std::string& source, const std::string& what) { throw InputError(source + ": " + what); }

}  // namespace

double ElevationRecord::mean_m() const {
  return spectrum.empty() || elevation_m.empty() ? 0.0 : spectrum[0].real() / static_cast<double>(size());
}

std::vector<std::complex<double>> real_dft_half(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n == 0) return {};
  if (!smooth(n)) return bluestein(x);
  std::vector<cd> a(x.begin(), x.end());
  std::vector<cd> full = fft_forward(a);
  full.resize(n / 2 + 1);
  return full;
}

std::shared_ptr<const ElevationRecord> make_elevation_record(std::vector<double> samples, double dt_s,
                                                             std::string source) {
  if (samples.size() < 8)
    bad(source, std::to_string(samples.size()) + " samples, expected at least 8 for a wave-elevation record");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    bad(source, "sample interval " + std::to_string(dt_s) + " s, expected a finite value > 0");
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (!std::isfinite(samples[k])) bad(source, "sample " + std::to_string(k + 1) + " of the elevation is not finite");
  auto r = std::make_shared<ElevationRecord>();
  r->source = std::move(source);
  r->dt_s = dt_s;
  r->spectrum = real_dft_half(samples);
  r->elevation_m = std::move(samples);
  return r;
}

std::shared_ptr<const ElevationRecord> make_elevation_record(const std::vector<double>& t_s,
                                                             std::vector<double> samples, std::string source,
                                                             const std::vector<long>& lines) {
  const std::size_t n = t_s.size();
  const auto sample = [&](std::size_t k) {
    std::string s = "sample " + std::to_string(k + 1);
    if (k < lines.size() && lines[k] > 0) s += " (line " + std::to_string(lines[k]) + ")";
    return s;
  };
  if (n != samples.size()) bad(source, "as many times as elevations expected");
  if (n < 8) bad(source, std::to_string(n) + " samples, expected at least 8 for a wave-elevation record");
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(t_s[k])) bad(source, "time of " + sample(k) + " is not finite");
    if (k > 0 && !(t_s[k] > t_s[k - 1])) {
      std::ostringstream os;
      os << "time of " << sample(k) << ", " << t_s[k] << " s, does not exceed the one before (" << t_s[k - 1]
         << " s); the times must increase";
      bad(source, os.str());
    }
  }
  // Uniform within the round-off of printed times: the DFT needs equal steps, and interpolating
  // onto a grid would filter the record, so that the sea no longer reproduces what was measured.
  const double dt = (t_s[n - 1] - t_s[0]) / static_cast<double>(n - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const double expect = t_s[0] + static_cast<double>(k) * dt;
    if (std::abs(t_s[k] - expect) > 0.01 * dt) {
      std::ostringstream os;
      os << "time of " << sample(k) << " is " << t_s[k] << " s, expected " << expect << " s: the samples are not "
         << "equally spaced (mean step " << dt << " s; each time must lie within 1 % of a step of its place on the "
         << "uniform grid); resample the record to a uniform step first";
      bad(source, os.str());
    }
  }
  return make_elevation_record(std::move(samples), dt, std::move(source));
}

std::vector<WaveComponent> elevation_components(const ElevationRecord& r, const ElevationPlacement& p,
                                                const SeaEnvironment& env) {
  const std::size_t n = r.size();
  const double h = env.column_m(), g = env.gravity_ms2;
  const double period = r.length_s();
  const double dw = 2.0 * kPi / period;
  const double cb = std::cos(p.direction_rad), sb = std::sin(p.direction_rad);
  const double w_hi = p.omega_max_rads > 0.0 ? p.omega_max_rads : 1e300;
  std::vector<WaveComponent> out;
  for (std::size_t j = 1; j <= n / 2 && j < r.spectrum.size(); ++j) {
    const double w = static_cast<double>(j) * dw;
    if (w < p.omega_min_rads * (1.0 - 1e-12) || w > w_hi * (1.0 + 1e-12)) continue;
    const bool nyquist = 2 * j == n;
    const double a = (nyquist ? 1.0 : 2.0) * std::abs(r.spectrum[j]) / static_cast<double>(n);
    if (!(a > 0.0)) continue;
    WaveComponent c;
    c.amplitude_m = a;
    c.omega_rads = w;
    c.wavenumber_radm = wavenumber(w, h, g);
    c.direction_rad = p.direction_rad;
    // omega_j time_offset = 2 pi j time_offset / T, reduced to one turn before it is scaled.
    const double turns = std::fmod(static_cast<double>(j) * (p.time_offset_s / period), 1.0);
    c.phase_rad = std::arg(r.spectrum[j]) + 2.0 * kPi * turns +
                  c.wavenumber_radm * (p.reference_x_m * cb + p.reference_y_m * sb);
    out.push_back(c);
  }
  return out;
}

}  // namespace fowt::hydro
