// The inputs the fuzzers found (tests/fuzz_regressions/<target>/, docs/fuzzing.md) replayed in every
// build, gcc's too: each must be read or refused with an InputError (the contract of fuzz/targets.hpp);
// a crash, a sanitizer report or another exception type is the fault coming back.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz/targets.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(FOWT_SOURCE_DIR) / "tests/fuzz_regressions";

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> v;
  if (fs::is_directory(kRegressions / target))
    for (const auto& e : fs::directory_iterator(kRegressions / target))
      if (e.is_regular_file() && e.path().filename() != "README.md") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

class FuzzRegression : public testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, EveryInputReadOrRefusedWithInputError) {
  const fowt::fuzz::Target& t = fowt::fuzz::target(GetParam());
  for (const fs::path& p : inputs(t.name)) {
    SCOPED_TRACE(p.string());
    try {
      const fowt::fuzz::Outcome o = fowt::fuzz::feed(t, slurp(p));
      // A refusal names what is wrong (the message is the user's only guide).
      if (!o.accepted) EXPECT_FALSE(o.message.empty());
    } catch (const std::exception& e) {
      ADD_FAILURE() << t.what << ": " << typeid(e).name() << " escaped: " << e.what();
    }
  }
}

std::vector<std::string> names() {
  std::vector<std::string> n;
  for (const auto& t : fowt::fuzz::targets()) n.push_back(t.name);
  return n;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegression, testing::ValuesIn(names()),
                         [](const testing::TestParamInfo<std::string>& i) { return i.param; });

// Every target has its harness fuzz/fuzz_<name>.cpp, every harness a target, and every folder of
// regression inputs a target: none is left unfuzzed or unreplayed by a renaming.
TEST(FuzzTargets, HarnessesAndRegressionFoldersMatchTheTable) {
  std::set<std::string> table, harnesses;
  for (const auto& t : fowt::fuzz::targets()) table.insert(t.name);
  for (const auto& e : fs::directory_iterator(fs::path(FOWT_SOURCE_DIR) / "fuzz")) {
    const std::string f = e.path().filename().string();
    if (f.rfind("fuzz_", 0) == 0 && e.path().extension() == ".cpp") harnesses.insert(f.substr(5, f.size() - 9));
  }
  EXPECT_EQ(table, harnesses);
  for (const auto& e : fs::directory_iterator(kRegressions))
    if (e.is_directory()) EXPECT_TRUE(table.count(e.path().filename().string())) << e.path();
}

}  // namespace
