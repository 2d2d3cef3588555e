// libFuzzer harness: checkpoint files of run --restart (read_checkpoint).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(checkpoint)
