#pragma once
/// \file Writer of TurbSim's binary full-field files (.bts), the layout io/turbsim_bts.hpp reads,
/// scaled as TurbSim's WrBinTURBSIM (TS_FileIO.f90) does: per component, over the grid and tower
/// points and every step, slope = 65535 / (max - min) (1 if max = min) and
/// offset = -32768 - slope min, in float32; each value is nint(clamp(slope v + offset, -32768,
/// 32767)) as int16 (nint: half away from zero). ID 8 for a periodic field, else 7.
#include <cstdint>
#include <string>

#include "aero/full_field_wind.hpp"

namespace fowt::io {

/// The scaling of one component (TurbSim's).
struct BtsScale {
  float slope = 1.0f, offset = 0.0f;
  std::int16_t quantise(float v) const;
};
/// Component c's scaling over the grid and tower values of `f`.
BtsScale bts_scale(const aero::FullFieldData& f, int c);

/// Writes `f` to `path` (staged: renamed into place when complete) with `description` (ASCII, at
/// most 200 characters kept, as TurbSim). InputError if the path cannot be written or the field is
/// not valid; OutputError if a write fails (a full disk).
void write_turbsim_bts(const std::string& path, const aero::FullFieldData& f, const std::string& description);

}  // namespace fowt::io
