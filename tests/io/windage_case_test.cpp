// `platform.windage` in a case file (docs/case_format.md): a floating column with a deck block in a
// steady wind drifts to the offset F_wind / k of its (linear, AdditionalLoads) mooring stiffness;
// bad input is reported with the key path, as the other sections do.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "aero/windage.hpp"
#include "core/error.hpp"
#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "support/capture_sink.hpp"

using namespace fowt;

namespace {

constexpr double kRho = 1025.0, kD = 10.0, kDraft = 20.0;
const double kMass = kRho * M_PI * kD * kD / 4.0 * kDraft;  // floats at its 20 m draft
constexpr double kK = 1.0e5;  // surge stiffness [N/m]

std::string column_case(const std::string& windage) {
  return "fowtsim: 1\n"
         "environment: {water_depth: 200, water_density: 1025, gravity: 9.80665}\n"
         "wind: {type: steady, speed_mps: 20, reference_height_m: 10, shear_exponent: 0}\n"
         "platform:\n"
         "  masses: [{name: body, mass: " + std::to_string(kMass) + ", cog: [0, 0, -15], inertia: [1e9, 1e9, 1e9]}]\n"
         "  hull:\n"
         "    members:\n"
         "      - {name: col, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 10, cd: 0.0, ca: 0.0}\n"
         "  additional:\n"
         "    stiffness: [[1e5, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "                [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]\n"
         "    damping: [[8e5, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "              [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0]]\n" +
         windage +
         "simulation: {dt: 0.1, t_end: 200, dofs: [surge]}\n"
         "outputs: {channels: [Time, PtfmSurge, PtfmWndFxi, PtfmWndMyi]}\n";
}

double mean_after(const test::CaptureSink& s, std::size_t col, double t0) {
  double sum = 0.0;
  int n = 0;
  for (const auto& r : s.rows)
    if (r[0] >= t0) {
      sum += r[col];
      ++n;
    }
  return sum / n;
}

std::string input_error(const std::string& windage) {
  try {
    io::load_case_text(column_case(windage), "column.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

// (f) Steady 20 m/s, uniform above the SWL (shear 0), C_h off:
//   deck block A_x = 500 m^2, C_s = 1.0 (MODU: deck house / large flat surface):
//     F = 0.5 * 1.225 * 1.0 * 500 * 20^2 = 122,500 N;
//   the column's dry 10 m from `from_hull`, D = 10 m, C_s = 0.5 (MODU: cylindrical shapes):
//     F = 0.5 * 1.225 * 0.5 * 10 * 10 * 400 = 12,250 N;
//   total 134,750 N; mean offset F / k = 134,750 / 1e5 = 1.3475 m (a linear spring, the platform
//   at rest there so the relative velocity is the wind's).
TEST(WindageCase, SteadyWindDriftsToForceOverStiffness) {
  const io::LoadedCase c = io::load_case_text(
      column_case("  windage:\n"
                  "    height_coefficient: none\n"
                  "    from_hull: {shape_coefficient: 0.5}\n"
                  "    items:\n"
                  "      - {name: deck, type: block, centre: [0, 0, 15], area: [500, 500, 100], shape_coefficient: 1.0}\n"),
      "column.yaml");
  ASSERT_TRUE(c.system.windage.has_value());
  ASSERT_EQ(c.system.windage->items.size(), 2u);  // the deck and the hull's one member
  analysis::Simulation sim(c.system);
  test::CaptureSink sink;
  sim.run(sink);
  const double F = 122500.0 + 12250.0;
  EXPECT_NEAR(mean_after(sink, 2, 150.0), F, 1e-4 * F);
  EXPECT_NEAR(mean_after(sink, 1, 150.0), F / kK, 1e-4 * F / kK);
  // Moment about the reference point (z = 0): 122,500 x 15 m + 12,250 x 5 m = 1,898,750 N m.
  EXPECT_NEAR(mean_after(sink, 3, 150.0), 122500.0 * 15.0 + 12250.0 * 5.0, 1e-4 * 1.89875e6);
}

// With the MODU height coefficient (default): the deck centre at 15 m < 15.3 m keeps C_h = 1.00,
// the column's dry part too: the same force. A deck at 20 m gets 1.10 (MODU Code 3.2).
TEST(WindageCase, ModuHeightCoefficientIsTheDefault) {
  const io::LoadedCase c = io::load_case_text(
      column_case("  windage:\n"
                  "    items:\n"
                  "      - {name: deck, type: block, centre: [0, 0, 20], area: [500, 500, 100], shape_coefficient: 1.0}\n"),
      "column.yaml");
  analysis::Simulation sim(c.system);
  test::CaptureSink sink;
  sim.run(sink);
  const double F = 1.10 * 122500.0;
  EXPECT_NEAR(mean_after(sink, 2, 150.0), F, 1e-4 * F);
  EXPECT_NEAR(mean_after(sink, 1, 150.0), F / kK, 1e-4 * F / kK);
}

// (g) Bad input: every problem at once, each with its key path.
TEST(WindageCase, BadInputNamesTheKeyPath) {
  const std::string m = input_error(
      "  windage:\n"
      "    height_coefficient: api\n"
      "    items:\n"
      "      - {name: leg, type: cylinder, end_a: [0, 0, 0], end_b: [0, 0, 10], diameter: -2, shape_coefficient: 0.5}\n"
      "      - {name: deck, type: block, centre: [0, 0, 15], area: [500, -1, 0], shape_coefficient: 0}\n"
      "      - {name: mast, type: cylnder, end_a: [0, 0, 0], end_b: [0, 0, 10], diameter: 1, shape_coefficient: 1}\n"
      "      - {name: crane, type: block, centre: [0, 0, 15], area: [5, 5, 5], diameter: 3, shape_coefficient: 1.5}\n");
  EXPECT_NE(m.find("platform.windage.height_coefficient: unknown value 'api'"), std::string::npos) << m;
  EXPECT_NE(m.find("platform.windage.items[0].diameter: must be > 0, got -2"), std::string::npos) << m;
  EXPECT_NE(m.find("platform.windage.items[1].area: must be >= 0"), std::string::npos) << m;
  EXPECT_NE(m.find("platform.windage.items[1].shape_coefficient: must be > 0, got 0"), std::string::npos) << m;
  EXPECT_NE(m.find("platform.windage.items[2].type: unknown value 'cylnder'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'cylinder'?"), std::string::npos) << m;
  EXPECT_NE(m.find("platform.windage.items[3].diameter: unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("column.yaml:"), std::string::npos) << m;  // file and line
  // An unknown key of the windage mapping, with the closest suggested.
  const std::string k = input_error("  windage:\n    air_densty: 1.2\n    from_hull: {shape_coefficient: 0.5}\n");
  EXPECT_NE(k.find("platform.windage.air_densty: unknown key (did you mean 'air_density'?)"), std::string::npos) << k;
  // from_hull needs its shape coefficient.
  const std::string h = input_error("  windage:\n    from_hull: {}\n");
  EXPECT_NE(h.find("platform.windage.from_hull.shape_coefficient: missing"), std::string::npos) << h;
}

// The case cases/twin_hull/seakeeping/wind_ss5.yaml: its inline platform is the shared
// twin_hull_platform.yaml's (masses and hull), and its windage at rest gives the figures of its
// comment: q = 1/2 1.225 20^2 = 245 Pa; columns 4 x 245 x 1.0 x 13 x 10.7 = 136,318 N; deck
// 245 x 536 = 131,320 N; deck houses 245 x 1.1 x 1.10 x 300 = 88,935 N (MODU C_h 1.10 at 23.7 m).
TEST(WindageCase, TwinHullWindCaseMatchesItsPlatformAndComment) {
  const std::string dir = std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/";
  const io::LoadedCase w = io::load_case(dir + "seakeeping/wind_ss5.yaml");
  const io::LoadedCase p = io::load_case(dir + "irregular_ittc_ss5.yaml");
  ASSERT_EQ(w.system.masses.size(), p.system.masses.size());
  for (std::size_t i = 0; i < p.system.masses.size(); ++i) {
    EXPECT_EQ(w.system.masses[i].mass_kg, p.system.masses[i].mass_kg);
    EXPECT_EQ(w.system.masses[i].cog_m, p.system.masses[i].cog_m);
    EXPECT_EQ(w.system.masses[i].inertia_kgm2, p.system.masses[i].inertia_kgm2);
  }
  ASSERT_EQ(w.system.hull.members.size(), p.system.hull.members.size());
  for (std::size_t i = 0; i < p.system.hull.members.size(); ++i) {
    const auto &a = w.system.hull.members[i], &b = p.system.hull.members[i];
    EXPECT_EQ(a.end_a_m, b.end_a_m);
    EXPECT_EQ(a.end_b_m, b.end_b_m);
    EXPECT_EQ(a.width_m, b.width_m);
    EXPECT_EQ(a.height_m, b.height_m);
    EXPECT_EQ(a.cd, b.cd);
    EXPECT_EQ(a.ca, b.ca);
    EXPECT_EQ(a.ca_z, b.ca_z);
    EXPECT_EQ(a.cd_z, b.cd_z);
  }
  ASSERT_TRUE(w.system.windage.has_value());
  const aero::Windage wind(*w.system.windage);
  const auto field = aero::has_wind(w.system.wind) ? aero::make_wind(w.system.wind) : nullptr;
  const Wrench f = wind.loads(0.0, RigidMotion{}, field.get());
  const double fy = 136318.0 + 131320.0 + 88935.0;
  EXPECT_NEAR(f.force_N.y(), fy, 1e-5 * fy);
  EXPECT_NEAR(f.force_N.x(), 0.0, 1e-6 * fy);
  // Heeling moment about the SWL: 136,318 x 5.35 + 131,320 x 14.7 + 88,935 x 23.7 = 4.7739e6 N m (Mx < 0).
  const double mx = 136318.0 * 5.35 + 131320.0 * 14.7 + 88935.0 * 23.7;
  EXPECT_NEAR(f.moment_Nm.x(), -mx, 1e-5 * mx);
}
