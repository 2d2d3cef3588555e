#include "io/case_overrides.hpp"

#include <cstdlib>
#include <sstream>

#include "core/error.hpp"
#include "io/yaml_node.hpp"

namespace fowt::io {

std::vector<Override> parse_overrides(const std::vector<std::string>& raw) {
  std::vector<Override> out;
  for (const std::string& r : raw) {
    const auto eq = r.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + r + ": expected key.path=VALUE (e.g. simulation.t_end=100)");
    Override o;
    o.text = r;
    o.value = r.substr(eq + 1);
    std::stringstream ks(r.substr(0, eq));
    for (std::string k; std::getline(ks, k, '.');) {
      if (k.empty()) throw InputError("--set " + r + ": empty key in the path");
      o.keys.push_back(k);
    }
    out.push_back(o);
  }
  return out;
}

/// Sets node[keys[from..]] = value (YAML), creating mappings on the way.
void apply_override(YAML::Node node, const Override& o, std::size_t from) {
  YAML::Node cur;
  cur.reset(node);
  for (std::size_t i = from; i + 1 < o.keys.size(); ++i) {
    const std::string& k = o.keys[i];
    if (cur.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(k.c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || static_cast<std::size_t>(idx) >= cur.size())
        throw InputError("--set " + o.text + ": '" + k + "' is not an index of that sequence (0.." +
                         std::to_string(cur.size() == 0 ? 0 : cur.size() - 1) + ")");
      YAML::Node next = cur[static_cast<std::size_t>(idx)];
      cur.reset(next);
    } else {
      if (!cur[k] || !(cur[k].IsMap() || cur[k].IsSequence())) cur[k] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[k];
      cur.reset(next);
    }
  }
  YAML::Node v;
  try {
    v = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + o.text + ": the value is not valid YAML: " + yaml_message(e));
  }
  const std::string& last = o.keys.back();
  if (cur.IsSequence()) {
    char* end = nullptr;
    const long idx = std::strtol(last.c_str(), &end, 10);
    if (*end != '\0' || idx < 0 || static_cast<std::size_t>(idx) >= cur.size())
      throw InputError("--set " + o.text + ": '" + last + "' is not an index of that sequence");
    cur[static_cast<std::size_t>(idx)] = v;
  } else {
    cur[last] = v;
  }
}

}  // namespace fowt::io
