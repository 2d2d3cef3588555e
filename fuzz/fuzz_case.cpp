// libFuzzer harness: YAML case file (load_case_text: read and validated, as fowtsim check).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(case)
