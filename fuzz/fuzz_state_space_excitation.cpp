// libFuzzer harness: HydroDyn excitation state space .ssexctn (read_state_space_excitation).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(state_space_excitation)
