// libFuzzer harness: TurbSim input .inp (read_turbsim_input, fowtsim turbulence).
// Build and run: make fuzz-short / make fuzz (docs/fuzzing.md); the reader call is in fuzz/targets.cpp.
#include "fuzz/harness.hpp"

FOWT_FUZZ_HARNESS(turbsim_input)
