// The elastic blades in the coupled HHT system (rotor.blades: {model: elastic}): the NREL 5 MW
// blade (turbines/nrel5mw, ElastoDyn's blade file) on a fixed, rigid tower, rotor at rest in
// (nearly) no air: a blade released from its first flap mode shape oscillates at
// structure/blade_modal's eigenfrequency (checked against ElastoDyn's own coefficients and
// TP-500-38060 Table 9-1 in tests/structure and tests/apps/blade_modes_cli_test.cpp) with its
// structural damping ratio.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "coupling/assembly.hpp"
#include "coupling/hht_integrator.hpp"
#include "io/case_file.hpp"

using namespace fowt;

namespace {

const std::string kTurbine = std::string(FOWT_SOURCE_DIR) + "/turbines/nrel5mw/";

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

std::string case_text(double gravity, double air_density) {
  return "fowtsim: 1\ntitle: elastic blade in vacuum\nenvironment: {water_depth: 50, gravity: " + num(gravity) +
         "}\n"
         "tower:\n  table: " + kTurbine + "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat\n  height: 87.6\n  n_elements: 10\n"
         "  modes: {fore_aft: 0, side_side: 0}\n  rna:\n    elastodyn: {twr2shft: 1.96256, overhang: -5.0191, shaft_tilt_deg: -5, "
         "precone_deg: -2.5, n_blades: 3, blade_file: " + kTurbine + "NRELOffshrBsline5MW_Blade.dat, hub_radius: 1.5, tip_radius: 63, "
         "hub_mass: 56780, hub_inertia: 115926, nacelle_mass: 240000, nacelle_cm: [1.9, 0, 1.75], nacelle_yaw_inertia: 2607890}\n"
         "rotor:\n  blade: " + kTurbine + "NRELOffshrBsline5MW_AeroDyn_blade.dat\n  airfoils: [" + kTurbine + "Airfoils/Cylinder1.dat, " +
         kTurbine + "Airfoils/Cylinder2.dat, " + kTurbine + "Airfoils/DU40_A17.dat, " + kTurbine + "Airfoils/DU35_A17.dat, " + kTurbine +
         "Airfoils/DU30_A17.dat, " + kTurbine + "Airfoils/DU25_A17.dat, " + kTurbine + "Airfoils/DU21_A17.dat, " + kTurbine +
         "Airfoils/NACA64_A17.dat]\n  air_density: " + num(air_density) +
         "\n  blades: {model: elastic, n_nodes: 17}\n  drivetrain: {gearbox_ratio: 97, generator_inertia: 534.116, rotor_inertia: 1e15}\n"
         "  initial: {rotor_speed_rpm: 0, pitch_deg: 0}\nsimulation: {dt: 0.005, t_end: 8}\n";
}

struct Decay {
  double period_s = 0.0, zeta = 0.0;
};

// Blade 1 (pointing up, azimuth 0) released from 1 m of its first flap mode; the period from the
// upward zero crossings of its flap 1 coordinate, the damping from the logarithmic decrement of
// the peaks.
Decay release_flap_mode(double gravity, double air_density, double& f_model, double& zeta_model) {
  const io::LoadedCase c = io::load_case_text(case_text(gravity, air_density), std::string(FOWT_SOURCE_DIR) + "/x.yaml");
  coupling::System sys = coupling::build_system(c.system);
  coupling::FloatingPlatform& p = *sys.platform;
  EXPECT_EQ(p.n_blade_dofs(), 9);
  const structure::BladeModalModel& bm = p.rotor()->elastic_blades()->model();
  const auto modes = bm.modes_at(0.0, 0.0);
  const structure::BladeMode& f1 = modes[0];
  EXPECT_EQ(f1.name, "flap1");
  f_model = f1.freq_hz;
  zeta_model = f1.damping_ratio;
  coupling::HhtOptions o;
  o.alpha = 0.0;  // no numerical damping
  o.newton_tol = 1e-8;
  coupling::HhtIntegrator hht(p, o);
  coupling::DynamicState s;
  s.q = VecX::Zero(p.n_pos());
  s.q.head<7>() = coupling::FloatingPlatform::pack_position(Vec3::Zero(), Mat3::Identity());
  const int ib = p.blade_vel_index();
  s.q.segment<3>(ib + 1) = f1.shape / f1.shape(0);  // q_flap1 = 1 m
  s.v = VecX::Zero(p.n_vel());
  s.a = VecX::Zero(p.n_vel());
  hht.initialise(s);
  const double h = 0.005;
  std::vector<double> up, peaks;
  double prev = s.q(ib + 1), prev2 = prev;
  for (int i = 0; i < 1600; ++i) {  // 8 s: five periods
    hht.step(s, h);
    const double x = s.q(ib + 1);
    if (prev < 0.0 && x >= 0.0) up.push_back(s.t_s - h * x / (x - prev));
    if (prev > prev2 && prev >= x && prev > 0.0) peaks.push_back(prev);
    prev2 = prev;
    prev = x;
  }
  Decay d;
  if (up.size() >= 2) d.period_s = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  if (peaks.size() >= 2) {
    const double delta = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
    d.zeta = delta / std::sqrt(4.0 * kPi * kPi + delta * delta);
  }
  return d;
}

}  // namespace

TEST(ElasticBladeVibration, FlapPeriodInVacuumIsTheBladeModelsEigenfrequency) {
  // No gravity (its axial load stiffens and softens the blades with their azimuth), air at 1e-9
  // of its density: the blade alone, clamped on the hub of a fixed, rigid tower, the rotor held
  // by an inertia of 1e15 kg m^2 (with the NREL 5 MW's own 3.8e7 kg m^2 the free rotor takes part
  // through the edge component the pretwist gives the flap mode: the period is 0.14 % shorter).
  double f = 0.0, zeta = 0.0;
  const Decay d = release_flap_mode(1e-6, 1.225e-9, f, zeta);
  std::printf("  period %.5f s (model %.5f s), damping ratio %.5f (model %.5f)\n", d.period_s, 1.0 / f, d.zeta, zeta);
  // blade_modal's flap 1 at standstill, 17 nodes: 0.6717 Hz (docs/elastic_blade.md; TP-500-38060
  // Table 9-1 0.6664 / 0.6675 Hz). HHT-alpha 0 (trapezoidal) lengthens the period by
  // (w h)^2 / 12 = 1.2e-4 at h = 5 ms.
  EXPECT_NEAR(d.period_s * f, 1.0, 1e-3) << "period " << d.period_s << " s, model " << 1.0 / f << " s";
  EXPECT_NEAR(d.zeta / zeta, 1.0, 0.05) << "damping ratio " << d.zeta << ", model " << zeta;
}
