#pragma once
// Published steady-state curve of the DTU 10 MW RWT: Bak, Zahle, Bitsche, Kim, Yde, Henriksen,
// Natarajan & Hansen (2013), "Description of the DTU 10 MW Reference Wind Turbine", DTU Wind Energy
// Report-I-0092, Table 3.5 (HAWCStab2, steady, rho = 1.225 kg/m^3), as tabulated by DTU Wind Energy in
// PyWake: repository DTUWindEnergy/PyWake, py_wake/examples/data/dtu10mw/_dtu10mw.py (commit
// 6b706be0738369678ef5167af949dd7c9e74bddd), arrays `power_curve` [m/s, kW] and `ct_curve` [m/s, -],
// whose docstring cites "Table 3.5" of the report. The report itself was not in the stored material;
// the values are the PyWake transcription.
//
// What the numbers mean: `aero_power_kW` is the AERODYNAMIC (rotor) power — above rated it is
// 10.64 MW = 10 MW / 0.94 (PyWake multiplies it by 0.94, "6% loss", to get the electrical power).
// `ct` is the thrust coefficient on the rotor disc of diameter 178.3 m (PyWake `diameter=178.3`);
// the thrust in kN is derived here as ct * 0.5 rho pi (178.3/2)^2 V^2, with rho = 1.225.
#include <cmath>

namespace fowt::test {

struct Dtu10mwSteadyPoint {
  double wind_ms;
  double aero_power_kW;  ///< Bak et al. 2013 Table 3.5 via PyWake `power_curve` (before the 0.94 factor)
  double ct;             ///< Bak et al. 2013 Table 3.5 via PyWake `ct_curve`
};

/// Every point of the PyWake table, 4..25 m/s.
inline constexpr Dtu10mwSteadyPoint kDtu10mwTable35[] = {
    {4, 280.2, 0.923},    {5, 799.1, 0.919},    {6, 1532.7, 0.904},   {7, 2506.1, 0.858},
    {8, 3730.7, 0.814},   {9, 5311.8, 0.814},   {10, 7286.5, 0.814},  {11, 9698.3, 0.814},
    {12, 10639.1, 0.577}, {13, 10648.5, 0.419}, {14, 10639.3, 0.323}, {15, 10683.7, 0.259},
    {16, 10642.0, 0.211}, {17, 10640.0, 0.175}, {18, 10639.9, 0.148}, {19, 10652.8, 0.126},
    {20, 10646.2, 0.109}, {21, 10644.0, 0.095}, {22, 10641.2, 0.084}, {23, 10639.5, 0.074},
    {24, 10643.6, 0.066}, {25, 10635.7, 0.059},
};

inline constexpr double kDtu10mwRefDiameter_m = 178.3;  ///< PyWake `diameter`, Bak et al. 2013
inline constexpr double kDtu10mwRefAirDensity = 1.225;  ///< Bak et al. 2013 (HAWCStab2 runs)

/// Thrust [kN] from the published ct.
inline double dtu10mw_thrust_kN(const Dtu10mwSteadyPoint& p) {
  const double r = 0.5 * kDtu10mwRefDiameter_m;
  return p.ct * 0.5 * kDtu10mwRefAirDensity * 3.14159265358979323846 * r * r * p.wind_ms * p.wind_ms / 1000.0;
}

/// The table's point at `wind_ms` (integer speeds 4..25).
inline const Dtu10mwSteadyPoint& dtu10mw_table35(double wind_ms) {
  return kDtu10mwTable35[static_cast<int>(std::lround(wind_ms)) - 4];
}

/// Bak et al. 2013 Table 3.5, pitch [deg] and rotor speed [rpm] at 4..7 m/s, where the turbine runs at
/// its 6 rpm minimum speed and pitches for the most power there. [UNVERIFIED]: the report is not in the
/// stored material and PyWake tabulates power and Ct only; these are the report's values as quoted in
/// issue #9 and turbines/dtu10mw/README.md. The minimum speed itself is verified: 0.6283 rad/s in the
/// DTU WE controller input of [NAU] (data/dtu10mw/README.md).
struct Dtu10mwMinSpeedPoint {
  double wind_ms, pitch_deg, rpm;
};
inline constexpr Dtu10mwMinSpeedPoint kDtu10mwTable35MinSpeed[] = {
    {4, 2.751, 6.0}, {5, 1.966, 6.0}, {6, 0.896, 6.0}, {7, 0.0, 6.0}};

/// The DTU Wind Energy controller's minimum-pitch table for the DTU 10 MW: `wpdata.100` of the LIFES50+
/// FAST model [NAU], data/dtu10mw/platform/nautilus10/DTU10MWRWT_NAUTILUS_GoM_FAST_v1.00/
/// 3_operational1/Control/wpdata.100 (wind speed [m/s], pitch [deg]; the controller input's
/// "theta_min = 100" selects it). The `dtu10mw_land` preset's min_pitch_schedule.
struct Dtu10mwWpdataPoint {
  double wind_ms, pitch_deg;
};
inline constexpr Dtu10mwWpdataPoint kDtu10mwWpdata100[] = {{0.0, 2.680706}, {4.0, 2.680706}, {5.0, 1.896366},
                                                           {6.0, 0.862669}, {7.0, 0.000078}, {8.0, 0.000048},
                                                           {50.0, 0.000048}};

/// Rotor performance of the OpenFAST model [B8] (turbines/dtu10mw/Cp_Ct_Cq_10MW.txt, ROSCO/CCBlade,
/// rigid rotor): Cp,max 0.473 at TSR 8.0, pitch 0 (data/dtu10mw/README.md, Key facts).
inline constexpr double kDtu10mwRoscoCpMax = 0.473;
inline constexpr double kDtu10mwRoscoCpMaxTsr = 8.0;

}  // namespace fowt::test
