// ServoDyn's generator models of VSContrl 0 (control/induction_generator.hpp) against closed forms:
// the simple induction generator's torque-slip line and pull-out (hand numbers beside each
// assertion), and the Thevenin-equivalent machine against the textbook equivalent circuit solved
// with complex impedances (an independent derivation of the same torque) and, at the r-test deck's
// own values, against the closed form they reduce to.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "control/induction_generator.hpp"
#include "core/error.hpp"

using namespace fowt::control;

namespace {
constexpr double kPi = 3.14159265358979323846;
double rpm(double n) { return n * 2.0 * kPi / 60.0; }
}  // namespace

// SIG_SlPc 2 %, SIG_SySp 1200 rpm, SIG_RtTq 43094 N m, SIG_PORt 2, GenEff 94.4 %:
// rated speed 1200 (1 + 0.02) = 1224 rpm, slope 43094 / (0.02 x 125.6637 rad/s) = 17146.6 N m s/rad,
// pull-out slip 2 x 24 = 48 rpm, pull-out torque 2 x 43094 = 86188 N m.
TEST(InductionGenerator, SimpleTorqueSlipLineAndPullOut) {
  SimpleInductionGenerator g;
  g.synchronous_speed_rads = rpm(1200.0);
  g.rated_slip = 0.02;
  g.rated_torque_Nm = 43094.0;
  g.pullout_ratio = 2.0;
  g.efficiency = 0.944;
  const InductionGeneratorDefinition d = g;
  EXPECT_NEAR(induction_generator(d, rpm(1200.0)).torque_Nm, 0.0, 1e-9);      // synchronous: no torque
  EXPECT_NEAR(induction_generator(d, rpm(1212.0)).torque_Nm, 21547.0, 1e-6);  // half the rated slip
  EXPECT_NEAR(induction_generator(d, rpm(1224.0)).torque_Nm, 43094.0, 1e-6);  // rated: SIG_RtTq
  EXPECT_NEAR(induction_generator(d, rpm(1236.0)).torque_Nm, 64641.0, 1e-6);  // 1.5 x rated slip, below pull-out
  EXPECT_NEAR(induction_generator(d, rpm(1260.0)).torque_Nm, 86188.0, 1e-9);  // past the 48 rpm pull-out slip: held
  EXPECT_NEAR(induction_generator(d, rpm(1100.0)).torque_Nm, -86188.0, 1e-9);  // motoring past pull-out
  EXPECT_NEAR(induction_generator(d, rpm(1224.0)).dtorque_dspeed, 43094.0 / (0.02 * rpm(1200.0)), 1e-6);
  EXPECT_EQ(induction_generator(d, rpm(1260.0)).dtorque_dspeed, 0.0);
  // Power: generating 43094 x 128.1770 rad/s x 0.944 = 5,214,334 W; motoring at 1176 rpm
  // -43094 x 123.1504 / 0.944 = -5,621,869 W (the efficiency adds to the power drawn).
  EXPECT_NEAR(induction_generator(d, rpm(1224.0)).electrical_power_W, 5214333.895, 1e-2);
  EXPECT_NEAR(induction_generator(d, rpm(1176.0)).electrical_power_W, -5621869.404, 1e-2);
}

// The r-test deck 5MW_OC4Semi_Linear's ServoDyn (NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat:
// SIG_SlPc 9.9999E-06 %, SIG_SySp 9999.9 rpm, SIG_RtTq 43094, SIG_PORt 1): at the rated slip the
// rated torque, and with PORt 1 the pull-out is the rated point itself.
TEST(InductionGenerator, DeckRatedPoint) {
  SimpleInductionGenerator g;
  g.synchronous_speed_rads = rpm(9999.9);
  g.rated_slip = 9.9999e-6 / 100.0;
  g.rated_torque_Nm = 43094.0;
  g.pullout_ratio = 1.0;
  g.efficiency = 0.944;
  const InductionGeneratorDefinition d = g;
  const double rated = g.synchronous_speed_rads * (1.0 + g.rated_slip);
  EXPECT_NEAR(induction_generator(d, rated).torque_Nm, 43094.0, 43094.0 * 1e-9);
  EXPECT_NEAR(induction_generator(d, rpm(1164.0)).torque_Nm, -43094.0, 1e-9);  // the deck's 12 rpm x 97: far below, pull-out
}

// The equivalent circuit (per phase, star): stator R1 + j X1, magnetising j Xm across the air gap,
// rotor R2 / s_m + j X2 with the motor slip s_m = (Omega_s - Omega) / Omega_s; the Thevenin source
// seen by the rotor branch V_th = V_ph j Xm / (R1 + j (X1 + Xm)), Z_th = j Xm (R1 + j X1) / (R1 + j (X1 + Xm));
// I2 = V_th / (Z_th + R2 / s_m + j X2); air-gap torque 3 |I2|^2 (R2 / s_m) / Omega_s (motoring +).
// The generator's torque is its negative. A 4-pole 60 Hz, 690 V machine (Omega_s = 1800 rpm).
TEST(InductionGenerator, TheveninAgainstTheEquivalentCircuit) {
  TheveninInductionGenerator g;
  g.line_frequency_hz = 60.0;
  g.poles = 4;
  g.stator_resistance_ohm = 0.0022;
  g.rotor_resistance_ohm = 0.0018;
  g.line_voltage_V = 690.0;
  g.stator_leakage_reactance_ohm = 0.025;
  g.rotor_leakage_reactance_ohm = 0.028;
  g.magnetizing_reactance_ohm = 1.0;
  const InductionGeneratorDefinition d = g;
  EXPECT_NEAR(synchronous_speed_rads(d), rpm(1800.0), 1e-12);
  using C = std::complex<double>;
  const C j(0.0, 1.0);
  const double ws = rpm(1800.0), vph = 690.0 / std::sqrt(3.0);
  const C zs = g.stator_resistance_ohm + j * g.stator_leakage_reactance_ohm, zm = j * g.magnetizing_reactance_ohm;
  const C vth = vph * zm / (zs + zm), zth = zm * zs / (zs + zm);
  for (double n : {1790.0, 1805.0, 1809.0, 1830.0, 1900.0}) {
    const double sm = (ws - rpm(n)) / ws;
    const C i2 = vth / (zth + g.rotor_resistance_ohm / sm + j * g.rotor_leakage_reactance_ohm);
    const double t_motor = 3.0 * std::norm(i2) * (g.rotor_resistance_ohm / sm) / ws;
    EXPECT_NEAR(induction_generator(d, rpm(n)).torque_Nm, -t_motor, 1e-9 * std::abs(t_motor)) << n << " rpm";
  }
  EXPECT_NEAR(induction_generator(d, ws).torque_Nm, 0.0, 1e-9);
  // The slope against a central difference of the torque.
  const double h = 1e-4, w = rpm(1809.0);
  EXPECT_NEAR(induction_generator(d, w).dtorque_dspeed,
              (induction_generator(d, w + h).torque_Nm - induction_generator(d, w - h).torque_Nm) / (2.0 * h), 1e-3);
  // At synchronous speed no rotor current: the power is the stator's copper loss of the
  // magnetising current V1a / Xm alone, -3 (V1a / Xm)^2 R1 with V1a = Xm VLL / sqrt(3 D).
  const double dd = std::pow(g.stator_resistance_ohm, 2) + std::pow(g.stator_leakage_reactance_ohm + g.magnetizing_reactance_ohm, 2);
  const double im = 690.0 / std::sqrt(3.0 * dd);
  EXPECT_NEAR(induction_generator(d, ws).electrical_power_W, -3.0 * im * im * g.stator_resistance_ohm, 1e-9);
}

// The r-test deck 5MW_OC4Semi_Linear's own Thevenin values (ServoDyn.dat: TEC_Freq 9999.9, TEC_NPol
// 9998, every resistance, reactance and the voltage 9999.9 = R): D = R^2 + (2R)^2 = 5 R^2, so
// Re1 = R/5, Xe1 = 3R/5, K2 = 1/5, C0 = R^2, C1 = -0.4 R^2, C2 = (1/25 + 64/25) R^2 = 2.6 R^2 and
// T = 0.2 V^2 s / (Omega_s R (1 - 0.4 s + 2.6 s^2)) with Omega_s = 4 pi 9999.9 / 9998 = 12.56876 rad/s.
// At the deck's generator speed 12 rpm x 97 = 1164 rpm (s = 8.698157): 7.125923 N m; at 150 rpm
// (s = 0.249762): 37.41268 N m; at 100 rpm (s = -0.166825): -23.30433 N m.
TEST(InductionGenerator, TheveninAtTheDecksValues) {
  TheveninInductionGenerator g;
  g.line_frequency_hz = 9999.9;
  g.poles = 9998;
  g.stator_resistance_ohm = g.rotor_resistance_ohm = g.line_voltage_V = 9999.9;
  g.stator_leakage_reactance_ohm = g.rotor_leakage_reactance_ohm = g.magnetizing_reactance_ohm = 9999.9;
  const InductionGeneratorDefinition d = g;
  EXPECT_NEAR(induction_generator(d, rpm(1164.0)).torque_Nm, 7.125923189, 1e-8);
  EXPECT_NEAR(induction_generator(d, rpm(150.0)).torque_Nm, 37.41268467, 1e-7);
  EXPECT_NEAR(induction_generator(d, rpm(100.0)).torque_Nm, -23.30432609, 1e-7);
}

TEST(InductionGenerator, ServoDynsChecksOfItsKeys) {
  SimpleInductionGenerator s{rpm(1200.0), 0.02, 43094.0, 0.5, 0.944};
  EXPECT_EQ(induction_generator_problem(s), "SIG_PORt must not be less than 1");
  EXPECT_THROW(induction_generator(s, 100.0), fowt::InputError);
  TheveninInductionGenerator t{60.0, 3, 1, 1, 1, 1, 1, 1};
  EXPECT_EQ(induction_generator_problem(t), "TEC_NPol must be an even number greater than zero");
}
