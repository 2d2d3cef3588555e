// libFuzzer harness: WAMIT .hst hydrostatics (read_wamit_hydrostatics).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(wamit_hst)
