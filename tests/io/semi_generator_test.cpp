// The parametric semi-submersible (platform.semi, io/semi_generator.hpp): the OC4 DeepCwind semi
// generated from parameters (cases/oc4/oc4_platform_generated.yaml) against the hand-written
// members of cases/oc4/oc4_platform.yaml (issue #9: "reproduces the OC4 case's hydrostatics and
// mass within 0.1 %"), the two mass modes, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "hydro/hull.hpp"
#include "io/case_file.hpp"
#include "io/semi_generator.hpp"
#include "structure/mass_properties.hpp"

using namespace fowt;

namespace {

const std::string kCases = std::string(FOWT_SOURCE_DIR) + "/cases/";
constexpr double kRho = 1025.0, kG = 9.80665;
constexpr double kTol = 1e-3;  // issue #9: 0.1 %

/// A case around a platform file of cases/oc4/ (still water, 200 m, no mooring, no tower).
io::LoadedCase load_oc4_platform(const std::string& platform_file) {
  const std::string text =
      "fowtsim: 1\n"
      "environment: {water_depth: 200, water_density: 1025, gravity: 9.80665}\n"
      "platform: " + platform_file + "\n"
      "simulation: {dt: 0.05, t_end: 1}\n";
  return io::load_case_text(text, kCases + "oc4/semi_generator_test.yaml");
}

void expect_rel(double value, double reference, double tol, const char* what) {
  EXPECT_NEAR(value, reference, tol * std::abs(reference)) << what;
}

structure::MassProperties mass_of(const io::LoadedCase& c) {
  return structure::MassProperties::combine(c.system.masses);
}

}  // namespace

TEST(SemiGenerator, Oc4MembersAsTheHandWrittenDeck) {
  const io::LoadedCase hand = load_oc4_platform("oc4_platform.yaml");
  const io::LoadedCase gen = load_oc4_platform("oc4_platform_generated.yaml");
  const auto& a = hand.system.hull.members;
  const auto& b = gen.system.hull.members;
  ASSERT_EQ(a.size(), b.size());  // 22 members: [HD] main, 3 upper, 3 base, 12 pontoons, 3 braces
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(a[i].name);
    EXPECT_EQ(a[i].name, b[i].name);
    // oc4_platform.yaml copies the joints of [HD], rounded there: 14.43376 for 25/sqrt(3), 2.815 for
    // 3.25 sin 60 = 2.81458, -22.87 for -(50/sqrt(3) - 6) = -22.86751 (the largest, 2.5 mm).
    EXPECT_LT((a[i].end_a_m - b[i].end_a_m).norm(), 3e-3);
    EXPECT_LT((a[i].end_b_m - b[i].end_b_m).norm(), 3e-3);
    EXPECT_DOUBLE_EQ(a[i].diameter_m, b[i].diameter_m);
    EXPECT_DOUBLE_EQ(a[i].cd, b[i].cd);
    EXPECT_DOUBLE_EQ(a[i].ca, b[i].ca);
    EXPECT_DOUBLE_EQ(a[i].end_a.cd_axial, b[i].end_a.cd_axial);
    EXPECT_DOUBLE_EQ(a[i].end_a.ca_axial, b[i].end_a.ca_axial);
    EXPECT_DOUBLE_EQ(a[i].end_b.cd_axial, b[i].end_b.cd_axial);
    EXPECT_DOUBLE_EQ(a[i].strip_length_m, b[i].strip_length_m);
  }
}

TEST(SemiGenerator, Oc4HydrostaticsWithinPointOnePercent) {
  const io::LoadedCase hand = load_oc4_platform("oc4_platform.yaml");
  const io::LoadedCase gen = load_oc4_platform("oc4_platform_generated.yaml");
  const hydro::Hull hh(hand.system.hull, hand.system.sea), hg(gen.system.hull, gen.system.sea);
  const hydro::Hydrostatics sh = hh.hydrostatics(RigidMotion{}), sg = hg.hydrostatics(RigidMotion{});
  const Mat6 kh = hh.linearise(RigidMotion{}).stiffness, kg = hg.linearise(RigidMotion{}).stiffness;
  std::printf("OC4 generated vs hand-written: V %.3f / %.3f m^3 (PtfmVol0 13917)  Awp %.4f / %.4f m^2  "
              "zB %.5f / %.5f m\n  C33 %.6e / %.6e (R14 3.836e6)  C44 %.6e / %.6e  C55 %.6e / %.6e (R14 -3.776e8)\n",
              sg.volume_m3, sh.volume_m3, sg.waterplane_area_m2, sh.waterplane_area_m2, sg.centre_of_buoyancy_m.z(),
              sh.centre_of_buoyancy_m.z(), kg(2, 2), kh(2, 2), kg(3, 3), kh(3, 3), kg(4, 4), kh(4, 4));
  // Reference: the hand-written OC4 hull (cases/oc4/oc4_platform.yaml), same Hull model.
  expect_rel(sg.volume_m3, sh.volume_m3, kTol, "displaced volume (hand-written deck)");
  expect_rel(sg.waterplane_area_m2, sh.waterplane_area_m2, kTol, "waterplane area (hand-written deck)");
  expect_rel(sg.centre_of_buoyancy_m.z(), sh.centre_of_buoyancy_m.z(), kTol, "centre of buoyancy z (hand-written)");
  EXPECT_NEAR(sg.centre_of_buoyancy_m.x(), sh.centre_of_buoyancy_m.x(), kTol * std::abs(sh.centre_of_buoyancy_m.z()));
  EXPECT_NEAR(sg.centre_of_buoyancy_m.y(), sh.centre_of_buoyancy_m.y(), kTol * std::abs(sh.centre_of_buoyancy_m.z()));
  expect_rel(kg(2, 2), kh(2, 2), kTol, "C33 (hand-written deck)");
  expect_rel(kg(3, 3), kh(3, 3), kTol, "C44 (hand-written deck)");
  expect_rel(kg(4, 4), kh(4, 4), kTol, "C55 (hand-written deck)");
  // And the published figures, at the tolerances of tests/io/oc4_case_test.cpp (strip overlaps):
  EXPECT_NEAR(sg.volume_m3, 13917.0, 0.01 * 13917.0);              // HydroDyn PtfmVol0
  EXPECT_NEAR(kg(2, 2), kRho * kG * 3.800615e2, 0.01 * kRho * kG * 3.800615e2);  // WAMIT marin_semi.hst C33
}

TEST(SemiGenerator, Oc4MassWithinPointOnePercent) {
  const structure::MassProperties h = mass_of(load_oc4_platform("oc4_platform.yaml"));
  const structure::MassProperties g = mass_of(load_oc4_platform("oc4_platform_generated.yaml"));
  // References: oc4_platform.yaml and [R14] Table 3-1 (DEFINITION.md): 1.3473e7 kg, cog -13.46 m,
  // Ixx = Iyy 6.827e9 kg m^2, Izz 1.226e10 kg m^2 about the cog.
  expect_rel(g.mass_kg, h.mass_kg, kTol, "mass (hand-written)");
  expect_rel(g.mass_kg, 1.3473e7, kTol, "mass [R14]");
  expect_rel(g.cog_m.z(), h.cog_m.z(), kTol, "cog z (hand-written)");
  expect_rel(g.cog_m.z(), -13.46, kTol, "cog z [R14]");
  for (int k = 0; k < 3; ++k) expect_rel(g.inertia_cog_kgm2(k, k), h.inertia_cog_kgm2(k, k), kTol, "inertia (hand-written)");
  expect_rel(g.inertia_cog_kgm2(0, 0), 6.827e9, kTol, "Ixx [R14]");
  expect_rel(g.inertia_cog_kgm2(1, 1), 6.827e9, kTol, "Iyy [R14]");
  expect_rel(g.inertia_cog_kgm2(2, 2), 1.226e10, kTol, "Izz [R14]");
}

namespace {

/// The OC4 parameters of oc4_platform_generated.yaml, for the pure generator.
io::SemiParameters oc4_parameters() {
  io::SemiParameters p;  // the defaults are OC4's layout and coefficients
  p.draft_m = 20.0;
  p.height_m = 32.0;
  p.centre_height_m = 30.0;
  p.upper_z_m = 10.0;
  p.lower_z_m = -17.0;
  p.brace_inner_z_m = -16.2;
  p.brace_outer_z_m = 9.13;
  p.fairlead_radius_m = 40.868;
  p.fairlead_z_m = -14.0;
  return p;
}

}  // namespace

TEST(SemiGenerator, Oc4FairleadsAsTheMooringDeck) {
  io::SemiParameters p = oc4_parameters();
  p.total_kg = 1.3473e7;
  p.whole = io::SemiMassItem{1.3473e7, -13.46, Vec3(22.51, 22.51, 30.17), Mat3::Zero()};
  p.payload_kg = 7.927e5;  // tower 249,718 + RNA 350,000 + line pull ~1.93e5 kg [R14]
  const io::SemiDesign d = io::generate_semi(p, hydro::SeaEnvironment{});
  ASSERT_TRUE(d.problems.empty());
  ASSERT_EQ(d.fairleads_m.size(), 3u);
  // cases/oc4/oc4_mooring.yaml (MAP deck): line k's fairlead.
  EXPECT_LT((d.fairleads_m[0] - Vec3(20.434, 35.393, -14)).norm(), 1e-3);
  EXPECT_LT((d.fairleads_m[1] - Vec3(-40.868, 0, -14)).norm(), 1e-3);
  EXPECT_LT((d.fairleads_m[2] - Vec3(20.434, -35.393, -14)).norm(), 1e-3);
  // [R14] (DEFINITION.md, consistency check): 13,917 m^3 x 1025 kg/m^3 carries platform + tower +
  // RNA + line pull; the strip hull's 13,919 m^3 likewise, to 0.1 %.
  EXPECT_NEAR(d.imbalance_kg, 0.0, 1e-3 * d.displacement_kg);
  std::printf("OC4 generated: displacement %.5e kg, platform + payload %.5e kg, imbalance %.3e kg\n",
              d.displacement_kg, d.platform_mass_kg + p.payload_kg, d.imbalance_kg);
}

// Fairleads given above the keel are points of the structure: OC4's 6 m above its keel at 20 m draft
// are the MAP deck's (40.868 m, z = -14 m: DEFINITION.md), and at 5 m more draft they are 5 m lower.
TEST(SemiGenerator, FairleadsAboveTheKeelRideWithTheHull) {
  io::SemiParameters p = oc4_parameters();
  p.fairlead_radius_m.reset();  // on the base column's surface at that height: 28.868 + 24 / 2
  p.fairlead_z_m.reset();
  p.fairlead_above_keel_m = 6.0;
  p.total_kg = 1.3473e7;
  p.whole = io::SemiMassItem{1.3473e7, -13.46, Vec3(22.51, 22.51, 30.17), Mat3::Zero()};
  const io::SemiDesign d = io::generate_semi(p, hydro::SeaEnvironment{});
  ASSERT_TRUE(d.problems.empty());
  ASSERT_EQ(d.fairleads_m.size(), 3u);
  EXPECT_LT((d.fairleads_m[1] - Vec3(-40.868, 0, -14)).norm(), 1e-3);
  p.draft_m = 25.0;
  p.height_m = 37.0;  // the same column tops (+12 m)
  const io::SemiDesign deeper = io::generate_semi(p, hydro::SeaEnvironment{});
  ASSERT_EQ(deeper.fairleads_m.size(), 3u);
  EXPECT_NEAR(deeper.fairleads_m[1].z(), -19.0, 1e-12);
}

// Total-mass mode with the draft solved: weight = buoyancy at the solved draft.
TEST(SemiGenerator, TotalMassModeBalancesWeightAndBuoyancy) {
  io::SemiParameters p = oc4_parameters();
  p.draft_m.reset();
  p.upper_z_m.reset();
  p.lower_z_m.reset();
  p.brace_inner_z_m.reset();
  p.brace_outer_z_m.reset();
  p.total_kg = 1.3473e7;
  p.payload_kg = 7.927e5;
  p.structure = io::SemiMassItem{3.85218e6, -8.6588, std::nullopt,
                                 Vec3(2.56193e9, 2.56193e9, 4.24265e9).asDiagonal()};  // ElastoDyn PtfmMass...
  const hydro::SeaEnvironment sea{};
  const io::SemiDesign d = io::generate_semi(p, sea);
  ASSERT_TRUE(d.problems.empty()) << d.problems.front().second;
  // An independent volume: a fresh Hull of the generated members, at rest.
  hydro::HullDefinition def;
  def.members = d.members;
  const double v = hydro::Hull(def, sea).hydrostatics(RigidMotion{}).volume_m3;
  const double weight = *p.total_kg + p.payload_kg;
  std::printf("solved draft %.6f m (OC4 20 m), ballast %.5e kg up to z = %.3f m\n", d.draft_m, d.ballast_kg,
              d.ballast_level_z_m);
  EXPECT_NEAR(kRho * v, weight, 1e-6 * weight);
  EXPECT_NEAR(d.imbalance_kg, 0.0, 1e-6 * weight);
  EXPECT_NEAR(d.platform_mass_kg, *p.total_kg, 1e-9 * weight);
  // The OC4 draft is 20 m for almost this weight (the strip hull's volume differs slightly).
  EXPECT_NEAR(d.draft_m, 20.0, 0.1);
  // Ballast = total - structure, as water in the base columns; 9.6e6 kg is more than their
  // 8.3e6 kg, so it overflows into the upper columns (level above the base tops).
  EXPECT_NEAR(d.ballast_kg, *p.total_kg - 3.85218e6, 1.0);
  EXPECT_GT(d.ballast_level_z_m, -d.draft_m + 6.0);
}

// Ballast from the draft: ballast = rho V(draft) - structure - payload.
TEST(SemiGenerator, BallastFromDraftMode) {
  io::SemiParameters p = oc4_parameters();
  p.payload_kg = 7.927e5;
  p.structure = io::SemiMassItem{3.85218e6, -8.6588, std::nullopt, Vec3(2.56193e9, 2.56193e9, 4.24265e9).asDiagonal()};
  const io::SemiDesign d = io::generate_semi(p, hydro::SeaEnvironment{});
  ASSERT_TRUE(d.problems.empty()) << d.problems.front().second;
  EXPECT_NEAR(d.ballast_kg, d.displacement_kg - 3.85218e6 - 7.927e5, 1.0);
  EXPECT_NEAR(d.imbalance_kg, 0.0, 1e-6 * d.displacement_kg);
  ASSERT_EQ(d.masses.size(), 2u);
  // Ballast cog: V_b = m/rho, base columns full (3 pi 12^2 6 m^3 at z = -17), the rest in the upper
  // columns from z = -14 up to the level.
  const double vb = d.ballast_kg / kRho, vbase = 3 * std::numbers::pi * 144.0 * 6.0, aup = 3 * std::numbers::pi * 36.0;
  const double level = -14.0 + (vb - vbase) / aup;
  EXPECT_NEAR(d.ballast_level_z_m, level, 1e-9);
  EXPECT_NEAR(d.masses[1].cog_m.z(), (vbase * -17.0 + (vb - vbase) * 0.5 * (-14.0 + level)) / vb, 1e-9);
  const auto tot = structure::MassProperties::combine(d.masses);
  std::printf("OC4 steel [ED] + ballast from the draft: %.5e kg, cog %.3f m, I %.4e %.4e %.4e "
              "([R14] 1.3473e7, -13.46, 6.827e9, 1.226e10; the deck's fill differs)\n",
              tot.mass_kg, tot.cog_m.z(), tot.inertia_cog_kgm2(0, 0), tot.inertia_cog_kgm2(1, 1),
              tot.inertia_cog_kgm2(2, 2));
}

// The heave-plate study case solves its draft in the total-mass mode.
TEST(SemiGenerator, HeavePlateStudyDesign1Floats) {
  const io::LoadedCase c = io::load_case(kCases + "heave_plate_study/design1.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const double v = hull.hydrostatics(RigidMotion{}).volume_m3;
  const double m = mass_of(c).mass_kg;
  EXPECT_NEAR(m, 1.471e7, 1.0);  // issue #9: total mass 14,710 t
  EXPECT_NEAR(kRho * v, m, 1e-6 * m);
}

// Every design of the study: the solved draft floats the 14,710 t (printed for the report).
TEST(SemiGenerator, HeavePlateStudyDrafts) {
  for (int k : {1, 2, 3, 5, 6}) {  // design 4 (D 10 m) cannot carry 14,710 t: see the report
    const std::string file = kCases + "heave_plate_study/design" + std::to_string(k) + ".yaml";
    const io::LoadedCase c = io::load_case(file);
    const hydro::Hull hull(c.system.hull, c.system.sea);
    const hydro::Hydrostatics hs = hull.hydrostatics(RigidMotion{});
    const structure::MassProperties m = mass_of(c);
    double keel = 0.0, top = -1e9;
    for (const auto& mb : c.system.hull.members) {
      keel = std::min({keel, mb.end_a_m.z(), mb.end_b_m.z()});
      top = std::max({top, mb.end_a_m.z(), mb.end_b_m.z()});
    }
    const Mat6 K = hull.linearise(RigidMotion{}).stiffness;
    std::printf("design %d: draft %.3f m, freeboard %.3f m, V %.1f m^3, Awp %.2f m^2, zB %.3f m, zG %.3f m, "
                "C33 %.4e N/m, C55 %.4e N m/rad, M %.5e kg, Ixx %.4e, Izz %.4e kg m^2, ballast cog z %.3f m\n",
                k, -keel, top, hs.volume_m3, hs.waterplane_area_m2, hs.centre_of_buoyancy_m.z(), m.cog_m.z(), K(2, 2),
                K(4, 4), m.mass_kg, m.inertia_cog_kgm2(0, 0), m.inertia_cog_kgm2(2, 2),
                c.system.masses.size() > 1 ? c.system.masses[1].cog_m.z() : 0.0);
    EXPECT_NEAR(kRho * hs.volume_m3, m.mass_kg, 1e-6 * m.mass_kg) << file;
  }
}

// ---------------------------------------------------------------------------------------------
// Bad input: rejected with "FILE:LINE: key.path: what was expected".
namespace {

const std::string kSemi =
    "fowtsim: 1\n"                                                                   // 1
    "environment: {water_depth: 200, water_density: 1025, gravity: 9.80665}\n"       // 2
    "simulation: {dt: 0.05, t_end: 1}\n"                                             // 3
    "platform:\n"                                                                    // 4
    "  semi:\n"                                                                      // 5
    "    offset_columns:\n"                                                          // 6
    "      radius: 28.87\n"                                                          // 7
    "      diameter: 12\n"                                                           // 8
    "      draft: 20\n"                                                              // 9
    "      freeboard: 12\n"                                                          // 10
    "      base: {diameter: 24, height: 6}\n"                                        // 11
    "    centre_column: {diameter: 6.5, freeboard: 10}\n"                            // 12
    "    mass: {total: 1.3473e7, cog_z: -13.46, radii_of_gyration: [22.5, 22.5, 30.2]}\n";  // 13

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string input_error(const std::string& text) {
  try {
    io::load_case_text(text, "semi.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

}  // namespace

TEST(SemiGeneratorBadInput, BaselineLoads) {
  const io::LoadedCase c = io::load_case_text(kSemi, "semi.yaml");
  EXPECT_EQ(c.system.hull.members.size(), 22u);
  EXPECT_EQ(c.system.masses.size(), 1u);
}

TEST(SemiGeneratorBadInput, NegativeDiameter) {
  const std::string e = input_error(replaced(kSemi, "diameter: 12\n", "diameter: -12\n"));
  EXPECT_NE(e.find("semi.yaml:8: platform.semi.offset_columns.diameter: must be > 0"), std::string::npos) << e;
  const std::string e2 = input_error(replaced(kSemi, "{diameter: 6.5,", "{diameter: -6.5,"));
  EXPECT_NE(e2.find("semi.yaml:12: platform.semi.centre_column.diameter: must be > 0"), std::string::npos) << e2;
}

TEST(SemiGeneratorBadInput, HeavePlateSmallerThanColumn) {
  const std::string e = input_error(replaced(kSemi, "base: {diameter: 24,", "base: {diameter: 10,"));
  EXPECT_NE(e.find("semi.yaml:11: platform.semi.offset_columns.base.diameter: the base column (heave plate) of 10 m "
                   "is smaller than the offset column (12 m)"),
            std::string::npos)
      << e;
}

TEST(SemiGeneratorBadInput, DraftDeeperThanWaterDepth) {
  std::string t = replaced(kSemi, "draft: 20\n", "draft: 250\n");
  const std::string e = input_error(t);
  EXPECT_NE(e.find("semi.yaml:9: platform.semi.offset_columns.draft: the keel at z = -250 m lies at or below the "
                   "seabed (water depth 200 m)"),
            std::string::npos)
      << e;
}

TEST(SemiGeneratorBadInput, FreeboardNotPositive) {
  const std::string e = input_error(replaced(kSemi, "freeboard: 12\n", "freeboard: 0\n"));
  EXPECT_NE(e.find("semi.yaml:10: platform.semi.offset_columns.freeboard: must be > 0, got 0"), std::string::npos) << e;
  const std::string e2 = input_error(replaced(kSemi, "freeboard: 10}", "freeboard: -1}"));
  EXPECT_NE(e2.find("semi.yaml:12: platform.semi.centre_column.freeboard: must be > 0, got -1"), std::string::npos) << e2;
}

TEST(SemiGeneratorBadInput, MassModesAndTypos) {
  const std::string e = input_error(replaced(kSemi, "total: 1.3473e7,", "totl: 1.3473e7,"));
  EXPECT_NE(e.find("semi.yaml:13: platform.semi.mass.totl"), std::string::npos) << e;   // unknown key, suggestion
  // One mistake, one message (issue #21 item 6): the key meant is not also reported missing.
  EXPECT_EQ(e.find("platform.semi.mass.total: give either total"), std::string::npos) << e;
  const std::string e2 = input_error(replaced(kSemi, "  semi:\n", "  masses: []\n  semi:\n"));
  EXPECT_NE(e2.find("platform.masses: not with platform.semi"), std::string::npos) << e2;
}

TEST(SemiGeneratorBadInput, FairleadHeightGivenTwice) {
  const std::string e = input_error(kSemi + "    fairleads: {z: -14, above_keel: 6}\n");
  EXPECT_NE(e.find("semi.yaml:14: platform.semi.fairleads.above_keel: give the fairleads' height once"), std::string::npos)
      << e;
  // Above the column top (keel -20 m, top +12 m).
  const std::string e2 = input_error(kSemi + "    fairleads: {above_keel: 40}\n");
  EXPECT_NE(e2.find("platform.semi.fairleads.above_keel"), std::string::npos) << e2;
  EXPECT_NE(e2.find("z = 20 m is not on the offset columns"), std::string::npos) << e2;
}

// Heave-plate study design 4 (h 30 m, D 10 m, plate 24 m x 10.5 % h) cannot carry the 14,710 t.
TEST(SemiGeneratorBadInput, PlatformThatSinks) {
  std::string t = replaced(kSemi, "      draft: 20\n      freeboard: 12\n", "      draft: equilibrium\n      height: 30\n");
  t = replaced(t, "radius: 28.87", "radius: 41");
  t = replaced(t, "diameter: 12\n", "diameter: 10\n");
  t = replaced(t, "base: {diameter: 24, height: 6}", "base: {diameter: 24, height_fraction: 0.105}");
  t = replaced(t, "{diameter: 6.5, freeboard: 10}", "{diameter: 8.2}");
  t = replaced(t, "total: 1.3473e7, cog_z: -13.46,", "total: 1.471e7, cog_above_keel: 10,");
  const std::string e = input_error(t);
  EXPECT_NE(e.find("semi.yaml:13: platform.semi.mass.total: the platform and payload (1.471e+07 kg) outweigh the fully "
                   "submerged columns"),
            std::string::npos)
      << e;
}

// Without a centre column: no main column, no Y pontoons, no braces (delta pontoons only).
TEST(SemiGenerator, WithoutCentreColumn) {
  const std::string t = replaced(kSemi, "    centre_column: {diameter: 6.5, freeboard: 10}\n", "");
  const io::LoadedCase c = io::load_case_text(t, "semi.yaml");
  ASSERT_EQ(c.system.hull.members.size(), 12u);  // 3 upper + 3 base columns + 2 x 3 delta pontoons
  EXPECT_EQ(c.system.hull.members.front().name, "Upper Column 1");
  EXPECT_EQ(c.system.hull.members.back().name, "Delta Pontoon, Lower 3");
}
