#pragma once
/// \file `--set key.path=VALUE` overrides of a case (io/case_file.hpp): parsed once, applied to the
/// YAML tree of the case file or of a section kept in its own file.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace fowt::io {

struct Override {
  std::vector<std::string> keys;  ///< the key path, split at the dots
  std::string value, text;        ///< VALUE (YAML text) and the whole "key.path=VALUE"
};

/// Throws InputError for an entry without '=' or with an empty key.
std::vector<Override> parse_overrides(const std::vector<std::string>& raw);

/// Sets node[keys[from..]] = value (YAML), creating mappings on the way; numbers index sequences
/// (InputError past their end, or for a VALUE that is not YAML).
void apply_override(YAML::Node node, const Override& o, std::size_t from);

}  // namespace fowt::io
