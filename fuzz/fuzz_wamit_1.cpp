// libFuzzer harness: WAMIT .1 added mass and damping (read_wamit_radiation).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(wamit_1)
