#include "io/case_tree.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/bounded_input.hpp"
#include "io/case_overrides.hpp"
#include "io/yaml_node.hpp"

namespace fowt::io {
namespace fs = std::filesystem;

namespace {

YAML::Node parse(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + yaml_message(e));
  }
}

}  // namespace

YAML::Node case_tree(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  YAML::Node root = parse(text, name);
  if (!root.IsMap()) throw InputError(name + ": a case file is a YAML mapping with sections environment, platform, ...");
  for (const Override& o : parse_overrides(overrides)) {
    const YAML::Node sec = root[o.keys[0]];
    const bool in_file = o.keys.size() > 1 && sec &&
                         (sec.IsScalar() || (sec.IsMap() && sec["file"] && sec["file"].IsScalar()));
    if (!in_file) {
      apply_override(root, o, 0);
      continue;
    }
    const bool file_plus = sec.IsMap();
    const std::string rel = file_plus ? sec["file"].Scalar() : sec.Scalar();
    const fs::path sub = fs::path(name).parent_path() / rel;
    if (fs::path(rel).has_parent_path())
      throw InputError("to_dict: --set " + o.text + " reaches into section '" + o.keys[0] + "', kept in " + sub.string() +
                       ", outside the case's folder: the relative paths inside it would not mean the same in one "
                       "tree (copy the section into the case, or set the value in that file)");
    std::ifstream in(sub, std::ios::binary);
    if (!in) throw InputError(name + ": " + o.keys[0] + ": cannot open section file '" + sub.string() + "'");
    YAML::Node doc = parse(read_bounded(in, sub.string(), "YAML section file"), sub.string());
    if (file_plus)
      for (const auto& kv : sec)
        if (kv.first.Scalar() != "file") doc[kv.first.Scalar()] = kv.second;
    apply_override(doc, o, 1);
    root[o.keys[0]] = doc;  // the section now in the tree: later overrides of it apply here
  }
  return root;
}

}  // namespace fowt::io
