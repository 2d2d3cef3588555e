// fowtsim._core.rainflow / damage_equivalent_load: post/rainflow.hpp and post/fatigue.hpp on numpy
// arrays (fowtsim.rainflow, fowtsim.del_ in python/fowtsim/__init__.py; docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "post/fatigue.hpp"
#include "post/rainflow.hpp"
#include "python/case_handle.hpp"

namespace py = pybind11;

namespace fowt::python {
namespace {

std::vector<post::Cycle> count(const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
  if (x.ndim() != 1) throw InputError("rainflow: expected a 1-D series, got " + std::to_string(x.ndim()) + " dimensions");
  const std::span<const double> s(x.data(), static_cast<std::size_t>(x.size()));
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!std::isfinite(s[i])) throw InputError("rainflow: the series is not finite at index " + std::to_string(i));
  py::gil_scoped_release nogil;
  return post::rainflow(s);
}

}  // namespace

void bind_post(py::module_& m) {
  m.def(
      "rainflow",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
        const std::vector<post::Cycle> c = count(x);
        std::vector<double> r, mean, n;
        for (const auto& k : c) {
          r.push_back(k.range);
          mean.push_back(k.mean);
          n.push_back(k.count);
        }
        return py::make_tuple(to_array(r), to_array(mean), to_array(n));
      },
      py::arg("x"));
  m.def(
      "damage_equivalent_load",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& x, double m_exp, double n_eq) {
        return post::damage_equivalent_load(count(x), m_exp, n_eq);
      },
      py::arg("x"), py::arg("m"), py::arg("n_eq"));
}

}  // namespace fowt::python
