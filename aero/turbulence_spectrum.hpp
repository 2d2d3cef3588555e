#pragma once
/// \file IEC 61400-1 ed. 3 turbulence: the Kaimal spectra of u, v, w (annex B, TurbSim's "IECKAI"
/// model) and the standard deviation sigma_1 of the turbulence models (6.3.1.3 NTM, 6.3.2.3 ETM,
/// 6.3.2.1 turbulent EWM). The spectra and scales are the same at every height (IEC's model).
#include "aero/wind_gust.hpp"

namespace fowt::aero {

/// IEC 61400-1 ed. 3 turbulence models of sigma_1.
enum class IecTurbulenceModel {
  ntm,    ///< normal: sigma_1 = I_ref (0.75 V_hub + 5.6 m/s) (eq. 11)
  etm,    ///< extreme: sigma_1 = c I_ref (0.072 (V_ave/c + 3)(V_hub/c - 4) + 10), c = 2 m/s (eq. 19)
  ewm1,   ///< turbulent extreme wind, 1-year: sigma_1 = 0.11 V_hub (6.3.2.1)
  ewm50,  ///< turbulent extreme wind, 50-year: sigma_1 = 0.11 V_hub (6.3.2.1)
};

/// sigma_1 [m/s] of the extreme turbulence model (eq. 19) with V_ave = 0.2 V_ref (6.3.1.1), c [m/s].
double iec_etm_sigma1(double v_hub_ms, const IecClass& c, double c_ms = 2.0);
/// sigma_1 [m/s] of `model` for the class `c` at the hub speed V_hub.
double iec_sigma1(IecTurbulenceModel model, double v_hub_ms, const IecClass& c);
/// The extreme wind speeds at hub height of a class (6.3.2.1): V_e50 = 1.4 V_ref, V_e1 = 0.8 V_e50.
double iec_extreme_speed(IecTurbulenceModel model, const IecClass& c);

/// The three components' standard deviations and integral scales of IEC's Kaimal model (table B.1):
/// sigma_v = 0.8 sigma_u, sigma_w = 0.5 sigma_u; L_u = 8.1, L_v = 2.7, L_w = 0.66 Lambda_1; the u
/// coherence scale L_c = 8.1 Lambda_1 (B.3). Lambda_1 = 0.7 z_hub below 60 m, else 42 m.
struct IecKaimalScales {
  double sigma_ms[3] = {0.0, 0.0, 0.0};  ///< u, v, w
  double length_m[3] = {0.0, 0.0, 0.0};  ///< L_u, L_v, L_w
  double coherence_scale_m = 0.0;        ///< L_c
};
IecKaimalScales iec_kaimal_scales(double sigma_u_ms, double hub_height_m);

/// One-sided Kaimal spectrum [m^2/s^2/Hz] (IEC 61400-1 ed. 3 eq. B.12):
/// f S(f) / sigma^2 = 4 f L / V_hub / (1 + 6 f L / V_hub)^(5/3); its integral over (0, inf) is sigma^2.
double iec_kaimal_psd(double f_hz, double sigma_ms, double length_m, double v_hub_ms);
/// Its integral from f_a to f_b [m^2/s^2], closed form:
/// sigma^2 ((1 + 6 f_a L/V)^(-2/3) - (1 + 6 f_b L/V)^(-2/3)).
double iec_kaimal_band_variance(double f_a_hz, double f_b_hz, double sigma_ms, double length_m, double v_hub_ms);

}  // namespace fowt::aero
