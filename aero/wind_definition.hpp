#pragma once
/// \file The wind as plain data: none, steady (shear, gusts) or full-field turbulence (TurbSim).
/// make_wind builds the field a run reads.
#include <memory>
#include <string>
#include <variant>

#include "aero/full_field_wind.hpp"
#include "aero/steady_wind.hpp"
#include "aero/wind_field.hpp"
#include "aero/wind_gust.hpp"

namespace fowt::aero {

struct SteadyWindDefinition {
  SteadyWindParams params;
  WindGust gust;
  bool operator==(const SteadyWindDefinition&) const = default;
};

/// A full field read from a TurbSim file: the file's name (as the case gave it, for messages and
/// printing back), its data (read once by io/, immutable, shared by every run of the case) and the
/// placement options.
struct FullFieldWindDefinition {
  std::string file;
  std::shared_ptr<const FullFieldData> data;
  FullFieldOptions options;
  /// The same file, options and field values (two readings of one file share no pointer).
  bool operator==(const FullFieldWindDefinition& o) const {
    return file == o.file && options == o.options && (data == o.data || (data && o.data && *data == *o.data));
  }
};

/// Still air (monostate), steady, or full field.
using WindDefinition = std::variant<std::monostate, SteadyWindDefinition, FullFieldWindDefinition>;

/// The field of `def` (StillAir for none). Throws InputError for what the field checks.
std::shared_ptr<const WindField> make_wind(const WindDefinition& def);

inline bool has_wind(const WindDefinition& def) { return !std::holds_alternative<std::monostate>(def); }

}  // namespace fowt::aero
