/// \file Discretisation of wave systems (regular waves, spectra, white noise) into Airy components.
#include "hydro/sea_state.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"
#include "hydro/dispersion.hpp"
#include "hydro/spectrum_peak.hpp"
#include "hydro/wave_spectrum.hpp"

namespace fowt::hydro {

namespace {

std::string sys_name(std::size_t i) { return "wave system " + std::to_string(i + 1); }

[[noreturn]] void bad(std::size_t i, const std::string& what) { throw InputError(sys_name(i) + ": " + what); }

/// Uniform phase in [0, 2 pi) from the 53 high bits of one mt19937_64 draw. Written out (not
/// std::uniform_real_distribution, whose algorithm is implementation-defined) so that the same
/// seed gives the same phases with every standard library.
double draw_phase(std::mt19937_64& rng) {
  const std::uint64_t bits = rng() >> 11;
  return static_cast<double>(bits) * 0x1.0p-53 * 2.0 * kPi;
}


/// Support half-width of a spreading function [rad]: pi (cos-2s), pi/2 (cos^n).
double support(SpreadingKind k) { return k == SpreadingKind::cos2s ? kPi : 0.5 * kPi; }

/// Integral of D over [a, b] by composite 8-point Gauss-Legendre (16 panels): exact to rounding
/// for the smooth integrands of integer exponents, ~1e-7 relative near the +-pi/2 edge of a
/// cos^n with n < 1 (where D has an |x|^n kink); the weights are normalised afterwards anyway.
double integrate_density(const DirectionalSpreading& s, double a, double b) {
  static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  constexpr int panels = 16;
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h, r = 0.5 * h;
    for (int q = 0; q < 4; ++q) sum += w[q] * (spreading_density(s, c - r * x[q]) + spreading_density(s, c + r * x[q]));
  }
  return sum * 0.5 * h;
}

}  // namespace

double peak_omega(const WaveSystem& s) {
  if (s.kind == WaveKind::ittc) return std::pow(4.0 / 5.0 * 691.0, 0.25) / s.period_s;
  return 2.0 * kPi / s.period_s;
}

double spreading_density(const DirectionalSpreading& s, double d) {
  const double e = s.exponent;
  switch (s.kind) {
    case SpreadingKind::cos2s: {
      if (std::abs(d) > kPi) return 0.0;
      // G(s) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)), in logs so that large s does not overflow.
      const double log_g = std::lgamma(e + 1.0) - std::lgamma(e + 0.5) - std::log(2.0 * std::sqrt(kPi));
      return std::exp(log_g) * std::pow(std::max(0.0, std::cos(0.5 * d)), 2.0 * e);
    }
    case SpreadingKind::cosn: {
      if (std::abs(d) > 0.5 * kPi) return 0.0;
      const double log_g = std::lgamma(1.0 + 0.5 * e) - std::lgamma(0.5 + 0.5 * e) - 0.5 * std::log(kPi);
      return std::exp(log_g) * std::pow(std::max(0.0, std::cos(d)), e);
    }
    default: return 0.0;
  }
}

std::vector<DirectionBin> direction_bins(const DirectionalSpreading& s) {
  if (s.kind == SpreadingKind::none) return {DirectionBin{}};
  const std::string name = s.kind == SpreadingKind::cos2s ? "cos2s spreading: " : "cosn spreading: ";
  if (!(s.exponent > 0.0) || !std::isfinite(s.exponent)) {
    throw InputError(name + (s.kind == SpreadingKind::cos2s ? "s" : "n") + " = " + std::to_string(s.exponent) +
                     ", expected a finite value > 0");
  }
  if (s.n_directions < 1) {
    throw InputError(name + "n_directions = " + std::to_string(s.n_directions) + ", expected >= 1");
  }
  const double lim = support(s.kind);
  const double half = s.half_range_rad == 0.0 ? lim : s.half_range_rad;
  if (!(half > 0.0) || half > lim * (1.0 + 1e-12)) {
    throw InputError(name + "half range = " + std::to_string(half / kDegToRad) + " deg, expected in (0, " +
                     std::to_string(lim / kDegToRad) + "]");
  }
  const std::size_t n = static_cast<std::size_t>(s.n_directions);
  std::vector<DirectionBin> bins(n);
  const double width = 2.0 * half / static_cast<double>(n);
  double total = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double a = -half + static_cast<double>(j) * width;
    bins[j].offset_rad = n == 1 ? 0.0 : a + 0.5 * width;  // N = 1: exactly theta0
    bins[j].weight = integrate_density(s, a, a + width);
    total += bins[j].weight;
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    throw InputError(name + "the spreading function integrates to " + std::to_string(total) +
                     " over the range (exponent too large for the bins?)");
  }
  for (DirectionBin& b : bins) b.weight /= total;
  if (n == 1) bins[0].weight = 1.0;  // exactly: the unidirectional amplitudes bit for bit
  return bins;
}

double spectral_density(const WaveSystem& s, double w) {
  if (s.kind == WaveKind::still || s.kind == WaveKind::regular || s.kind == WaveKind::elevation_series || !(w > 0.0))
    return 0.0;
  const double w_hi = s.kind != WaveKind::white_noise && s.omega_max_rads == 0.0 ? 4.0 * peak_omega(s) : s.omega_max_rads;
  if (w < s.omega_min_rads || w > w_hi) return 0.0;
  switch (s.kind) {
    case WaveKind::jonswap:
      return jonswap(w, s.height_m, s.period_s, s.gamma == 0.0 ? jonswap_default_gamma(s.height_m, s.period_s) : s.gamma);
    case WaveKind::pierson_moskowitz: return pierson_moskowitz(w, s.height_m, s.period_s);
    case WaveKind::ittc: return ittc_two_parameter(w, s.height_m, s.period_s);
    case WaveKind::white_noise: return s.height_m * s.height_m / 16.0 / (w_hi - s.omega_min_rads);
    default: return 0.0;
  }
}

namespace {

/// The band [w_lo, w_hi] of spectral system i, checked (default upper cut-off 4 w_p).
std::pair<double, double> spectral_band(std::size_t i, const WaveSystem& s) {
  double w_lo = s.omega_min_rads;
  double w_hi = s.omega_max_rads;
  if (!(w_lo >= 0.0) || !std::isfinite(w_lo)) {
    bad(i, "omega_min_rads = " + std::to_string(w_lo) + " rad/s, expected a finite value >= 0");
  }
  if (!(w_hi >= 0.0) || !std::isfinite(w_hi)) {
    bad(i, "omega_max_rads = " + std::to_string(w_hi) + " rad/s, expected a finite value >= 0");
  }
  if (s.kind == WaveKind::white_noise) {
    if (!(w_hi > w_lo)) {
      bad(i, "white noise needs omega_max_rads > omega_min_rads, got [" + std::to_string(w_lo) + ", " +
                 std::to_string(w_hi) + "] rad/s");
    }
  } else {
    if (!(s.period_s > 0.0) || !std::isfinite(s.period_s)) {
      bad(i, "period_s = " + std::to_string(s.period_s) + " s, expected a finite value > 0");
    }
    // Default upper cut-off 4 w_p: it leaves out 5/1024 = 0.49 % of m0 of a Pierson-Moskowitz sea
    // (closed form of the tail, Hs^2/16 (1 - exp(-5/4 (1/4)^4))), less of a peaked JONSWAP.
    if (w_hi == 0.0) w_hi = 4.0 * peak_omega(s);
    if (!(w_hi > w_lo)) {
      bad(i, "omega_max_rads = " + std::to_string(w_hi) + " rad/s must exceed omega_min_rads = " +
                 std::to_string(w_lo) + " rad/s");
    }
  }
  return {w_lo, w_hi};
}

/// A spectral system's components on the grid n dw within its band, each direction bin's share of
/// it; one phase per (frequency, direction) drawn from `rng` in this order.
void add_spectral_components(std::size_t i, const WaveSystem& s, double w_lo, double w_hi,
                             const std::vector<DirectionBin>& dirs, double dw, double h, double g, std::mt19937_64& rng,
                             std::vector<WaveComponent>& out) {
  const bool spread = s.spreading.kind != SpreadingKind::none;
  const long n_lo = std::max(1L, static_cast<long>(std::ceil(w_lo / dw - 1e-9)));
  const long n_hi = static_cast<long>(std::floor(w_hi / dw + 1e-9));
  if (n_hi < n_lo) {
    bad(i, "no frequency of the grid n * " + std::to_string(dw) + " rad/s lies in the band [" +
               std::to_string(w_lo) + ", " + std::to_string(w_hi) + "] rad/s; increase repeat_period_s");
  }
  double gamma = s.gamma;
  if (s.kind == WaveKind::jonswap && gamma == 0.0) gamma = jonswap_default_gamma(s.height_m, s.period_s);
  // White noise: S constant with sum over the discrete components a^2/2 = Hs^2/16 exactly.
  const double s_white = s.height_m * s.height_m / 16.0 / (static_cast<double>(n_hi - n_lo + 1) * dw);

  for (long n = n_lo; n <= n_hi; ++n) {
    const double w = static_cast<double>(n) * dw;
    double sw = 0.0;
    switch (s.kind) {
      case WaveKind::jonswap: sw = jonswap(w, s.height_m, s.period_s, gamma); break;
      case WaveKind::pierson_moskowitz: sw = pierson_moskowitz(w, s.height_m, s.period_s); break;
      case WaveKind::ittc: sw = ittc_two_parameter(w, s.height_m, s.period_s); break;
      case WaveKind::white_noise: sw = s_white; break;
      default: break;
    }
    WaveComponent c;
    c.omega_rads = w;
    c.wavenumber_radm = wavenumber(w, h, g);
    if (!spread) {
      c.amplitude_m = std::sqrt(2.0 * sw * dw);
      c.phase_rad = draw_phase(rng);  // drawn for every grid frequency, even where S ~ 0
      c.direction_rad = s.direction_rad;
      if (c.amplitude_m > 0.0) out.push_back(c);  // S underflows to 0 far below the peak
      continue;
    }
    for (const DirectionBin& b : dirs) {  // one phase per (frequency, direction), in this order
      c.amplitude_m = std::sqrt(2.0 * sw * dw * b.weight);
      c.phase_rad = draw_phase(rng);
      c.direction_rad = s.direction_rad + b.offset_rad;
      if (c.amplitude_m > 0.0) out.push_back(c);
    }
  }
}

}  // namespace

std::vector<WaveComponent> discretise(const std::vector<WaveSystem>& systems, const SeaEnvironment& env,
                                      const Discretisation& d) {
  const double h = env.column_m();
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw InputError("discretise: water column depth + mean level = " + std::to_string(h) + " m, expected > 0");
  }
  if (!(d.repeat_period_s > 0.0) || !std::isfinite(d.repeat_period_s)) {
    throw InputError("discretise: repeat_period_s = " + std::to_string(d.repeat_period_s) +
                     " s, expected a finite value > 0");
  }
  const double g = env.gravity_ms2;
  const double dw = 2.0 * kPi / d.repeat_period_s;
  std::mt19937_64 rng(d.seed);  // one stream for all systems, drawn in order: appending a system
                                // leaves the phases of the earlier ones unchanged
  std::vector<WaveComponent> out;

  for (std::size_t i = 0; i < systems.size(); ++i) {
    const WaveSystem& s = systems[i];
    if (s.kind == WaveKind::still) continue;
    if (!(s.height_m >= 0.0) || !std::isfinite(s.height_m)) {
      bad(i, "height_m = " + std::to_string(s.height_m) + " m, expected a finite value >= 0");
    }
    if (!std::isfinite(s.direction_rad)) bad(i, "direction is not finite");
    if (s.kind == WaveKind::elevation_series) {
      if (!s.record) bad(i, "an elevation_series system without its record");
      if (s.spreading.kind != SpreadingKind::none) bad(i, "an elevation record is long-crested; spreading does not apply");
      const ElevationPlacement p{s.direction_rad, s.reference_x_m, s.reference_y_m, s.omega_min_rads, s.omega_max_rads,
                                 s.time_offset_s};
      const std::vector<WaveComponent> c = elevation_components(*s.record, p, env);
      out.insert(out.end(), c.begin(), c.end());
      continue;
    }
    if (s.kind == WaveKind::regular && s.spreading.kind != SpreadingKind::none) {
      bad(i, "a regular wave has one direction; spreading applies to spectral systems only");
    }

    if (s.kind == WaveKind::regular) {
      if (!(s.period_s > 0.0) || !std::isfinite(s.period_s)) {
        bad(i, "period_s = " + std::to_string(s.period_s) + " s, expected a finite value > 0");
      }
      if (s.height_m == 0.0) continue;
      WaveComponent c;
      c.amplitude_m = 0.5 * s.height_m;
      c.omega_rads = 2.0 * kPi / s.period_s;
      c.wavenumber_radm = wavenumber(c.omega_rads, h, g);
      c.phase_rad = s.phase_rad;
      c.direction_rad = s.direction_rad;
      out.push_back(c);
      continue;
    }

    // Spectral systems: the band [w_lo, w_hi].
    const auto [w_lo, w_hi] = spectral_band(i, s);
    // Direction bins (none: one bin at theta0 with weight 1, the unidirectional sea).
    std::vector<DirectionBin> dirs;
    try {
      dirs = direction_bins(s.spreading);
    } catch (const InputError& e) {
      bad(i, e.what());
    }
    if (s.height_m == 0.0) continue;

    add_spectral_components(i, s, w_lo, w_hi, dirs, dw, h, g, rng, out);
  }
  return out;
}

}  // namespace fowt::hydro
