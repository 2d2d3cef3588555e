#pragma once
// What the binding files of fowtsim._core share: the loaded case a Python Model holds, the sink that
// keeps a run's rows in memory, and numpy conversions.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <vector>

#include "analysis/simulation.hpp"
#include "core/types.hpp"
#include "coupling/output_sink.hpp"
#include "io/case_file.hpp"

namespace fowt::python {

/// A loaded case: the definition and where it came from (the Python Model holds one).
struct CaseHandle {
  io::LoadedCase loaded;
};

/// The rows of a run, in memory: one column per channel.
class MemorySink final : public coupling::OutputSink {
 public:
  explicit MemorySink(std::size_t expected_rows) : expected_(expected_rows) {}
  void begin(const std::vector<coupling::ChannelInfo>& channels) override {
    info = channels;
    columns.assign(channels.size(), {});
    for (auto& c : columns) c.reserve(expected_);
  }
  void row(const std::vector<double>& values) override {
    for (std::size_t i = 0; i < values.size() && i < columns.size(); ++i) columns[i].push_back(values[i]);
  }
  void flush() override {}

  std::vector<coupling::ChannelInfo> info;
  std::vector<std::vector<double>> columns;

 private:
  std::size_t expected_;
};

inline pybind11::array_t<double> to_array(const std::vector<double>& v) {
  pybind11::array_t<double> a(static_cast<pybind11::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

inline pybind11::array_t<double> to_array(const VecX& v) {
  pybind11::array_t<double> a(static_cast<pybind11::ssize_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v(i);
  return a;
}

inline pybind11::array_t<double> to_array(const MatX& m) {
  pybind11::array_t<double> a({static_cast<pybind11::ssize_t>(m.rows()), static_cast<pybind11::ssize_t>(m.cols())});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

/// The run's thread budget when Python gives none: as the CLI's (OMP_NUM_THREADS, else every core).
int default_threads();

/// Rows a run of `sys` writes (to reserve), 0 when unknown.
std::size_t expected_rows(const coupling::SystemDefinition& sys);

/// The run summary as a Python dict (steps, wall_s, speed, events ...).
pybind11::dict summary_dict(const analysis::RunSummary& s);

/// fowtsim._core.Simulation (python/simulation_binding.cpp).
void bind_simulation(pybind11::module_& m);
/// fowtsim._core.case_tree (python/case_dict.cpp).
void bind_case_tree(pybind11::module_& m);
/// fowtsim._core.rainflow, damage_equivalent_load (python/post_binding.cpp).
void bind_post(pybind11::module_& m);
/// fowtsim._core.equilibrium, curve, aero_map, stability, sweep (python/analysis_binding.cpp).
void bind_analyses(pybind11::module_& m);

}  // namespace fowt::python
