// The plain-data model is comparable (issue #20 item 1): two readings of one case are equal (no
// address compared: a TurbSim field or an elevation record read twice compares by its values), and
// one value changed anywhere makes them differ.
#include <gtest/gtest.h>

#include <cstdlib>

#include <concepts>
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/system_definition.hpp"
#include "io/case_file.hpp"

namespace fs = std::filesystem;
using fowt::io::load_case;

static_assert(std::equality_comparable<fowt::coupling::SystemDefinition>);

namespace {
std::string at(const std::string& rel) { return (fs::path(FOWT_SOURCE_DIR) / rel).string(); }
}  // namespace

TEST(DefinitionEquality, TwoReadingsOfEveryKindOfCaseAreEqual) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build runs the shorter one-value-changed tests)";
  for (const char* c : {"cases/oc4/free_decay_heave.yaml", "cases/oc4/irregular_jonswap_full_qtf.yaml",
                        "cases/oc4/elevation_record_wavesWN.yaml", "cases/oc4/free_decay_surge_lumped.yaml",
                        "cases/oc4/flood_offset_column.yaml", "cases/oc4_5mw/rated_jonswap.yaml",
                        "cases/oc4_wamit/rated_jonswap.yaml", "cases/nrel5mw_fixed/turbulent_12mps_ntm_b.yaml",
                        "cases/heave_plate_study/design1_parked.yaml", "cases/twin_hull/damage/flood_column_head_seas.yaml",
                        "cases/oc3_spar/rated_jonswap.yaml"}) {
    SCOPED_TRACE(c);
    const auto a = load_case(at(c)), b = load_case(at(c));
    EXPECT_TRUE(a.system == b.system);
  }
}

TEST(DefinitionEquality, OneValueChangedAnywhereDiffers) {
  const std::string c = at("cases/oc4_5mw/rated_jonswap.yaml");
  const auto base = load_case(c);
  for (const char* set : {"platform.hull.members.3.cd=0.7", "environment.waves.0.hs=5.9", "simulation.dt=0.02",
                          "mooring.lines.1.length=836", "wind.speed_mps=11.5", "simulation.seed=7",
                          "outputs.decimation=3", "rotor.air_density=1.2", "rotor.drivetrain.gearbox_ratio=98"}) {
    SCOPED_TRACE(set);
    fowt::io::LoadedCase changed;
    try {
      changed = load_case(c, {set});
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_FALSE(changed.system == base.system);
  }
}
