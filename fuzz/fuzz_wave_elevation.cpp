// libFuzzer harness: wave elevation record (read_elevation_columns, read_elevation_channel).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(wave_elevation)
