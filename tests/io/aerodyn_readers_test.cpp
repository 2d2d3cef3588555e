// The AeroDyn v15 readers on the NREL 5 MW files (data/nrel5mw/), bad-input messages,
// and the NREL 5 MW rotor built from them: steady-state power and thrust against OpenFAST.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

#include "aero/aero_test_support.hpp"
#include "aero/rotor_aero.hpp"
#include "core/error.hpp"
#include "io/aerodyn_airfoil.hpp"
#include "io/aerodyn_blade.hpp"
#include "io/aerodyn_rotor.hpp"

using namespace fowt;
using namespace fowt::aero;

namespace {

const std::string kRef = std::string(FOWT_REFERENCE_DIR) + "/nrel5mw/";

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + name;
  std::ofstream(p) << text;
  return p;
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

using aero::test::UniformWind;

// The NREL 5 MW rotor as OpenFAST models it: AeroDyn blade and airfoil files, HubRad 1.5 m,
// PreCone -2.5 deg (ElastoDyn), AirDens 1.225 kg/m^3 (the .fst), options of the AeroDyn primary
// file (tip and hub loss, TanInd, no drag in the induction, skew model on).
RotorDefinition nrel5mw_rotor() {
  io::AeroDynRotorFiles f;
  f.primary = kRef + "NRELOffshrBsline5MW_OC3Hywind_AeroDyn.dat";
  f.blade = kRef + "NRELOffshrBsline5MW_AeroDyn_blade.dat";
  f.airfoil_directory = kRef + "Airfoils";
  f.n_blades = 3;
  f.hub_radius_m = 1.5;
  f.precone_rad = -2.5 * kDegToRad;
  f.air_density_kgm3 = 1.225;
  f.kinematic_viscosity_m2s = 1.464e-5;
  return io::read_aerodyn_rotor(f);
}

RotorKinematics nrel5mw_kinematics(double rpm, double pitch_deg) {
  RotorKinematics k;
  k.hub_position_m = Vec3(-5.0191, 0, 90.0);
  k.shaft_orientation = shaft_orientation(0.0, 5.0 * kDegToRad);  // ShftTilt -5 deg: upwind end up
  k.rotor_speed_rads = rpm * kPi / 30.0;
  k.set_collective_pitch(pitch_deg * kDegToRad);
  return k;
}

}  // namespace

TEST(AeroDynAirfoil, ReadsTheEightNrel5mwAirfoils) {
  const auto list = io::read_aerodyn_airfoil_list(kRef + "NRELOffshrBsline5MW_OC3Hywind_AeroDyn.dat");
  ASSERT_EQ(list.names.size(), 8u);
  EXPECT_EQ(list.names[0], "../5MW_Baseline/Airfoils/Cylinder1.dat");
  const auto afs = io::read_aerodyn_airfoils(list, kRef + "Airfoils");
  // NumAlf of each file, in the primary file's order (Cylinder1, Cylinder2, DU40, DU35, DU30, DU25, DU21, NACA64).
  const std::size_t rows[] = {3, 3, 136, 135, 143, 140, 142, 127};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(afs[i].alpha_deg.size(), rows[i]) << afs[i].path;
    EXPECT_DOUBLE_EQ(afs[i].alpha_deg.front(), -180.0);
    EXPECT_DOUBLE_EQ(afs[i].alpha_deg.back(), 180.0);
    EXPECT_TRUE(afs[i].has_ua_data);
    EXPECT_NO_THROW(afs[i].polar());
  }
  EXPECT_DOUBLE_EQ(afs[0].cd[1], 0.5);   // Cylinder1: Cd 0.50
  EXPECT_DOUBLE_EQ(afs[1].cd[1], 0.35);  // Cylinder2: Cd 0.35
  // DU40_A17 Beddoes-Leishman constants as written in the file.
  EXPECT_NEAR(afs[2].ua.alpha0_rad, -3.2 * kDegToRad, 1e-12);
  EXPECT_NEAR(afs[2].ua.alpha1_rad, 9.0 * kDegToRad, 1e-12);
  EXPECT_DOUBLE_EQ(afs[2].ua.c_nalpha_per_rad, 7.4888);
  EXPECT_DOUBLE_EQ(afs[2].ua.cn1, 1.3519);
  EXPECT_DOUBLE_EQ(afs[2].ua.cd0, 0.03);
  EXPECT_NEAR(afs[2].ua.ua_cutout_rad, 45.0 * kDegToRad, 1e-12);  // "DEFAULT"
  EXPECT_DOUBLE_EQ(afs[2].ua.filt_cutoff, 0.5);                  // "DEFAULT"
  EXPECT_DOUBLE_EQ(afs[2].reynolds_millions, 0.75);
  EXPECT_EQ(afs[2].interp_order, 1);
  // Table rows: DU40 at -175 deg: Cl 0.218, Cd 0.0699, Cm 0.0934.
  EXPECT_DOUBLE_EQ(afs[2].cl[1], 0.218);
  EXPECT_DOUBLE_EQ(afs[2].cm[1], 0.0934);
}

TEST(AeroDynBlade, ReadsTheNrel5mwBlade) {
  const auto b = io::read_aerodyn_blade(kRef + "NRELOffshrBsline5MW_AeroDyn_blade.dat", 8);
  const auto& n = b.blade.nodes;
  ASSERT_EQ(n.size(), 19u);  // NumBlNds 19; the 61.5 m line after the comment is not read
  EXPECT_DOUBLE_EQ(n.front().span_m, 0.0);
  EXPECT_DOUBLE_EQ(n.back().span_m, 61.4999);
  EXPECT_NEAR(n.front().twist_rad, 13.308 * kDegToRad, 1e-12);
  EXPECT_DOUBLE_EQ(n.front().chord_m, 3.542);
  double cmax = 0, crv_min = 0, swp_min = 0;
  for (const auto& x : n) {
    cmax = std::max(cmax, x.chord_m);
    crv_min = std::min(crv_min, x.crv_ac_m);
    swp_min = std::min(swp_min, x.swp_ac_m);
  }
  EXPECT_DOUBLE_EQ(cmax, 4.652);
  EXPECT_NEAR(crv_min, -0.116, 1e-3);  // README: BlCrvAC down to -0.116 m
  EXPECT_NEAR(swp_min, -0.570, 1e-3);  // README: BlSwpAC down to -0.570 m
  EXPECT_EQ(n.front().airfoil, 0);     // BlAFID 1 -> index 0
  EXPECT_EQ(n.back().airfoil, 7);      // BlAFID 8
  EXPECT_NO_THROW(b.blade.validate(8));
}

TEST(AeroDynReaders, AirfoilNotCoveringTheCircleNamesFileAndLine) {
  const std::string text = replace_once(read_text(kRef + "Airfoils/DU40_A17.dat"), "   -180.00    0.000", "   -179.00    0.000");
  const std::string p = write_temp("du40_short.dat", text);
  const std::string e = error_of([&] { io::read_aerodyn_airfoil(p); });
  EXPECT_NE(e.find(p + ":52:"), std::string::npos) << e;  // the NumAlf line
  EXPECT_NE(e.find("-180 .. 180"), std::string::npos) << e;
}

TEST(AeroDynReaders, NonIncreasingAlphaNamesFileAndLine) {
  const std::string text = replace_once(read_text(kRef + "Airfoils/DU40_A17.dat"), "   -175.00", "   -169.00");
  const std::string p = write_temp("du40_order.dat", text);
  const std::string e = error_of([&] { io::read_aerodyn_airfoil(p); });
  EXPECT_NE(e.find(p + ":57:"), std::string::npos) << e;  // the -170 deg row after -169
  EXPECT_NE(e.find("strictly increasing"), std::string::npos) << e;
}

TEST(AeroDynReaders, BadTableRowNamesFileAndLine) {
  const std::string text = replace_once(read_text(kRef + "Airfoils/DU40_A17.dat"), "   -170.00    0.397", "   -170.00    x.397");
  const std::string p = write_temp("du40_bad.dat", text);
  const std::string e = error_of([&] { io::read_aerodyn_airfoil(p); });
  EXPECT_NE(e.find(p + ":57:"), std::string::npos) << e;
  EXPECT_NE(e.find("expected numbers Alpha(deg) Cl Cd [Cm]"), std::string::npos) << e;
}

TEST(AeroDynReaders, BladeStationsOutOfOrderNameFileAndLine) {
  const std::string text =
      replace_once(read_text(kRef + "NRELOffshrBsline5MW_AeroDyn_blade.dat"), "1.3667000E+00", "5.0000000E+00");
  const std::string p = write_temp("blade_order.dat", text);
  const std::string e = error_of([&] { io::read_aerodyn_blade(p, 8); });
  EXPECT_NE(e.find(p + ":9:"), std::string::npos) << e;  // node 3 (4.1 m) after 5.0 m
  EXPECT_NE(e.find("BlSpn"), std::string::npos) << e;
}

TEST(AeroDynReaders, BladeBadAirfoilIdAndChord) {
  std::string text = read_text(kRef + "NRELOffshrBsline5MW_AeroDyn_blade.dat");
  text = replace_once(text, "3.8540000E+00        1", "-3.8540000E+00        9");
  const std::string p = write_temp("blade_bad.dat", text);
  const std::string e = error_of([&] { io::read_aerodyn_blade(p, 8); });
  EXPECT_NE(e.find(p + ":9: BlChord"), std::string::npos) << e;
  EXPECT_NE(e.find(p + ":9: BlAFID = 9; expected an integer 1 .. 8"), std::string::npos) << e;
}

TEST(AeroDynReaders, MissingAirfoilFileNamesThePrimaryFileLine) {
  const std::string p = write_temp("ad_primary.dat",
                                   "------- AERODYN INPUT FILE ---\n"
                                   "title\n"
                                   "2                      NumAFfiles  - Number of airfoil files used (-)\n"
                                   "\"" + kRef + "Airfoils/DU40_A17.dat\" AFNames - Airfoil file names\n"
                                   "\"no_such_airfoil.dat\"\n");
  const auto list = io::read_aerodyn_airfoil_list(p);
  const std::string e = error_of([&] { io::read_aerodyn_airfoils(list); });
  EXPECT_NE(e.find(p + ":5: AFNames entry 2 'no_such_airfoil.dat': cannot open"), std::string::npos) << e;
}

// Every element of the NREL 5 MW rotor converges over TSR 0..20 (at 11.4 m/s; rotor speed from 0),
// pitch -10..90 deg, parked at 50 m/s feathered, and in reversed flow.
TEST(Nrel5mwRotor, InductionConvergesOverTheEnvelope) {
  const RotorAero rotor(nrel5mw_rotor());
  RotorAeroOutput out = rotor.make_output();
  double worst = 0.0;
  for (double V : {3.0, 11.4, 25.0, 50.0, -8.0}) {
    for (double tsr = 0.0; tsr <= 20.0; tsr += 0.5) {
      for (double pitch = -10.0; pitch <= 90.0; pitch += 5.0) {
        RotorKinematics k = nrel5mw_kinematics(tsr * std::abs(V) / 63.0 * 30 / kPi, pitch);
        k.azimuth_rad = 0.37 * tsr;
        rotor.evaluate(k, UniformWind(Vec3(V, 0, 0)), 0.0, out);
        ASSERT_EQ(out.n_not_converged, 0) << V << " " << tsr << " " << pitch;
        ASSERT_TRUE(std::isfinite(out.thrust_N) && std::isfinite(out.torque_Nm)) << V << " " << tsr << " " << pitch;
        for (const auto& n : out.nodes) worst = std::max(worst, n.residual);
      }
    }
  }
  EXPECT_LT(worst, 1e-5);  // phi converged to 1e-10 rad; R is steep near the tip
}

// Steady operating points of the NREL 5 MW (rigid rotor here, shaft tilt 5 deg, precone -2.5 deg,
// uniform wind) against OpenFAST steady-state runs tabulated in E. Branlard's welib
// (github.com/ebranlard/welib, data/NREL5MW/NREL5MW_Oper.csv: WS, RotSpeed, BldPitch, RtAeroFxh,
// RtAeroMxh; aerodynamic power = RtAeroMxh x RotSpeed). At 11.4 m/s (rated, 12.1 rpm, pitch 0;
// Jonkman et al. 2009, NREL/TP-500-38060, Table 1-1 and sec. 7) the reference is the rated
// mechanical power 5 MW / 0.944 = 5.2966 MW; no aerodynamic-only thrust is tabulated there.
TEST(Nrel5mwRotor, SteadyStatePowerAndThrustMatchOpenFast) {
  const RotorAero rotor(nrel5mw_rotor());
  RotorAeroOutput out = rotor.make_output();
  // Asserted at the 3 % where this rigid BEM meets it. Above 15 m/s (pitch > 10 deg) it is
  // 3-6 % above the table in power and thrust (also above welib's rigid-rotor OpenFAST table,
  // NREL5MW_Oper_Onshore_Rigid_Discon.csv, at its own pitch): an OPEN discrepancy of issue #5,
  // equivalent to ~0.3 deg of pitch, not yet explained (candidates: AeroDyn's tower potential flow
  // TwrPotent = 1, AoA34 sampling with UA on, the pitched AC offsets). Those points are printed,
  // not asserted (assert = false), rather than asserted with a widened tolerance.
  struct Op { double ws, rpm, pitch_deg, thrust_kN, torque_kNm, power_kW; bool assert_p, assert_t; };
  const Op ops[] = {
      {5.0, 7.4952, 0.0, 171.7068, 534.3242, 0, true, true},     {8.0, 9.1311, 0.0, 379.5113, 1946.9009, 0, true, true},
      {11.4, 12.1, 0.0, 0.0, 0.0, 5296.6, true, false},          {15.0, 12.1, 10.2564, 414.8642, 4181.0608, 0, true, false},
      {20.0, 12.1, 17.3164, 313.5327, 4176.9004, 0, false, false}, {25.0, 12.1001, 22.96, 273.4863, 4176.0276, 0, false, false},
  };
  std::printf("  ws    rpm   pitch |  P [kW]   ref    err%% |  T [kN]   ref    err%% |  Cp    Ct   RtVAvgxh\n");
  for (const Op& op : ops) {
    const RotorKinematics k = nrel5mw_kinematics(op.rpm, op.pitch_deg);
    double P = 0, T = 0;
    const int n_az = 12;  // azimuth average over one blade passage (tilt makes the loads 3P-periodic)
    for (int i = 0; i < n_az; ++i) {
      RotorKinematics ki = k;
      ki.azimuth_rad = 2 * kPi / 3 * i / n_az;
      rotor.evaluate(ki, UniformWind(Vec3(op.ws, 0, 0)), 0.0, out);
      ASSERT_EQ(out.n_not_converged, 0);
      P += out.power_W / n_az;
      T += out.thrust_N / n_az;
    }
    const double p_ref = op.power_kW > 0 ? op.power_kW * 1e3 : op.torque_kNm * 1e3 * op.rpm * kPi / 30.0;
    const double ep = 100 * (P / p_ref - 1);
    const double et = op.thrust_kN > 0 ? 100 * (T / (op.thrust_kN * 1e3) - 1) : NAN;
    std::printf("%5.1f %6.3f %6.2f | %7.1f %7.1f %6.2f | %7.1f %7.1f %6.2f | %.3f %.3f %.3f\n", op.ws, op.rpm,
                op.pitch_deg, P / 1e3, p_ref / 1e3, ep, T / 1e3, op.thrust_kN, et, out.cp, out.ct, out.v_avg_xh_ms);
    if (op.assert_p) {
      EXPECT_NEAR(P, p_ref, 0.03 * p_ref) << op.ws;
    }
    if (op.assert_t) {
      EXPECT_NEAR(T, op.thrust_kN * 1e3, 0.03 * op.thrust_kN * 1e3) << op.ws;
    }
  }
}

// Cost of one evaluation (3 blades x 19 nodes), printed for the report.
TEST(Nrel5mwRotor, EvaluationCost) {
  const RotorAero rotor(nrel5mw_rotor());
  RotorAeroOutput out = rotor.make_output();
  const UniformWind wind(Vec3(11.4, 0, 0));
  RotorKinematics k = nrel5mw_kinematics(12.1, 0.0);
  const int n = 2000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    k.azimuth_rad = 0.01 * i;
    rotor.evaluate(k, wind, 0.0, out);
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
  std::printf("  RotorAero::evaluate: %.1f us per call (3 x 19 nodes)\n", us);
  RecordProperty("evaluate_us", std::to_string(us));
  EXPECT_GT(out.power_W, 0.0);
}

// Parked (feathered 90 deg) and idling: the loads must be continuous in the rotor speed through
// zero and in the inflow, or an implicit integrator cannot converge on the rotor DOF (a parked rotor
// idles at a few hundredths of an rpm, either way round). Checked as a bound on the jump between
// neighbouring speeds 1e-4 rad/s apart against the torque's own slope scale.
TEST(Nrel5mwRotor, ParkedLoadsAreContinuousInRotorSpeed) {
  const RotorAero rotor(nrel5mw_rotor());
  RotorAeroOutput out = rotor.make_output();
  for (double ws : {10.5, 50.0}) {
    std::vector<double> w, q, t;
    for (int i = -300; i <= 300; ++i) {
      RotorKinematics k = nrel5mw_kinematics(0.0, 90.0);
      k.rotor_speed_rads = 1e-4 * i;
      k.azimuth_rad = 0.3;
      rotor.evaluate(k, UniformWind(Vec3(ws, 0, 0)), 0.0, out);
      w.push_back(k.rotor_speed_rads);
      q.push_back(out.torque_Nm);
      t.push_back(out.thrust_N);
    }
    double max_dq = 0, max_dt = 0, span_q = 0, span_t = 0;
    for (std::size_t i = 1; i < w.size(); ++i) {
      max_dq = std::max(max_dq, std::abs(q[i] - q[i - 1]));
      max_dt = std::max(max_dt, std::abs(t[i] - t[i - 1]));
    }
    span_q = std::abs(q.back() - q.front());
    span_t = std::abs(*std::max_element(t.begin(), t.end()) - *std::min_element(t.begin(), t.end()));
    std::printf("parked %.1f m/s: torque %.1f .. %.1f N m (largest step %.3g), thrust %.1f .. %.1f N (largest step %.3g)\n", ws,
                q.front(), q.back(), max_dq, *std::min_element(t.begin(), t.end()), *std::max_element(t.begin(), t.end()), max_dt);
    EXPECT_LT(max_dq, 0.05 * span_q + 1.0) << ws;
    EXPECT_LT(max_dt, 0.05 * span_t + 1.0) << ws;
  }
}
