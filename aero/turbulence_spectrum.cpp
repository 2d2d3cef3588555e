/// \file IEC 61400-1 ed. 3 Kaimal spectra and turbulence standard deviations.
#include "aero/turbulence_spectrum.hpp"

#include <cmath>

namespace fowt::aero {

double iec_etm_sigma1(double v_hub_ms, const IecClass& c, double c_ms) {
  const double v_ave = 0.2 * c.v_ref_ms;  // 6.3.1.1: V_ave = 0.2 V_ref
  return c_ms * c.i_ref * (0.072 * (v_ave / c_ms + 3.0) * (v_hub_ms / c_ms - 4.0) + 10.0);
}

double iec_sigma1(IecTurbulenceModel model, double v_hub_ms, const IecClass& c) {
  switch (model) {
    case IecTurbulenceModel::ntm: return iec_ntm_sigma1(v_hub_ms, c.i_ref);
    case IecTurbulenceModel::etm: return iec_etm_sigma1(v_hub_ms, c);
    case IecTurbulenceModel::ewm1:
    case IecTurbulenceModel::ewm50: return 0.11 * v_hub_ms;
  }
  return 0.0;
}

double iec_extreme_speed(IecTurbulenceModel model, const IecClass& c) {
  const double v_e50 = 1.4 * c.v_ref_ms;
  return model == IecTurbulenceModel::ewm1 ? 0.8 * v_e50 : v_e50;
}

IecKaimalScales iec_kaimal_scales(double sigma_u_ms, double hub_height_m) {
  const double lambda1 = iec_turbulence_scale(hub_height_m);
  IecKaimalScales s;
  s.sigma_ms[0] = sigma_u_ms;
  s.sigma_ms[1] = 0.8 * sigma_u_ms;
  s.sigma_ms[2] = 0.5 * sigma_u_ms;
  s.length_m[0] = 8.1 * lambda1;
  s.length_m[1] = 2.7 * lambda1;
  s.length_m[2] = 0.66 * lambda1;
  s.coherence_scale_m = 8.1 * lambda1;
  return s;
}

double iec_kaimal_psd(double f_hz, double sigma_ms, double length_m, double v_hub_ms) {
  const double tl = length_m / v_hub_ms;  // L / V [s]
  return sigma_ms * sigma_ms * 4.0 * tl / std::pow(1.0 + 6.0 * f_hz * tl, 5.0 / 3.0);
}

double iec_kaimal_band_variance(double f_a_hz, double f_b_hz, double sigma_ms, double length_m, double v_hub_ms) {
  const double tl = length_m / v_hub_ms;
  auto tail = [&](double f) { return std::isinf(f) ? 0.0 : std::pow(1.0 + 6.0 * f * tl, -2.0 / 3.0); };
  return sigma_ms * sigma_ms * (tail(f_a_hz) - tail(f_b_hz));
}

}  // namespace fowt::aero
