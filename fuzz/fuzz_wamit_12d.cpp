// libFuzzer harness: WAMIT .12d difference-frequency QTF (read_wamit_mean_drift, read_wamit_qtf).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(wamit_12d)
