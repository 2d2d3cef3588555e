// libFuzzer harness: TurbSim full-field .bts (read_turbsim_bts).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(turbsim_bts)
