#pragma once
/// \file TurbSim input files (.inp, TurbSim v2) mapped onto fowtsim's turbulence generator
/// (aero/veers_generator.hpp): the keys it honours, the others listed. docs/wind.md has the
/// table of the mapping.
///
/// Honoured: NumGrid_Z, NumGrid_Y, TimeStep, AnalysisTime, UsableTime (the field spans
/// max(AnalysisTime, UsableTime + GridWidth / U_hub), as TurbSim's FFT, and is periodic), HubHt,
/// GridHeight, GridWidth, WrADTWR (tower points), TurbModel (IECKAI only), IECstandard (1 or
/// 1-ed3), IECturbc (A, B, C or the intensity in percent), IEC_WindType (NTM, xETM, xEWM1,
/// xEWM50 with the turbine class x = 1, 2, 3), ETMc, WindProfileType (PL, LOG; default and IEC are
/// taken as PL), RefHt, URef, PLExp, Z0, RandSeed1 (our generator's seed: TurbSim's RANLUX /
/// intrinsic generators differ, so the field has the same statistics, not the same samples),
/// ScaleIEC 0, the coherence keys at "default". Every other key present is listed in `ignored`.
#include <string>
#include <vector>

#include "aero/veers_generator.hpp"

namespace fowt::io {

struct TurbSimInput {
  aero::TurbulenceSpec spec;
  std::vector<std::string> ignored;  ///< keys present that fowtsim does not use (or not as given)
};

/// Reads `path`. InputError naming the file, line and key: a missing honoured key, a value that is
/// not a number where one is needed, an unsupported TurbModel, IECstandard, IEC_WindType or
/// WindProfileType.
TurbSimInput read_turbsim_input(const std::string& path);

}  // namespace fowt::io
