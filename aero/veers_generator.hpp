#pragma once
/// \file Full-field turbulent wind of fowtsim's own: the Veers (Sandia) method as TurbSim's
/// "IECKAI" model (IEC 61400-1 ed. 3 Kaimal spectra, IEC exponential coherence of u, v and w
/// uncorrelated between points), on a y-z grid (and optionally TurbSim's tower line) over time.
/// docs/wind.md, "type: turbulent", has the formulas and their sources.
///
/// Method, per frequency f_k = k / T (k = 1 .. N/2 - 1; T = N dt; the mean and the Nyquist term are
/// zero) and component c: the Fourier amplitude at point j is
///   a_j = sqrt(2 S_c(f_k) df) sum_m H_jm exp(i phi_m),   df = 1/T,
/// with H the lower Cholesky factor of the coherence matrix (u: IEC exponential; v, w: identity)
/// and phi uniform random phases; the series is u_j(t_n) = Re sum_k a_j,k exp(2 pi i k n / N) (one
/// inverse real FFT per point). Then E[u_j^2] = sum_k S(f_k) df (the one-sided S integrates to
/// sigma^2) and the cross-spectrum of j, l is sqrt(S_j S_l) C_jl. The field is periodic with T
/// (TurbSim's file ID 8).
///
/// Random phases: std::mt19937_64 seeded with `seed`; each draw x gives u = (x >> 11) 2^-53 in
/// [0, 1), phi = 2 pi u. Order of the draws: component (u, v, w), then frequency (k ascending), then
/// point (grid points row by row from the lowest, each row with y ascending; then the tower points
/// from the top down). The same seed gives bit-identical fields on the same build; TurbSim's own
/// generator (RANLUX) differs, so a TurbSim seed gives a field of the same statistics, not the same
/// samples.
#include <cstdint>
#include <string>

#include "aero/full_field_wind.hpp"

namespace fowt::aero {

enum class MeanProfileKind {
  power_law,  ///< U(z) = U_ref (z / z_ref)^alpha (TurbSim "PL")
  log,        ///< U(z) = U_ref ln(z / z0) / ln(z_ref / z0) (TurbSim "LOG", neutral)
};

struct TurbulenceGridSpec {
  int ny = 0, nz = 0;             ///< grid points across (y) and up (z), each >= 2
  double width_m = 0.0;           ///< (ny - 1) dy [m]
  double height_m = 0.0;          ///< (nz - 1) dz [m]
  double hub_height_m = 0.0;      ///< grid centre height (TurbSim HubHt) [m]; the bottom row must be > 0
  double dt_s = 0.0;              ///< time step [s]
  double duration_s = 0.0;        ///< at least this long: N = duration/dt rounded up to an even 2^a 3^b 5^c
  bool tower_points = false;      ///< TurbSim's tower line (WrADTWR): y = 0, from the grid bottom down by dz while z > 0
};

struct TurbulenceSpec {
  TurbulenceGridSpec grid;
  MeanProfileKind profile = MeanProfileKind::power_law;
  double reference_speed_ms = 0.0;   ///< U_ref > 0 [m/s] at reference_height_m
  double reference_height_m = 0.0;   ///< z_ref > 0 [m]
  double shear_exponent = 0.2;       ///< alpha (power law)
  double roughness_m = 0.03;         ///< z0 (log profile) [m]
  double sigma_u_ms = 0.0;           ///< sigma_1, the u standard deviation (v, w: 0.8, 0.5 of it), >= 0
  double coherence_decrement = 12.0; ///< IEC a
  /// Pairs with a coherence below this are uncorrelated (see CoherenceFactor); 0 < cutoff < 0.1.
  double coherence_cutoff = 1e-4;
  std::uint64_t seed = 0;
  std::string source = "turbulence";  ///< for messages and FullFieldData::source
};

/// The mean speed of the profile at height z [m/s] (0 at and below z = 0).
double mean_speed_at(const TurbulenceSpec& s, double z_m);
/// The FFT length N for the grid's duration and dt (even, factors 2, 3, 5 only, >= 2).
int turbulence_steps(const TurbulenceGridSpec& g);
/// Throws InputError naming spec.source and the parameter unless the spec is usable.
void validate(const TurbulenceSpec& s);
/// The field: U(z) + u' along x', v', w'; mean_speed_ms = U(hub); periodic (ID 8); stored as float.
FullFieldData generate_turbulence(const TurbulenceSpec& s);

}  // namespace fowt::aero
