// The faults the fuzzers found (fuzz/, docs/fuzzing.md) and those of issue #25 confirmed on the
// readers, each with the message it now gives. Each assertion failed before its fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/turbsim_bts.hpp"

namespace {

const std::string kRegressions = std::string(FOWT_SOURCE_DIR) + "/tests/fuzz_regressions/";

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const fowt::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// Issue #25: "deep YAML nesting gives 'bad file'" (yaml-cpp 0.7's message for its depth limit).
TEST(FuzzFindings, DeepYamlNestingIsSaidPlainlyWithFileAndLine) {
  const std::string text = "fowtsim: 1\nenvironment: " + std::string(3000, '[') + "\n";
  const std::string m = input_error([&] { fowt::io::load_case_text(text, "deep.yaml"); });
  // yaml-cpp's limit is 500 levels (yaml-cpp 0.7, singledocparser); the line is where its scanner
  // stopped (here the end of the text, line 3).
  EXPECT_EQ(m.rfind("deep.yaml:", 0), 0u) << m;
  EXPECT_NE(m.find(": not valid YAML: nested 500 levels deep"), std::string::npos) << m;
  EXPECT_NE(m.find("past the YAML reader's limit"), std::string::npos) << m;
  EXPECT_EQ(m.find("bad file"), std::string::npos) << m;
}

// fuzz_turbsim_bts: a header whose sizes multiply past 2^64 bytes; the message converted the
// expected size to an integer (UBSan: "outside the range of representable values").
TEST(FuzzFindings, BtsSizePastEveryIntegerIsNamedInTheMessage) {
  const std::string p = kRegressions + "turbsim_bts/size_past_every_integer.bts";
  const std::string m = input_error([&] { fowt::io::read_turbsim_bts(p); });
  // nt = nz = ny = n_tower = 2^31 - 1: 2 bytes x 3 components x nt (nz ny + n_tower) = 5.942e28 bytes
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
  EXPECT_NE(m.find("expected 5.942e+28 ("), std::string::npos) << m;
}

// A slope of 1e-38 (a float denormal away from zero) makes every speed infinite in single precision:
// read before as a field of infinite winds.
TEST(FuzzFindings, BtsScalingGivingInfiniteSpeedsIsRefused) {
  const std::string p = kRegressions + "turbsim_bts/speed_past_float.bts";
  const std::string m = input_error([&] { fowt::io::read_turbsim_bts(p); });
  EXPECT_NE(m.find("scaling of component 1"), std::string::npos) << m;
  EXPECT_NE(m.find("single precision"), std::string::npos) << m;
}

}  // namespace
