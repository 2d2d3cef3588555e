// The resolved case (`fowtsim check --print`, io/case_resolution.hpp): every shipped case, written
// back as one YAML case and read again, resolves to the same values; a value's origin is its
// FILE:LINE or "default"; data-file paths are rewritten for the folder the resolved case goes to.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/case_resolution.hpp"
#include "support/cli.hpp"

namespace fs = std::filesystem;
using fowt::io::load_case;
using fowt::io::resolved_yaml;
using fowt::io::ResolvedYamlOptions;

namespace {

/// The repository's cases (a YAML file starting with the format key `fowtsim:`).
std::vector<fs::path> shipped_cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(FOWT_SOURCE_DIR) / "cases")) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    std::ifstream f(e.path());
    std::string first;
    while (std::getline(f, first) && (first.empty() || first[0] == '#')) {
    }
    if (first.rfind("fowtsim:", 0) == 0) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> canonical(const std::vector<std::string>& files) {
  std::vector<std::string> out;
  for (const std::string& f : files) out.push_back(fs::weakly_canonical(f).string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(CaseResolution, EveryShippedCaseReadsBackToTheSameValues) {
  const fs::path d = fowt::test::fresh_temp_dir("fowt_resolved");
  fs::create_directories(d);
  ResolvedYamlOptions opt;
  opt.paths_relative_to = d.string();
  opt.origins = false;
  const std::vector<fs::path> cases = shipped_cases();
  ASSERT_GT(cases.size(), 60u);  // 88 at the time of writing
  std::size_t n = 0, n_equal = 0;
  // The sanitizer build reads every fourth case (its purpose is memory errors; the readers are the same).
  const std::size_t stride = std::getenv("FOWT_SANITIZED") ? 4 : 1;
  for (std::size_t k = 0; k < cases.size(); k += stride) {
    const fs::path& c = cases[k];
    SCOPED_TRACE(c.string());
    const fowt::io::LoadedCase a = load_case(c.string());
    const std::string first = resolved_yaml(a.resolved, opt);
    const fs::path again = d / ("n" + std::to_string(n++) + ".yaml");
    std::ofstream(again) << first;
    fowt::io::LoadedCase b;
    try {
      b = load_case(again.string());
    } catch (const fowt::InputError& e) {
      ADD_FAILURE() << "the resolved case does not read back: " << e.what();
      continue;
    }
    EXPECT_EQ(resolved_yaml(b.resolved, opt), first);
    // The model itself: the same values where they are held (the resolved case is one file).
    EXPECT_EQ(b.system.hull.members.size(), a.system.hull.members.size());
    EXPECT_EQ(b.system.sim.dt_s, a.system.sim.dt_s);
    EXPECT_EQ(b.system.sim.t_end_s, a.system.sim.t_end_s);
    EXPECT_EQ(b.system.waves.size(), a.system.waves.size());
    EXPECT_EQ(b.system.out.channels, a.system.out.channels);
    EXPECT_EQ(canonical(b.input_files), canonical(a.input_files));  // the same data files, found from the new folder
    // The whole model, where it names no data file (a file's name is part of its value: spelt from
    // another folder it differs).
    if (a.input_files.empty()) {
      EXPECT_TRUE(b.system == a.system);
      ++n_equal;
    }
  }
  EXPECT_GE(n_equal * stride, 20u);  // 21 of the shipped cases name no data file (every fourth of them read under the sanitizers)
  fs::remove_all(d);
}

TEST(CaseResolution, OriginsAndDefaults) {
  const fs::path c = fs::path(FOWT_SOURCE_DIR) / "cases" / "oc4" / "free_decay_heave.yaml";
  const fowt::io::LoadedCase a = load_case(c.string());
  const std::string y = resolved_yaml(a.resolved, {});
  // Given in the case file (line 16 of cases/oc4/free_decay_heave.yaml: `heave: 3.0`)...
  EXPECT_NE(y.find("heave: 3.0  # " + c.string() + ":16"), std::string::npos) << y.substr(0, 2000);
  // ... in the platform's own file, inlined ...
  EXPECT_NE(y.find("oc4_platform.yaml:"), std::string::npos);
  // ... and the defaults the readers used (docs/case_format.md: newton_tol 1e-4, max_newton_iters 10).
  EXPECT_NE(y.find("newton_tol: 1e-04  # default"), std::string::npos) << y.substr(0, 2000);
  EXPECT_NE(y.find("max_newton_iters: 10  # default"), std::string::npos);
}

TEST(CaseResolution, DataFilePathsFollowTheResolvedCase) {
  fowt::io::Resolution r;
  r.add("rotor.airfoils", YAML::Load("[a.dat, b.dat]"), "x.yaml:3");
  r.add("tower.file", YAML::Node("t.dat"), "x.yaml:4");
  r.mark_path(r.find_text("rotor", "b.dat"), "/data/turbine/Airfoils/b.dat");
  r.mark_path(r.find_text("tower", "t.dat"), "/data/turbine/t.dat");
  ResolvedYamlOptions opt;
  opt.paths_relative_to = "/data/cases";
  opt.origins = false;
  const std::string y = resolved_yaml(r, opt);
  EXPECT_NE(y.find("airfoils: [a.dat, ../turbine/Airfoils/b.dat]"), std::string::npos) << y;
  EXPECT_NE(y.find("file: ../turbine/t.dat"), std::string::npos) << y;
}
