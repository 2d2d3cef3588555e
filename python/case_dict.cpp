// fowtsim._core.case_tree: a case as Python data (Model.to_dict): io::case_tree's YAML converted with
// YAML 1.2's core schema (plain scalars: null, true/false, integers, floats with .inf/.nan; quoted
// ones stay strings), mappings to dicts in the file's order, sequences to lists.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "io/case_tree.hpp"
#include "python/case_handle.hpp"

namespace py = pybind11;

namespace fowt::python {
namespace {

py::object scalar(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);  // quoted: a string whatever it spells
  static const std::regex null_re("~|null|Null|NULL|");
  static const std::regex true_re("true|True|TRUE"), false_re("false|False|FALSE");
  static const std::regex int_re("[-+]?[0-9]+");
  static const std::regex float_re(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  static const std::regex inf_re(R"([-+]?\.(inf|Inf|INF))"), nan_re(R"(\.(nan|NaN|NAN))");
  if (std::regex_match(s, null_re)) return py::none();
  if (std::regex_match(s, true_re)) return py::bool_(true);
  if (std::regex_match(s, false_re)) return py::bool_(false);
  if (std::regex_match(s, int_re)) return py::int_(py::str(s));  // Python ints: any size, exact
  if (std::regex_match(s, float_re)) return py::float_(std::strtod(s.c_str(), nullptr));
  if (std::regex_match(s, inf_re)) return py::float_(s[0] == '-' ? -HUGE_VAL : HUGE_VAL);
  if (std::regex_match(s, nan_re)) return py::float_(std::numeric_limits<double>::quiet_NaN());
  return py::str(s);
}

py::object to_py(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : n) d[to_py(kv.first)] = to_py(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& v : n) l.append(to_py(v));
      return l;
    }
    case YAML::NodeType::Scalar:
      return scalar(n);
    default:
      return py::none();
  }
}

}  // namespace

void bind_case_tree(py::module_& m) {
  m.def(
      "case_tree",
      [](const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
        return to_py(io::case_tree(text, name, overrides));
      },
      py::arg("text"), py::arg("name"), py::arg("overrides"));
}

}  // namespace fowt::python
