#pragma once
/// \file A case as a YAML tree, as written, with its `--set` overrides applied: what Python's
/// Model.to_dict gives (the case reader, io/case_file.hpp, reads the same tree).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace fowt::io {

/// The case's top-level mapping with `overrides` applied. A section kept in its own file stays the
/// file's name, unless an override reaches into it: then the section is read in (with a
/// `{file: ..., key: ...}` form's keys merged), the override applied there. Such a file must be in
/// the case's folder, so that the relative paths inside it mean the same in the tree (else
/// InputError saying so). InputError for YAML that does not parse, naming file and line.
YAML::Node case_tree(const std::string& text, const std::string& name, const std::vector<std::string>& overrides);

}  // namespace fowt::io
