// libFuzzer harness: WAMIT .3 excitation (read_wamit_excitation).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(wamit_3)
