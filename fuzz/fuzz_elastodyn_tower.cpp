// libFuzzer harness: ElastoDyn tower file (read_elastodyn_tower).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(elastodyn_tower)
