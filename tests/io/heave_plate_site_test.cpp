// The heave-plate study at its site with the floating DTU 10 MW (cases/heave_plate_study/
// designN_{operational,parked}.yaml, issue #9): the floating tower (turbines/dtu10mw/
// tower_nautilus.yaml) against the NAUTILUS-10 FAST deck and LIFES50+ D4.2; the mooring wired to
// platform.semi's generated fairleads (`spread: {fairleads: semi}`, `fairlead: {semi: k}`) and its
// pretension against the closed-form catenary; the tide (environment.mean_water_level); each
// design's balance (mass.payload); bad fairlead references.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "coupling/assembly.hpp"
#include "core/rotation.hpp"
#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "io/elastodyn_tower.hpp"
#include "io/semi_generator.hpp"
#include "mooring/quasi_static_mooring.hpp"
#include "structure/flexible_tower.hpp"
#include "support/catenary_closed_form.hpp"

using namespace fowt;

namespace {

const std::string kStudy = std::string(FOWT_SOURCE_DIR) + "/cases/heave_plate_study/";
const std::string kNautilus =
    std::string(FOWT_REFERENCE_DIR) + "/dtu10mw/platform/nautilus10/DTU10MWRWT_NAUTILUS_GoM_FAST_v1.00/";
constexpr double kTide = 3.5;  // site.yaml: mean_water_level

struct Design {
  int k;
  double column_diameter_m;
};
// Issue #9's feasible designs (design 4 cannot float 14,710 t: design*.yaml).
const Design kDesigns[] = {{1, 12.0}, {2, 13.0}, {3, 12.0}, {5, 11.0}, {6, 11.5}};

std::unique_ptr<mooring::MooringModel> mooring_of(const io::LoadedCase& c) { return fowt::coupling::build_mooring(c.system); }

std::string load_error(const std::string& text, const std::string& name) {
  try {
    (void)io::load_case_text(text, kStudy + name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// The floating tower and RNA: tower mass 879,381 kg and RNA (tower-top) mass 676,723 kg, LIFES50+ D4.2
// Tables 1, 13-14 (as staged in data/dtu10mw/README.md); hub 118.04 m above the SWL from
// the NAUTILUS ElastoDyn deck: TowerHt 114.667 + Twr2Shft 2.75 + 7.1 sin 5 deg (OverHang, ShftTilt).
TEST(HeavePlateSite, FloatingTowerMassRnaAndHubHeight) {
  const io::LoadedCase c = io::load_case(kStudy + "design3_parked.yaml");
  ASSERT_TRUE(c.system.tower.has_value());
  const auto tower = structure::FlexibleTower::create(*c.system.tower);
  const auto masses = tower.rigid_masses();
  ASSERT_EQ(masses.size(), 1u);  // the tower and RNA as one rigid body
  const double rna = c.system.tower->beam.tip.mass_kg, tower_only = masses[0].mass_kg - rna;
  std::printf("NAUTILUS tower %.1f kg (D4.2 879,381), RNA %.1f kg (D4.2 676,723), together %.1f kg\n", tower_only, rna,
              masses[0].mass_kg);
  EXPECT_NEAR(tower_only, 879381.0, 1e-4 * 879381.0);
  EXPECT_NEAR(rna, 676723.0, 1e-4 * 676723.0);
  EXPECT_NEAR(c.system.tower->base_m.z(), 7.667, 1e-12);  // TowerBsHt
  EXPECT_NEAR(c.system.tower->base_m.z() + tower.top_height_m(), 114.667, 1e-9);  // TowerHt
  // Apex height above the tower top: Twr2Shft - OverHang sin(ShftTilt) with ElastoDyn's signs.
  const double hub = 114.667 + 2.75 + 7.1 * std::sin(5.0 * kPi / 180.0);
  EXPECT_NEAR(hub, 118.04, 0.005);  // the wind's reference height in the site cases
}

// First fore-aft frequency of the tower with the RNA on a fixed base, against Rayleigh's quotient
// with the NAUTILUS deck's own first fore-aft mode shape (TwFAM1Sh(2..6) of
// DTU_10MW_NAUTILUS_GoM_ElastoDyn_Tower.dat, computed by its authors for this tower and RNA):
// omega^2 = (int EI phi''^2 - int P phi'^2) / (int m phi^2 + M (phi_H + z_c phi'_H)^2 + (M x_c^2 + I_yy) phi'_H^2),
// P(z) = g (mass above z + M) the axial load (gravity softening, as ElastoDyn's). Rayleigh's
// quotient with any admissible shape bounds the exact frequency from above; with a good shape it is
// within a few per cent. D4.2 gives only the coupled floating tower frequency (0.541 Hz on NAUTILUS).
TEST(HeavePlateSite, FloatingTowerFirstForeAftAgainstRayleigh) {
  const io::LoadedCase c = io::load_case(kStudy + "design3_parked.yaml");
  const auto tower = structure::FlexibleTower::create(*c.system.tower);
  ASSERT_FALSE(tower.modes().empty());
  const double f_fe = tower.modes()[0].freq_hz;
  ASSERT_EQ(tower.modes()[0].name, "FA1");
  const io::ElastoDynTower ed = io::read_elastodyn_tower(kNautilus + "Tower/DTU_10MW_NAUTILUS_GoM_ElastoDyn_Tower.dat");
  const double H = 107.0, g = 9.80665;
  const auto& tip = c.system.tower->beam.tip;
  const auto coef = ed.fa_mode1;  // x^2 .. x^6, x = z / H
  auto phi = [&](double x, int d) {  // d-th derivative with respect to z
    double s = 0.0;
    for (int i = 0; i < 5; ++i) {
      const int p = i + 2;
      double term = coef[static_cast<std::size_t>(i)];
      for (int j = 0; j < d; ++j) term *= (p - j);
      s += p - d >= 0 ? term * std::pow(x, p - d) : 0.0;
    }
    return s / std::pow(H, d);
  };
  auto interp = [&](const std::vector<double>& v, double x) {
    const auto& f = ed.height_fraction;
    std::size_t i = 1;
    while (i + 1 < f.size() && f[i] < x) ++i;
    const double t = (f[i] - f[i - 1]) > 0 ? (x - f[i - 1]) / (f[i] - f[i - 1]) : 0.0;
    return v[i - 1] + t * (v[i] - v[i - 1]);
  };
  const int n = 20000;
  const double dx = 1.0 / n;
  double k_el = 0.0, m_gen = 0.0, k_geo = 0.0, mass_above = 0.0;
  // Integrate from the top down so that the mass above each point is known (midpoint rule).
  for (int i = n - 1; i >= 0; --i) {
    const double x = (i + 0.5) * dx;
    const double m = interp(ed.mass_per_length_kgm, x), ei = interp(ed.fa_stiffness_Nm2, x);
    const double dm = m * dx * H;
    const double P = g * (mass_above + 0.5 * dm + tip.mass_kg);
    k_el += ei * std::pow(phi(x, 2), 2) * dx * H;
    k_geo += P * std::pow(phi(x, 1), 2) * dx * H;
    m_gen += m * std::pow(phi(x, 0), 2) * dx * H;
    mass_above += dm;
  }
  const double phiH = phi(1.0, 0), thH = phi(1.0, 1);
  EXPECT_NEAR(phiH, 1.0, 1e-9);  // ElastoDyn normalises the shape to 1 at the top
  const double xc = tip.cog_m.x(), zc = tip.cog_m.z();
  m_gen += tip.mass_kg * std::pow(phiH + zc * thH, 2) + (tip.mass_kg * xc * xc + tip.inertia_cog_kgm2(1, 1)) * thH * thH;
  const double f_rayleigh = std::sqrt((k_el - k_geo) / m_gen) / (2.0 * kPi);
  std::printf("NAUTILUS tower + RNA, fixed base: FA1 %.4f Hz (beam FE), Rayleigh with the deck's shape %.4f Hz\n", f_fe,
              f_rayleigh);
  EXPECT_LE(f_fe, f_rayleigh * 1.001);  // the upper bound
  EXPECT_GE(f_fe, f_rayleigh * 0.97);   // and close to it
}

// `spread: {fairleads: semi}` puts one line at each fairlead the generator reports (io::generate_semi,
// SemiDesign::fairleads_m: on the upper column's outer surface, 41 + D/2 from the centre, 14 m below
// the SWL, on the column headings 60, 180, 300 deg), its anchor on the seabed 837.6 m out on the same
// heading (mooring.yaml).
TEST(HeavePlateSite, SpreadLinesEndAtTheGeneratedFairleads) {
  for (const Design& d : kDesigns) {
    SCOPED_TRACE("design " + std::to_string(d.k));
    const io::LoadedCase c = io::load_case(kStudy + "design" + std::to_string(d.k) + "_parked.yaml");
    auto m = mooring_of(c);
    const auto* qs = dynamic_cast<const mooring::QuasiStaticMooring*>(m.get());
    ASSERT_NE(qs, nullptr);
    ASSERT_EQ(qs->lines().size(), 3u);
    for (int k = 0; k < 3; ++k) {
      const double a = (60.0 + 120.0 * k) * kPi / 180.0;
      const double r = 41.0 + 0.5 * d.column_diameter_m;
      const auto& ln = qs->lines()[static_cast<std::size_t>(k)];
      EXPECT_LT((ln.fairlead_body_m - Vec3(r * std::cos(a), r * std::sin(a), -14.0)).norm(), 1e-9) << k;
      EXPECT_LT((ln.anchor_m - Vec3(837.6 * std::cos(a), 837.6 * std::sin(a), -200.0)).norm(), 1e-9) << k;
      EXPECT_DOUBLE_EQ(ln.unstretched_length_m, 835.35);
      EXPECT_DOUBLE_EQ(ln.seabed_friction, 1.0);
      EXPECT_DOUBLE_EQ(ln.type.mass_per_length_kgm, 188.18);
    }
  }
  // The generator's own report for design 3 (the parameters of design3_platform.yaml).
  io::SemiParameters p;
  p.column_radius_m = 41;
  p.column_diameter_m = 12;
  p.height_m = 30;
  p.draft_m.reset();
  p.base_diameter_m = 30;
  p.base_height_m = 0.07 * 30;
  p.centre_diameter_m = 8.2;
  p.pontoon_diameter_m = p.brace_diameter_m = 1.6;
  p.total_kg = 13153902;
  p.payload_kg = 1845464;
  p.whole = io::SemiMassItem{13153902, 10.632, Vec3(36.63, 36.63, 47.13), Mat3::Zero(), true};
  p.fairlead_z_m = -14.0;
  hydro::SeaEnvironment sea;
  sea.depth_m = 200;
  sea.mean_level_m = kTide;
  const io::SemiDesign sd = io::generate_semi(p, sea);
  ASSERT_TRUE(sd.problems.empty());
  const io::LoadedCase c = io::load_case(kStudy + "design3_parked.yaml");
  auto m = mooring_of(c);
  const auto* qs = dynamic_cast<const mooring::QuasiStaticMooring*>(m.get());
  ASSERT_EQ(sd.fairleads_m.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_LT((qs->lines()[k].fairlead_body_m - sd.fairleads_m[k]).norm(), 1e-12);
}

// The same lines written one by one with `fairlead: {semi: k}` are the spread's.
TEST(HeavePlateSite, PerLineSemiFairleadsEqualTheSpread) {
  const std::string text =
      "fowtsim: 1\n"
      "environment: site.yaml\n"
      "platform: design3_platform.yaml\n"
      "simulation: {dt: 0.05, t_end: 1}\n"
      "mooring:\n"
      "  model: quasi_static\n"
      "  seabed_friction: 1.0\n"
      "  line_types: [{name: chain, diameter: 0.097, mass_per_length: 188.18, ea: 8.035e8}]\n"
      "  lines:\n"
      "    - {name: a, type: chain, fairlead: {semi: 1}, anchor: [418.8, 725.3828782, -200], length: 835.35}\n"
      "    - {name: b, type: chain, fairlead: {semi: 2}, anchor: [-837.6, 0, -200], length: 835.35}\n"
      "    - {name: c, type: chain, fairlead: {semi: 3}, anchor: [418.8, -725.3828782, -200], length: 835.35}\n";
  const io::LoadedCase by_line = io::load_case_text(text, kStudy + "per_line.yaml");
  const io::LoadedCase spread = io::load_case(kStudy + "design3_parked.yaml");
  auto m1 = mooring_of(by_line), m2 = mooring_of(spread);
  const auto* a = dynamic_cast<const mooring::QuasiStaticMooring*>(m1.get());
  const auto* b = dynamic_cast<const mooring::QuasiStaticMooring*>(m2.get());
  ASSERT_EQ(a->lines().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a->lines()[k].fairlead_body_m, b->lines()[k].fairlead_body_m) << k;
    EXPECT_LT((a->lines()[k].anchor_m - b->lines()[k].anchor_m).norm(), 1e-6) << k;
  }
  // `spread` with explicit body-frame fairleads and anchor headings is the same again.
  const std::string text2 =
      "fowtsim: 1\n"
      "environment: site.yaml\n"
      "platform: design3_platform.yaml\n"
      "simulation: {dt: 0.05, t_end: 1}\n"
      "mooring:\n"
      "  model: quasi_static\n"
      "  seabed_friction: 1.0\n"
      "  line_types: [{name: chain, diameter: 0.097, mass_per_length: 188.18, ea: 8.035e8}]\n"
      "  spread: {fairleads: [[23.5, 40.70319398, -14], [-47, 0, -14], [23.5, -40.70319398, -14]],\n"
      "           headings_deg: [60, 180, 300], anchor_radius: 837.6, type: chain, length: 835.35}\n";
  const io::LoadedCase given = io::load_case_text(text2, kStudy + "given.yaml");
  auto m3 = mooring_of(given);
  const auto* g3 = dynamic_cast<const mooring::QuasiStaticMooring*>(m3.get());
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT((g3->lines()[k].fairlead_body_m - b->lines()[k].fairlead_body_m).norm(), 1e-7) << k;
    EXPECT_LT((g3->lines()[k].anchor_m - b->lines()[k].anchor_m).norm(), 1e-9) << k;
  }
}

// Pretension at rest at the site: the platform risen by the tide (heave +3.5 m), each line from its
// fairlead (14 m below the SWL: z = -10.5 m) to its anchor (z = -200 m), against the elastic
// catenary with seabed friction in closed form (Jonkman 2007, NREL/TP-500-41958, eq. C-2; solved in
// tests/support/catenary_closed_form.hpp). Chain of the NAUTILUS-10 MoorDyn deck: 188.18 kg/m in
// air, D 0.097 m (w = (188.18 - 1025 pi 0.097^2 / 4) g in water), EA 8.035e8 N, L 835.35 m, Cb 1.0.
TEST(HeavePlateSite, PretensionMatchesClosedFormCatenary) {
  for (const Design& d : kDesigns) {
    SCOPED_TRACE("design " + std::to_string(d.k));
    const io::LoadedCase c = io::load_case(kStudy + "design" + std::to_string(d.k) + "_parked.yaml");
    auto m = mooring_of(c);
    RigidMotion rest;
    rest.position_m.z() = kTide;
    (void)m->loads(0.0, rest);
    const double w = (188.18 - 1025.0 * kPi * 0.097 * 0.097 / 4.0) * 9.80665;
    const double rf = 41.0 + 0.5 * d.column_diameter_m;
    const fowt::test::CatenaryHV ref =
        fowt::test::solve_catenary(835.35, w, 8.035e8, 1.0, 837.6 - rf, 200.0 - 14.0 + kTide, 1e6, w * 400.0);
    ASSERT_TRUE(ref.converged);
    std::printf("design %d: fairlead radius %.2f m, pretension %.1f kN (closed form %.1f kN), vertical %.1f kN\n", d.k, rf,
                m->tensions()[0].fairlead_N / 1e3, ref.tension() / 1e3, ref.V / 1e3);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(m->tensions()[k].fairlead_N, ref.tension(), 1e-6 * ref.tension()) << k;
    // The tide tightens the lines: at rest without it the same line holds less.
    const fowt::test::CatenaryHV no_tide =
        fowt::test::solve_catenary(835.35, w, 8.035e8, 1.0, 837.6 - rf, 200.0 - 14.0, 1e6, w * 400.0);
    EXPECT_LT(no_tide.tension(), ref.tension());
  }
}

// Each design floats at the tide: the generator solved its draft for rho V = platform + payload
// (payload = tower + RNA + the three lines' vertical pull at rest at the site, design*_platform.yaml),
// so the coupled static equilibrium of the parked turbine (mooring, tide, current, the parked rotor's
// drag) must put the SWL on the hull's own waterline: heave = the tide within 5 mm (rho g A_wp x 5 mm
// is about 20 kN, 2 t, of 14,710 t). Also prints each design's draft and freeboard.
TEST(HeavePlateSite, EachDesignFloatsAtTheTide) {
  for (const Design& d : kDesigns) {
    SCOPED_TRACE("design " + std::to_string(d.k));
    const io::LoadedCase c = io::load_case(kStudy + "design" + std::to_string(d.k) + "_parked.yaml",
                                           {"simulation.t_end=1", "environment.waves=[]"});
    double keel = 0.0, top = -1e9;
    for (const auto& mb : c.system.hull.members) {
      keel = std::min({keel, mb.end_a_m.z(), mb.end_b_m.z()});
      if (mb.name.rfind("Upper Column", 0) == 0) top = std::max({top, mb.end_a_m.z(), mb.end_b_m.z()});
    }
    analysis::Simulation sim(c.system);
    ASSERT_TRUE(sim.equilibrium().has_value());
    const VecX& q = *sim.equilibrium();
    const Vec3 euler = euler_from_rotation(Eigen::Quaterniond(q(3), q(4), q(5), q(6)).normalized().toRotationMatrix());
    std::printf("design %d: draft %.3f m, freeboard %.3f m; parked equilibrium surge %.3f m, heave %.4f m, pitch %.3f deg\n",
                d.k, -keel, top, q(0), q(2), euler(1) * 180.0 / kPi);
    EXPECT_NEAR(q(2), kTide, 0.005);
    EXPECT_LT(std::abs(euler(1)) * 180.0 / kPi, 1.0);
  }
}

// Bad references to the semi's fairleads: file, line and key path, and what was expected.
TEST(HeavePlateSite, BadFairleadReferences) {
  const std::string head =
      "fowtsim: 1\n"                                                      // 1
      "environment: site.yaml\n"                                          // 2
      "simulation: {dt: 0.05, t_end: 1}\n";                               // 3
  const std::string types =
      "  model: quasi_static\n"                                           // 6
      "  line_types: [{name: chain, diameter: 0.097, mass_per_length: 188.18, ea: 8.035e8}]\n";  // 7
  // A hand-written hull has no generated fairleads.
  std::string e = load_error(head + "platform: ../oc4/oc4_platform.yaml\nmooring:\n" + types +
                                 "  spread: {fairleads: semi, anchor_radius: 837.6, type: chain, length: 835.35}\n",
                             "bad1.yaml");
  EXPECT_NE(e.find("bad1.yaml:8: mooring.spread.fairleads: refers to the fairleads of platform.semi, but the platform is not a `semi`"),
            std::string::npos) << e;
  // A semi without `fairleads`.
  const std::string semi_no_fairleads =
      "platform:\n"                                                       // 4
      "  semi:\n"                                                         // 5
      "    offset_columns: {radius: 41, diameter: 12, height: 30, draft: equilibrium, base: {diameter: 30, height_fraction: 0.07}}\n"
      "    centre_column: {diameter: 8.2}\n"                              // 7
      "    mass: {total: 1.3153902e7, cog_above_keel: 10.632, radii_of_gyration: [30, 30, 40], payload: 1845464}\n";  // 8
  e = load_error(head + semi_no_fairleads + "mooring:\n" + types +
                     "  spread: {fairleads: semi, anchor_radius: 837.6, type: chain, length: 835.35}\n",
                 "bad3.yaml");
  EXPECT_NE(e.find("bad3.yaml:12: mooring.spread.fairleads: platform.semi has no fairleads: add `fairleads: {z: ...}`"),
            std::string::npos) << e;
  // Fairlead 4 of three; a heading list of the wrong length.
  const std::string semi = semi_no_fairleads + "    fairleads: {z: -14}\n";  // 9
  e = load_error(head + semi + "mooring:\n" + types +                          // 10-12
                     "  lines:\n"                                                          // 13
                     "    - {type: chain, fairlead: {semi: 4}, anchor: [-837.6, 0, -200], length: 835.35}\n",  // 14
                 "bad4.yaml");
  EXPECT_NE(e.find("bad4.yaml:14: mooring.lines[0].fairlead.semi: expected 1 .. 3 (platform.semi's fairleads, column order), got 4"),
            std::string::npos) << e;
  e = load_error(head + semi + "mooring:\n" + types +
                     "  spread: {fairleads: semi, headings_deg: [60, 180], anchor_radius: 837.6, type: chain, length: 835.35}\n",
                 "bad5.yaml");
  EXPECT_NE(e.find("bad5.yaml:13: mooring.spread.headings_deg: expected one anchor heading per fairlead (3), got 2"),
            std::string::npos) << e;
  e = load_error(head + semi + "mooring:\n" + types + "  spread: {fairleads: semi, anchor_radius: 837.6, type: rope, length: 835.35}\n",
                 "bad6.yaml");
  EXPECT_NE(e.find("bad6.yaml:13: mooring.spread.type: unknown line type 'rope'"), std::string::npos) << e;
  // A fairlead height off the columns, with the radius left to the generator.
  e = load_error(head + semi_no_fairleads + "    fairleads: {z: 12}\n", "bad7.yaml");
  EXPECT_NE(e.find("bad7.yaml:9: platform.semi.fairleads.z: z = 12 m is not on the offset columns"), std::string::npos) << e;
}

// The OC4 DeepCwind from platform.semi parameters (cases/oc4/oc4_platform_generated.yaml) with its
// fairleads left to the generator (`fairleads: {z: -14}`, no radius: on the base columns' top edge,
// 28.868 + 24/2 = 40.868 m) and the mooring as a spread reproduce the OC4 MAP deck's lines
// (cases/oc4/oc4_mooring.yaml, data/oc4semi/...MAP.dat: fairleads (20.434, 35.393, -14),
// (-40.868, 0, -14), (20.434, -35.393, -14), anchors 837.6 m out on the same headings) and tensions.
TEST(HeavePlateSite, Oc4SpreadReproducesTheMapDeck) {
  const std::string oc4 = std::string(FOWT_SOURCE_DIR) + "/cases/oc4/";
  const std::string text =
      "fowtsim: 1\n"
      "environment: {water_depth: 200, water_density: 1025, gravity: 9.80665}\n"
      "platform: oc4_platform_generated.yaml\n"
      "simulation: {dt: 0.05, t_end: 1}\n"
      "mooring:\n"
      "  model: quasi_static\n"
      "  seabed_friction: 1.0\n"
      "  line_types: [{name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}]\n"
      "  spread: {fairleads: semi, anchor_radius: 837.6, type: chain, length: 835.35}\n";
  const io::LoadedCase spread = io::load_case_text(text, oc4 + "spread.yaml", {"platform.semi.fairleads={z: -14}"});
  std::string deck_text = text.substr(0, text.find("mooring:")) + "mooring: oc4_mooring.yaml\n";
  const io::LoadedCase deck = io::load_case_text(deck_text, oc4 + "deck.yaml");
  auto ms = mooring_of(spread), md = mooring_of(deck);
  const auto* a = dynamic_cast<const mooring::QuasiStaticMooring*>(ms.get());
  const auto* b = dynamic_cast<const mooring::QuasiStaticMooring*>(md.get());
  ASSERT_EQ(a->lines().size(), 3u);
  ASSERT_EQ(b->lines().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT((a->lines()[k].fairlead_body_m - b->lines()[k].fairlead_body_m).norm(), 1e-3) << k;  // deck rounded to 1 mm
    EXPECT_LT((a->lines()[k].anchor_m - b->lines()[k].anchor_m).norm(), 1e-3) << k;
  }
  const RigidMotion rest;
  (void)ms->loads(0.0, rest);
  (void)md->loads(0.0, rest);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(ms->tensions()[k].fairlead_N, md->tensions()[k].fairlead_N, 1e-4 * md->tensions()[k].fairlead_N) << k;
}
