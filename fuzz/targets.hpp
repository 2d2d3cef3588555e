#pragma once
/// \file The readers a user can hand a file to, as fuzz targets: each takes the bytes of one file and
/// reads them the way fowtsim does (written to a temporary file for the readers that take a path).
/// The libFuzzer harnesses (fuzz/fuzz_*.cpp, `make fuzz`) and the regression test that replays the
/// inputs they found (tests/fuzz/, tests/fuzz_regressions/<target>/) share this table.
///
/// Contract: a target returns (the input was read) or throws fowt::InputError (bad input, exit 2 at
/// the CLI). The case target may also throw fowt::NumericalError (exit 3: a model set-up that failed
/// numerically, a defined outcome). Anything else escaping, a sanitizer report, a crash or a hang is a
/// finding (docs/fuzzing.md).
#include <string>
#include <vector>

namespace fowt::fuzz {

struct Target {
  const char* name;  ///< the harness is fuzz_<name>; its regression inputs tests/fuzz_regressions/<name>/
  const char* what;  ///< the reader, for messages and docs
  void (*feed)(const std::string& bytes);
};

/// Every target, in the order of docs/fuzzing.md.
const std::vector<Target>& targets();

/// The target called `name`; std::invalid_argument if there is none.
const Target& target(const std::string& name);

/// Outcome of feeding one input: read, or refused with an InputError (`message` set).
struct Outcome {
  bool accepted = false;
  std::string message;
};

/// Feeds `bytes` to `t`, catching the exceptions of the contract; any other escapes.
Outcome feed(const Target& t, const std::string& bytes);

}  // namespace fowt::fuzz
