#pragma once
/// \file A sea state description and its discretisation into wave components.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hydro/elevation_record.hpp"
#include "hydro/sea_environment.hpp"
#include "hydro/wave_component.hpp"

namespace fowt::hydro {

/// elevation_series: a measured wave-elevation record at a reference point, long-crested along its
/// direction (hydro/elevation_record.hpp; HydroDyn WaveMod 5).
enum class WaveKind { still, regular, jonswap, pierson_moskowitz, ittc, white_noise, elevation_series };

/// Directional spreading function D(dtheta) of a spectral system, dtheta = theta - theta0 the
/// offset from the system's mean direction; the directional spectrum is S(omega) D(dtheta), with
/// the integral of D over its support = 1 (so the spread sea has the unidirectional one's m0).
enum class SpreadingKind {
  none,   ///< unidirectional (all energy at theta0)
  cos2s,  ///< Longuet-Higgins et al. (1963): D = G(s) cos^{2s}(dtheta/2), |dtheta| <= pi,
          ///< G(s) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)); HydroDyn WaveDirMod = 1
  cosn,   ///< DNV-RP-C205 3.5.8.4: D = Gamma(1+n/2) / (sqrt(pi) Gamma(1/2+n/2)) cos^n(dtheta),
          ///< |dtheta| <= pi/2
};

/// How one spectral system is spread over directions and discretised into N direction bins.
/// The bins split [-half_range, +half_range] about theta0 into N equal angles; each bin's weight
/// is the integral of D over it, the weights normalised to sum to 1 (so a truncated range still
/// carries all of m0). Each (frequency, bin) pair becomes one component at the bin centre.
struct DirectionalSpreading {
  SpreadingKind kind = SpreadingKind::none;
  double exponent = 0.0;        ///< cos2s: s (> 0, HydroDyn WaveDirSpread); cosn: n (> 0)
  int n_directions = 1;         ///< number of direction bins N >= 1 (HydroDyn WaveNDir)
  double half_range_rad = 0.0;  ///< bins cover theta0 +- half_range (HydroDyn WaveDirRange / 2);
                                ///< 0 = the whole support (pi for cos2s, pi/2 for cosn)
  bool operator==(const DirectionalSpreading&) const = default;
};

/// One direction bin of a spreading: offset of its centre from theta0 [rad] and its weight
/// (fraction of the system's energy, sum over bins = 1).
struct DirectionBin {
  double offset_rad = 0.0;
  double weight = 1.0;
  bool operator==(const DirectionBin&) const = default;
};

/// D(dtheta) [1/rad] of `s` (normalised over its support; zero outside it); none: 0.
double spreading_density(const DirectionalSpreading& s, double dtheta_rad);

/// The direction bins of `s` (none: one bin, offset 0, weight 1). Throws InputError for an
/// exponent that is not > 0, N < 1, or a half range outside (0, support].
std::vector<DirectionBin> direction_bins(const DirectionalSpreading& s);

/// One wave system (a wind sea, a swell, a regular wave ...). All SI except where named.
struct WaveSystem {
  WaveKind kind = WaveKind::still;
  double height_m = 0.0;       ///< regular: wave height H = 2a; spectra: Hs (ITTC: H_1/3) [m]
  double period_s = 0.0;       ///< regular: period; JONSWAP/PM: Tp; ITTC: T1 [s]
  double gamma = 0.0;          ///< JONSWAP peak shape; 0 = default from Hs, Tp
  double omega_min_rads = 0.0; ///< spectral band (white noise: the band; others: cut-offs) [rad/s]
  double omega_max_rads = 0.0;
  double direction_rad = 0.0;  ///< travel direction (docs/conventions.md)
  double phase_rad = 0.0;      ///< regular waves only
  DirectionalSpreading spreading;  ///< spectral systems only; none = unidirectional at direction_rad
  /// elevation_series only: the record (omega_min/max_rads its cut-offs, 0 = none), the point it
  /// was taken at, and the record time at simulation time 0 (from its first sample) [s].
  std::shared_ptr<const ElevationRecord> record = nullptr;
  double reference_x_m = 0.0, reference_y_m = 0.0;
  double time_offset_s = 0.0;
  /// The same values (a record read twice is equal: its samples are compared, not its address).
  bool operator==(const WaveSystem& o) const {
    const bool same_record = record == o.record || (record && o.record && *record == *o.record);
    return kind == o.kind && height_m == o.height_m && period_s == o.period_s && gamma == o.gamma &&
           omega_min_rads == o.omega_min_rads && omega_max_rads == o.omega_max_rads && direction_rad == o.direction_rad &&
           phase_rad == o.phase_rad && spreading == o.spreading && same_record && reference_x_m == o.reference_x_m &&
           reference_y_m == o.reference_y_m && time_offset_s == o.time_offset_s;
  }
};

/// How spectra are discretised.
struct Discretisation {
  double repeat_period_s = 3600.0;  ///< frequency step d_omega = 2 pi / repeat_period_s
  std::uint64_t seed = 1;           ///< random phases (uniform) from this seed
  bool operator==(const Discretisation&) const = default;
};

/// Components of all systems: spectra on an equally spaced grid omega_n = n d_omega inside
/// [omega_min, omega_max] with amplitude sqrt(2 S d_omega) and random phase from `seed`
/// (std::mt19937_64, same seed -> same sea). White noise: flat S over its band with the given Hs.
/// A spread system gives, per grid frequency, one component per direction bin b (see
/// DirectionalSpreading) with amplitude sqrt(2 S d_omega w_b), direction theta0 + offset_b and
/// its own phase, drawn frequency by frequency, bin by bin (n_freq x N components; N = 1 gives
/// the unidirectional components bit for bit).
/// An elevation_series system gives elevation_components() of its record (its own frequency grid
/// 2 pi j / (N dt), no phases drawn: the stream of the other systems is unchanged).
/// One-sided spectral density S(omega) [m^2 s/rad] of a spectral system, continuous (the function
/// `discretise` samples): JONSWAP (gamma 0 = default from Hs, Tp), Pierson-Moskowitz, ITTC, and
/// white noise Hs^2/16 / (omega_max - omega_min) inside its band; zero outside the band
/// [omega_min, omega_max] (omega_max 0 = 4 omega_p, as `discretise`); zero for regular waves, still water and an
/// elevation record (no spectrum: the linear analyses see no sea from it).
double spectral_density(const WaveSystem& s, double omega_rads);

std::vector<WaveComponent> discretise(const std::vector<WaveSystem>& systems, const SeaEnvironment& env,
                                      const Discretisation& d);

}  // namespace fowt::hydro
