/// \file ServoDyn's generator models of VSContrl 0 (control/induction_generator.hpp).
#include "control/induction_generator.hpp"

#include <cmath>
#include <complex>

#include "core/error.hpp"

namespace fowt::control {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Thevenin {  // SrvD_SetParameters' derived terms
  double re1, xe1, v1a, sysp, a0, c0, c1, c2;
};

Thevenin thevenin_terms(const TheveninInductionGenerator& g) {
  const double r1 = g.stator_resistance_ohm, x1 = g.stator_leakage_reactance_ohm, xm = g.magnetizing_reactance_ohm;
  const double r2 = g.rotor_resistance_ohm, x2 = g.rotor_leakage_reactance_ohm;
  const double d = r1 * r1 + (x1 + xm) * (x1 + xm);
  Thevenin t{};
  t.re1 = r1 * xm * xm / d;
  t.xe1 = xm * (r1 * r1 + x1 * (x1 + xm)) / d;
  t.v1a = xm * g.line_voltage_V / std::sqrt(3.0 * d);
  t.sysp = 4.0 * kPi * g.line_frequency_hz / g.poles;
  const double k1 = (t.xe1 + x2) * (t.xe1 + x2), k2 = xm * xm / d;
  t.a0 = r2 * k2 / t.sysp;
  t.c0 = r2 * r2;
  t.c1 = -2.0 * t.re1 * r2;
  t.c2 = t.re1 * t.re1 + k1;
  return t;
}

GeneratorPoint simple(const SimpleInductionGenerator& g, double omega) {
  const double slip_rated = g.synchronous_speed_rads * g.rated_slip;  // SIG_RtSp - SIG_SySp
  const double slope = g.rated_torque_Nm / slip_rated;
  const double slip_po = g.pullout_ratio * slip_rated, torque_po = g.rated_torque_Nm * g.pullout_ratio;
  const double slip = omega - g.synchronous_speed_rads;
  GeneratorPoint p;
  if (std::abs(slip) > slip_po) {
    p.torque_Nm = std::copysign(torque_po, slip);
  } else {
    p.torque_Nm = slip * slope;
    p.dtorque_dspeed = slope;
  }
  p.electrical_power_W = p.torque_Nm > 0.0 ? p.torque_Nm * omega * g.efficiency : p.torque_Nm * omega / g.efficiency;
  return p;
}

GeneratorPoint thevenin(const TheveninInductionGenerator& g, double omega) {
  const Thevenin t = thevenin_terms(g);
  const double s = (omega - t.sysp) / t.sysp, v2 = g.line_voltage_V * g.line_voltage_V;
  const double den = t.c0 + t.c1 * s + t.c2 * s * s;
  GeneratorPoint p;
  p.torque_Nm = t.a0 * v2 * s / den;
  p.dtorque_dspeed = t.a0 * v2 * (t.c0 - t.c2 * s * s) / (den * den) / t.sysp;
  // The copper losses (ServoDyn's currents); at zero slip the rotor current vanishes (R2/s -> inf).
  const double r2 = g.rotor_resistance_ohm, x = t.xe1 + g.rotor_leakage_reactance_ohm;
  std::complex<double> i2(0.0, 0.0);
  if (s != 0.0) {
    const double a = t.re1 - r2 / s, cd = a * a + x * x;
    i2 = std::complex<double>(t.v1a * a / cd, -t.v1a * x / cd);
  }
  const std::complex<double> i1 = i2 + std::complex<double>(0.0, -t.v1a / g.magnetizing_reactance_ohm);
  const double loss = 3.0 * std::norm(i1) * g.stator_resistance_ohm + 3.0 * std::norm(i2) * r2;
  p.electrical_power_W = p.torque_Nm * omega - loss;
  return p;
}

}  // namespace

double synchronous_speed_rads(const InductionGeneratorDefinition& g) {
  if (const auto* s = std::get_if<SimpleInductionGenerator>(&g)) return s->synchronous_speed_rads;
  const auto& t = std::get<TheveninInductionGenerator>(g);
  return 4.0 * kPi * t.line_frequency_hz / t.poles;
}

std::string induction_generator_problem(const InductionGeneratorDefinition& g) {
  auto bad = [](double x) { return !(std::isfinite(x) && x > 0.0); };
  if (const auto* s = std::get_if<SimpleInductionGenerator>(&g)) {
    if (bad(s->synchronous_speed_rads)) return "SIG_SySp must be greater than zero";
    if (bad(s->rated_slip)) return "SIG_SlPc must be greater than zero";
    if (bad(s->rated_torque_Nm)) return "SIG_RtTq must be greater than zero";
    if (!(std::isfinite(s->pullout_ratio) && s->pullout_ratio >= 1.0)) return "SIG_PORt must not be less than 1";
    if (bad(s->efficiency) || s->efficiency > 1.0) return "GenEff must be in (0, 100] %";
    return "";
  }
  const auto& t = std::get<TheveninInductionGenerator>(g);
  if (bad(t.line_frequency_hz)) return "TEC_Freq must be greater than zero";
  if (t.poles <= 0 || t.poles % 2 != 0) return "TEC_NPol must be an even number greater than zero";
  if (bad(t.stator_resistance_ohm)) return "TEC_SRes must be greater than zero";
  if (bad(t.rotor_resistance_ohm)) return "TEC_RRes must be greater than zero";
  if (bad(t.line_voltage_V)) return "TEC_VLL must be greater than zero";
  if (bad(t.stator_leakage_reactance_ohm)) return "TEC_SLR must be greater than zero";
  if (bad(t.rotor_leakage_reactance_ohm)) return "TEC_RLR must be greater than zero";
  if (bad(t.magnetizing_reactance_ohm)) return "TEC_MR must be greater than zero";
  return "";
}

GeneratorPoint induction_generator(const InductionGeneratorDefinition& g, double omega_rads) {
  if (const std::string e = induction_generator_problem(g); !e.empty()) throw InputError("induction generator: " + e);
  if (const auto* s = std::get_if<SimpleInductionGenerator>(&g)) return simple(*s, omega_rads);
  return thevenin(std::get<TheveninInductionGenerator>(g), omega_rads);
}

}  // namespace fowt::control
