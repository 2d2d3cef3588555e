#pragma once
/// \file A measured (or externally generated) wave-elevation record at one point, and its discrete
/// Fourier transform: the sea of a `elevation_series` wave system (HydroDyn WaveMod 5).
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "hydro/sea_environment.hpp"
#include "hydro/wave_component.hpp"

namespace fowt::hydro {

/// N samples eta_k = eta(k dt), k = 0..N-1, read once and shared (immutable) by every run of a case.
/// `spectrum` is the unscaled forward DFT X_j = sum_k eta_k e^{-2 pi i j k / N}, j = 0..floor(N/2).
struct ElevationRecord {
  std::string source;               ///< where it came from (file name), for messages
  double dt_s = 0.0;                ///< sample interval [s]
  std::vector<double> elevation_m;  ///< the samples [m]
  std::vector<std::complex<double>> spectrum;

  std::size_t size() const { return elevation_m.size(); }
  /// N dt: the period with which the record's sea repeats [s].
  double length_s() const { return static_cast<double>(size()) * dt_s; }
  /// Mean of the samples (X_0 / N) [m]: not a wave; dropped from the components.
  double mean_m() const;
  bool operator==(const ElevationRecord&) const = default;
};

/// The record of `samples` at step `dt_s` with its DFT. Throws InputError naming `source` for fewer
/// than 8 samples, a non-finite sample or a step that is not > 0.
std::shared_ptr<const ElevationRecord> make_elevation_record(std::vector<double> samples, double dt_s,
                                                             std::string source);

/// The record of samples at times `t_s` (strictly increasing; uniform: every time within 1 % of dt
/// of t_0 + k dt, dt = (t_last - t_0) / (N - 1), the round-off of printed times). Throws InputError
/// naming `source` and the first offending sample (index, its `lines` entry when given, and time)
/// otherwise.
std::shared_ptr<const ElevationRecord> make_elevation_record(const std::vector<double>& t_s,
                                                             std::vector<double> samples, std::string source,
                                                             const std::vector<long>& lines = {});

/// Unscaled forward DFT of real samples, X_j for j = 0..floor(N/2): Eigen's FFT where N has only
/// the factors 2, 3, 5, 7, else Bluestein's chirp-z transform on a power-of-two FFT (any N at
/// O(N log N), so a record whose length is a large prime is as cheap as any).
std::vector<std::complex<double>> real_dft_half(const std::vector<double>& x);

/// How the components of a record are placed: travel direction, the point the record was taken
/// at, the band kept, and the record time at simulation time 0.
struct ElevationPlacement {
  double direction_rad = 0.0;
  double reference_x_m = 0.0, reference_y_m = 0.0;
  double omega_min_rads = 0.0;  ///< components below are dropped
  double omega_max_rads = 0.0;  ///< components above are dropped (0: none)
  double time_offset_s = 0.0;   ///< simulation time t is record time t + time_offset (from sample 0)
  bool operator==(const ElevationPlacement&) const = default;
};

/// Components of the record: for j = 1..floor(N/2), omega_j = 2 pi j / (N dt) with
///   a_j = 2 |X_j| / N (the Nyquist term j = N/2 of an even N: |X_j| / N, X_j real),
///   phase_j = arg X_j + omega_j time_offset + k_j (x_ref cos(beta) + y_ref sin(beta)),
/// k_j from the finite-depth dispersion of `env`; the mean (j = 0) is dropped, as are components of
/// zero amplitude and those outside [omega_min, omega_max]. Without cut-offs their sum at the
/// reference point equals eta_k - mean at t = k dt - time_offset exactly (to rounding), and
/// repeats with period N dt.
std::vector<WaveComponent> elevation_components(const ElevationRecord& r, const ElevationPlacement& p,
                                                const SeaEnvironment& env);

}  // namespace fowt::hydro
