#pragma once
/// \file Deterministic time modulations of a steady wind: step, linear ramp, the IEC 61400-1 ed.3
/// extreme operating gust (EOG, 6.3.2.2) and extreme direction change (EDC, 6.3.2.4).
///
/// A gust is a pure function of time; SteadyWind (aero/steady_wind.hpp) applies it to its
/// profile: V(z, t) = (U_ref + dU_ref(t)) s(z) + dU_uni(t), direction beta + dtheta(t).
///  - step / ramp change the reference speed (the sheared profile is scaled, as a change of
///    InflowWind's HWindSpeed would);
///  - EOG adds a speed change uniform over the height, as IEC 61400-1 ed.3 6.3.2.2 writes it:
///    V(z, t) = V(z) - 0.37 V_gust sin(3 pi t/T) (1 - cos(2 pi t/T)), 0 <= t <= T;
///  - EDC turns the mean direction by theta(t) = 0.5 theta_e (1 - cos(pi t/T)) (6.3.2.4).
/// Before the start and (step, ramp, EDC: the final value) after the end the modulation is constant.
#include "core/types.hpp"

namespace fowt::aero {

enum class GustKind { none, step, ramp, eog, edc };

/// What a gust does at one instant (all zero outside its active window).
struct GustState {
  double reference_speed_change_ms = 0.0;  ///< dU_ref [m/s]: added to the reference speed (profile scaled)
  double uniform_speed_change_ms = 0.0;    ///< dU_uni [m/s]: added at every height above the surface
  double direction_change_rad = 0.0;       ///< dtheta [rad]: counter-clockwise about +z (docs/conventions.md)
  bool operator==(const GustState&) const = default;
};

struct WindGust {
  GustKind kind = GustKind::none;
  double start_time_s = 0.0;  ///< t0 [s]: the gust's time origin (step time, ramp/EOG/EDC start)
  /// [s]: ramp length (> 0); EOG period T (IEC: 10.5 s); EDC duration T (IEC: 6 s). Unused by step.
  double duration_s = 0.0;
  /// step / ramp: final change of the reference speed [m/s] (may be negative);
  /// EOG: the gust magnitude V_gust [m/s] (>= 0), e.g. from iec_eog_magnitude().
  double speed_change_ms = 0.0;
  /// EDC: theta_e [rad], signed (positive: counter-clockwise), |theta_e| <= pi.
  double direction_change_rad = 0.0;

  /// The modulation at time t_s [s]. No allocation; O(1).
  GustState at(double t_s) const;
  /// Throws InputError (naming `where`) unless the parameters fit the kind (durations > 0, finite
  /// values, V_gust >= 0, |theta_e| <= pi).
  void validate(const char* where = "wind.gust") const;
  bool operator==(const WindGust&) const = default;
};

/// IEC 61400-1 ed.3 normal-turbulence and extreme-wind parameters of a turbine class.
struct IecClass {
  double v_ref_ms = 50.0;  ///< reference wind speed V_ref [m/s]: class I 50, II 42.5, III 37.5 (table 1)
  double i_ref = 0.16;     ///< expected turbulence intensity at 15 m/s: A 0.16, B 0.14, C 0.12 (table 1)
  bool operator==(const IecClass&) const = default;
};

/// Longitudinal turbulence scale parameter Lambda_1 [m] = 0.7 z_hub for z_hub <= 60 m, else 42 m
/// (IEC 61400-1 ed.3 6.3.1).
double iec_turbulence_scale(double hub_height_m);
/// sigma_1 [m/s] of the normal turbulence model, I_ref (0.75 V_hub + b), b = 5.6 m/s (6.3.1.3).
double iec_ntm_sigma1(double v_hub_ms, double i_ref);
/// EOG magnitude V_gust [m/s] = min(1.35 (V_e1 - V_hub), 3.3 sigma_1 / (1 + 0.1 D / Lambda_1))
/// with V_e1 = 0.8 * 1.4 V_ref (6.3.2.1; 6.3.2.2). Clipped at 0 (V_hub > V_e1).
double iec_eog_magnitude(double v_hub_ms, double hub_height_m, double rotor_diameter_m, const IecClass& c);
/// EDC magnitude theta_e [rad] = 4 arctan(sigma_1 / (V_hub (1 + 0.1 D / Lambda_1))), limited to pi
/// (6.3.2.4); positive. Requires V_hub > 0.
double iec_edc_magnitude(double v_hub_ms, double hub_height_m, double rotor_diameter_m, const IecClass& c);
/// The EOG time shape g(tau) = sin(3 pi tau)(1 - cos(2 pi tau)) for tau = t/T in [0, 1], else 0;
/// the wind is V(z) - 0.37 V_gust g. Extremes: g = -2 at tau = 1/2 (speed maximum, + 0.74 V_gust);
/// g = 0.72449 at tau = 0.23406 and 0.76594 (the two dips, - 0.26806 V_gust).
double iec_eog_shape(double tau);

}  // namespace fowt::aero
