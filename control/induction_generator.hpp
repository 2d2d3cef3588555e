#pragma once
/// \file A generator on the grid without a variable-speed controller (OpenFAST ServoDyn VSContrl 0):
/// its torque is a law of the generator (high-speed shaft) speed alone, as ServoDyn's two built-in
/// models define it (ServoDyn.f90, SrvD_SetParameters and the generator torque of VSContrl 0).
///
/// GenModel 1, the simple induction generator (SIG_SlPc, SIG_SySp, SIG_RtTq, SIG_PORt): linear in
/// the slip speed up to the pull-out slip, then held at the pull-out torque,
///   Omega_rated = Omega_sync (1 + s_r),   slope k = T_r / (Omega_sync s_r),
///   slip_po = PORt Omega_sync s_r,        T_po = PORt T_r,
///   T(Omega) = k (Omega - Omega_sync)  when |Omega - Omega_sync| <= slip_po,  else sign(slip) T_po;
/// its electrical power T Omega eff when generating (T > 0), T Omega / eff when motoring.
///
/// GenModel 2, the Thevenin-equivalent induction machine (TEC_Freq, TEC_NPol, TEC_SRes, TEC_RRes,
/// TEC_VLL, TEC_SLR, TEC_RLR, TEC_MR): with D = R1^2 + (X1 + Xm)^2,
///   Re1 = R1 Xm^2 / D,  Xe1 = Xm (R1^2 + X1 (X1 + Xm)) / D,  V1a = Xm VLL / sqrt(3 D),
///   Omega_sync = 4 pi f / NPol,  K1 = (Xe1 + X2)^2,  K2 = Xm^2 / D,
///   A0 = R2 K2 / Omega_sync,  C0 = R2^2,  C1 = -2 Re1 R2,  C2 = Re1^2 + K1,
///   s = (Omega - Omega_sync) / Omega_sync,   T = A0 VLL^2 s / (C0 + C1 s + C2 s^2);
/// its electrical power T Omega minus the stator and rotor copper losses 3 |I1|^2 R1 + 3 |I2|^2 R2,
///   I2 = V1a (Re1 - R2/s, -(Xe1 + X2)) / ((Re1 - R2/s)^2 + (Xe1 + X2)^2),  I1 = I2 + (0, -V1a/Xm)
/// (R1, R2 stator and rotor resistance, X1, X2 their leakage reactances, Xm the magnetising one).
/// ServoDyn ignores GenEff with this model, and so does this one.
///
/// Units SI: speeds [rad/s] on the high-speed shaft, torques [N m], powers [W], ohms, volts.
#include <string>
#include <variant>

namespace fowt::control {

/// ServoDyn GenModel 1 (its keys converted: SIG_SlPc / 100, SIG_SySp from rpm).
struct SimpleInductionGenerator {
  double synchronous_speed_rads = 0.0;  ///< SIG_SySp, > 0
  double rated_slip = 0.0;              ///< SIG_SlPc / 100, > 0
  double rated_torque_Nm = 0.0;         ///< SIG_RtTq, > 0
  double pullout_ratio = 1.0;           ///< SIG_PORt, >= 1
  double efficiency = 1.0;              ///< GenEff / 100, in (0, 1]
  bool operator==(const SimpleInductionGenerator&) const = default;
};

/// ServoDyn GenModel 2.
struct TheveninInductionGenerator {
  double line_frequency_hz = 0.0;          ///< TEC_Freq, > 0
  int poles = 0;                           ///< TEC_NPol, even, > 0
  double stator_resistance_ohm = 0.0;      ///< TEC_SRes, > 0
  double rotor_resistance_ohm = 0.0;       ///< TEC_RRes, > 0
  double line_voltage_V = 0.0;             ///< TEC_VLL (line-to-line RMS), > 0
  double stator_leakage_reactance_ohm = 0.0;  ///< TEC_SLR, > 0
  double rotor_leakage_reactance_ohm = 0.0;   ///< TEC_RLR, > 0
  double magnetizing_reactance_ohm = 0.0;     ///< TEC_MR, > 0
  bool operator==(const TheveninInductionGenerator&) const = default;
};

using InductionGeneratorDefinition = std::variant<SimpleInductionGenerator, TheveninInductionGenerator>;

/// The generator at one speed.
struct GeneratorPoint {
  double torque_Nm = 0.0;            ///< HSS, + generating (resists the rotor)
  double electrical_power_W = 0.0;   ///< + delivered to the grid
  double dtorque_dspeed = 0.0;       ///< dT/dOmega [N m s/rad], for a Newton tangent
};

/// The synchronous (zero-torque) speed [rad/s, HSS].
double synchronous_speed_rads(const InductionGeneratorDefinition& g);

/// The torque, power and slope at the HSS speed `omega_rads`. Throws fowt::InputError when the
/// parameters are outside the ranges above (ServoDyn's own checks).
GeneratorPoint induction_generator(const InductionGeneratorDefinition& g, double omega_rads);

/// The parameters' checks alone (ServoDyn's ValidatePrimaryData for VSContrl 0): "" if valid, else
/// what is wrong, naming the ServoDyn key.
std::string induction_generator_problem(const InductionGeneratorDefinition& g);

}  // namespace fowt::control
