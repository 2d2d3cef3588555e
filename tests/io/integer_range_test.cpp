// Integers of a case file read exactly and within their type's range (issue #25): a seed of 2^53 + 1
// is that seed, not 2^53's sea; 2^64 is no seed at all (it was seed 0's); a decimation of 2^32, or
// 2^32 + 20 elements, is an error at its line and key path, not a count wrapped round to 0 or 20.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "io/case_file.hpp"

namespace {

/// One column, one mass, three chains (tests/apps/bad_input_test.cpp's baseline); `sim` and
/// `out` replace the simulation and outputs sections, `lines` the mooring's.
std::string case_text(const std::string& sim_extra, const std::string& out_extra = "",
                      const std::string& mooring = "") {
  const std::string quasi_static =
      "mooring:\n"
      "  model: quasi_static\n"
      "  line_types:\n"
      "    - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}\n"
      "  lines:\n"
      "    - {name: line1, type: chain, anchor: [400, 0, -100], fairlead: [5, 0, -14], length: 420}\n"
      "    - {name: line2, type: chain, anchor: [-200, 346.41, -100], fairlead: [-2.5, 4.33, -14], length: 420}\n"
      "    - {name: line3, type: chain, anchor: [-200, -346.41, -100], fairlead: [-2.5, -4.33, -14], length: 420}\n";
  return "fowtsim: 1\n"
         "environment:\n"
         "  water_depth: 100\n"
         "  waves:\n"
         "    - {type: jonswap, hs: 2, tp: 10, direction_deg: 0, cutoff_hz: [0.03, 0.35]}\n"
         "platform:\n"
         "  masses:\n"
         "    - {name: body, mass: 1.61e6, cog: [0, 0, -12], inertia: [1.3e8, 1.3e8, 2.0e7]}\n"
         "  hull:\n"
         "    members:\n"
         "      - {name: column, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 10, cd: 0.6, ca: 1.0}\n" +
         (mooring.empty() ? quasi_static : mooring) +
         "simulation:\n"
         "  dt: 0.1\n"
         "  t_end: 10\n" +
         sim_extra + "outputs:\n  channels: [Time, PtfmHeave]\n" + out_extra;
}

std::string error_of(const std::string& text) {
  try {
    fowt::io::load_case_text(text, "int.yaml");
  } catch (const fowt::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IntegerRange, SeedIsReadExactlyOverTheWholeUnsignedRange) {
  EXPECT_EQ(fowt::io::load_case_text(case_text("  seed: 9007199254740993\n"), "int.yaml").system.wave_discretisation.seed,
            9007199254740993ULL);  // 2^53 + 1: a double would make it 2^53
  EXPECT_EQ(fowt::io::load_case_text(case_text("  seed: 18446744073709551615\n"), "int.yaml").system.wave_discretisation.seed,
            18446744073709551615ULL);  // 2^64 - 1
  EXPECT_EQ(fowt::io::load_case_text(case_text("  seed: 42\n"), "int.yaml").system.wave_discretisation.seed, 42u);
  const std::string e = error_of(case_text("  seed: 18446744073709551616\n"));  // 2^64
  EXPECT_NE(e.find("int.yaml:23: simulation.seed: '18446744073709551616' is out of range"), std::string::npos) << e;
  EXPECT_NE(error_of(case_text("  seed: -1\n")).find("simulation.seed"), std::string::npos);
  EXPECT_NE(error_of(case_text("  seed: 1.5\n")).find("simulation.seed: expected an integer, got '1.5'"), std::string::npos);
  EXPECT_NE(error_of(case_text("  seed: 1e300\n")).find("simulation.seed"), std::string::npos);
}

TEST(IntegerRange, CountsPastTheRangeOfAnIntAreErrorsAtTheirLine) {
  std::string e = error_of(case_text("", "  decimation: 4294967296\n"));
  EXPECT_NE(e.find("int.yaml:25: outputs.decimation: '4294967296' is out of range: expected an integer in"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("must be >= 1"), std::string::npos) << e;  // one message for one fault
  e = error_of(case_text("  integrator: {type: hht, max_newton_iters: 4294967297}\n"));
  EXPECT_NE(e.find("int.yaml:23: simulation.integrator.max_newton_iters: '4294967297' is out of range"), std::string::npos) << e;
  // A lumped-mass segment of 2^32 + 20 elements.
  const std::string lumped =
      "mooring:\n"
      "  model: lumped_mass\n"
      "  line_types:\n"
      "    - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}\n"
      "  lines:\n"
      "    - {name: line1, anchor: [400, 0, -100], fairlead: [5, 0, -14],\n"
      "       segments: [{type: chain, length: 420, n_elements: 4294967316}]}\n";
  e = error_of(case_text("", "", lumped));
  EXPECT_NE(e.find("int.yaml:18: mooring.lines[0].segments[0].n_elements: '4294967316' is out of range"), std::string::npos)
      << e;
  EXPECT_EQ(e.find("expected an integer >= 1"), std::string::npos) << e;
}

TEST(IntegerRange, TowerElementsPastTheRangeOfAnInt) {
  // n_elements 2^32 + 20 became 20 and passed the 1 .. 1000 check.
  try {
    fowt::io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/oc4_5mw/free_decay_heave.yaml",
                        {"tower.n_elements=4294967316"});
    FAIL() << "accepted n_elements = 4294967316";
  } catch (const fowt::InputError& e) {
    const std::string m = e.what();
    // A value given by --set is blamed on the argument (issue #21 item 6), not on a line of tower_oc4.yaml.
    EXPECT_EQ(m.rfind("--set tower.n_elements=4294967316: ", 0), 0u) << m;
    EXPECT_NE(m.find(": tower.n_elements: '4294967316' is out of range"), std::string::npos) << m;
  }
}
