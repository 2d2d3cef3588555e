#pragma once
/// \file The case file's `wind:` section (docs/wind.md) -> a validated wind field.
#include <memory>
#include <string>

#include "aero/wind_definition.hpp"
#include "io/yaml_node.hpp"

namespace fowt::coupling {
struct SystemDefinition;
}

namespace fowt::io {

/// Reads the `wind:` section `section` of the case file `case_file` (a TurbSim `file:` is relative
/// to the case file's folder). Every problem is added to the section's ErrorList with file, line and
/// key path, as the other sections do; nothing is thrown for bad input.
/// \return the wind as data; none (monostate) for `type: none`, or when this section added errors
/// (the caller's ErrorList::throw_if_any() then reports them).
aero::WindDefinition parse_wind(const Node& section, const std::string& case_file);

/// `type: turbulent` (docs/wind.md): generates the field into sys.wind, once the rest of the case
/// is read (its defaults come from the rotor, the tower and the run's t_end). Nothing for another
/// type, or when errors were reported already; problems go to the section's ErrorList.
void complete_wind(const Node& section, coupling::SystemDefinition& sys);

}  // namespace fowt::io
