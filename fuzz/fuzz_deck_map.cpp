// libFuzzer harness: OpenFAST deck: its MAP++ file (the r-test deck 5MW_OC4Semi_Linear).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(deck_map)
