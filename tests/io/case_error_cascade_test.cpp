// One mistake, one message (issue #21 item 6): a misspelt key is not also reported missing under
// its right name; a kind (`type:`) given wrongly does not report the keys of the kind the reader
// fell back to; a value set by `--set` is blamed on the --set argument, not on a line of the file.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/case_file.hpp"

using namespace fowt;

namespace {

const std::string kDecay = "fowtsim: 1\n"
                           "environment: {water_depth: 200, water_density: 1025, gravity: 9.80665}\n"
                           "platform:\n"
                           "  masses: [{name: m, mass: 1.0e6, cog: [0, 0, -5], inertia: [1e8, 1e8, 1e8]}]\n"
                           "  hull:\n"
                           "    members: [{name: c, end_a: [0, 0, -10], end_b: [0, 0, 5], diameter: 10, cd: 0.6, ca: 1}]\n"
                           "simulation: {dt: 0.05, t_end: 10}\n";

/// The messages of the input error of `text` (one per line after the first), or {} if it reads.
std::vector<std::string> messages(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)io::load_case_text(text, "case.yaml", overrides);
  } catch (const InputError& e) {
    std::vector<std::string> out;
    std::string s = e.what();
    std::size_t p = 0;
    while (p <= s.size()) {
      const std::size_t q = s.find('\n', p);
      const std::string line = s.substr(p, q == std::string::npos ? std::string::npos : q - p);
      if (!line.empty()) out.push_back(line);
      if (q == std::string::npos) break;
      p = q + 1;
    }
    return out;
  }
  return {};
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

std::string all(const std::vector<std::string>& m) {
  std::string s;
  for (const auto& l : m) s += l + "\n";
  return s;
}

}  // namespace

TEST(CaseErrorCascade, TheCaseReads) { EXPECT_TRUE(messages(kDecay).empty()) << all(messages(kDecay)); }

TEST(CaseErrorCascade, AMisspeltRequiredKeyIsOneMessage) {
  const auto m = messages(replaced(kDecay, "water_depth: 200", "water_depht: 200"));
  ASSERT_EQ(m.size(), 1u) << all(m);
  EXPECT_NE(m[0].find("case.yaml:2: environment.water_depht: unknown key (did you mean 'water_depth'?)"), std::string::npos) << m[0];
  const auto d = messages(replaced(kDecay, "dt: 0.05", "dtt: 0.05"));
  ASSERT_EQ(d.size(), 1u) << all(d);
  EXPECT_NE(d[0].find("simulation.dtt: unknown key (did you mean 'dt'?)"), std::string::npos) << d[0];
}

TEST(CaseErrorCascade, TheRightKeyStillCountsWhenBothAreGiven) {
  // `dt` given and a stray `dtt`: the stray key is the one error; dt itself is still checked.
  const auto m = messages(replaced(kDecay, "dt: 0.05", "dt: -1, dtt: 0.05"));
  ASSERT_EQ(m.size(), 2u) << all(m);
  EXPECT_NE(all(m).find("simulation.dt: must be > 0"), std::string::npos) << all(m);
}

TEST(CaseErrorCascade, AWrongKindIsOneMessage) {
  const std::string waves = replaced(kDecay, "gravity: 9.80665}",
                                     "gravity: 9.80665, waves: [{type: jonswapp, hs: 6, tp: 10, cutoff_hz: [0.03, 0.35]}]}");
  const auto m = messages(waves);
  ASSERT_EQ(m.size(), 1u) << all(m);
  EXPECT_NE(m[0].find("environment.waves[0].type: unknown value 'jonswapp'"), std::string::npos) << m[0];
  EXPECT_NE(m[0].find("did you mean 'jonswap'?"), std::string::npos) << m[0];
  // Every problem of the file is still reported: a second, unrelated mistake is its own message.
  const auto two = messages(replaced(waves, "t_end: 10", "t_end: -10"));
  EXPECT_EQ(two.size(), 2u) << all(two);
}

TEST(CaseErrorCascade, SetMistakesBlameTheSetArgument) {
  const auto m = messages(kDecay, {"simulation.dt=-3"});
  ASSERT_EQ(m.size(), 1u) << all(m);
  EXPECT_EQ(m[0], "--set simulation.dt=-3: simulation.dt: must be > 0, got -3") << m[0];
  const auto u = messages(kDecay, {"simulation.dtt=3"});
  ASSERT_EQ(u.size(), 1u) << all(u);
  EXPECT_EQ(u[0], "--set simulation.dtt=3: simulation.dtt: unknown key (did you mean 'dt'?)") << u[0];
  // Into a list, by index (key path syntax as in messages: members[0]).
  const auto l = messages(kDecay, {"platform.hull.members.0.cd=x"});
  ASSERT_EQ(l.size(), 1u) << all(l);
  EXPECT_EQ(l[0].rfind("--set platform.hull.members.0.cd=x: platform.hull.members[0].cd: expected a number", 0), 0u) << l[0];
  // A mistake in the file itself keeps its line.
  const auto f = messages(replaced(kDecay, "t_end: 10", "t_end: -10"), {"simulation.dt=0.1"});
  ASSERT_EQ(f.size(), 1u) << all(f);
  EXPECT_EQ(f[0].rfind("case.yaml:7: simulation.t_end", 0), 0u) << f[0];
}
