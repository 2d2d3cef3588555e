// fowtsim._core.Simulation: a run step by step from Python (co-simulation, a controller in Python):
// analysis::Simulation's start / step / advance_to / finish, its state and channels between steps,
// and the generator torque and blade pitch demands overridden (docs/python.md, "Step by step").
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/simulation.hpp"
#include "core/error.hpp"
#include "python/case_handle.hpp"

namespace py = pybind11;

namespace fowt::python {
namespace {

class PySimulation {
 public:
  PySimulation(const CaseHandle& c, int threads, bool record) {
    coupling::SystemDefinition sys = c.loaded.system;
    sys.sim.threads = threads > 0 ? threads : default_threads();
    if (record) sink_ = std::make_unique<MemorySink>(expected_rows(sys));
    py::gil_scoped_release nogil;
    sim_ = std::make_unique<analysis::Simulation>(sys);
    for (const auto& ch : sim_->channels()) {
      names_.push_back(ch.info.name);
      units_.push_back(ch.info.unit);
    }
  }

  void start() {
    py::gil_scoped_release nogil;
    sim_->start(sink_.get());
  }
  /// n steps (fewer if the run ends); true while the run can go on.
  bool step(long n) {
    if (n < 1) throw InputError("Simulation.step: n must be >= 1, got " + std::to_string(n));
    py::gil_scoped_release nogil;
    ensure_started();
    bool more = true;
    for (long k = 0; k < n && more; ++k) {
      more = sim_->step();
      ++steps_taken_;
    }
    return more && !sim_->done();
  }
  bool advance_to(double t) {
    if (!std::isfinite(t)) throw InputError("Simulation.advance_to: the time must be a finite number");
    py::gil_scoped_release nogil;
    ensure_started();
    if (sim_->time_s() < t) ++steps_taken_;  // the state moves: the channels are read anew
    sim_->advance_to(t);
    return !sim_->done();
  }
  py::array_t<double> values() {
    evaluate();
    return to_array(row_);
  }
  double value(const std::string& name) {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) {
        evaluate();
        return row_[i];
      }
    throw InputError("Simulation.value: no channel '" + name + "' among the run's channels (outputs.channels)");
  }
  void set_torque(std::optional<double> t) {
    sim_->override_torque(t);
    fresh_ = false;
  }
  void set_pitch(std::optional<std::vector<double>> p) {
    fresh_ = false;
    if (!p) return sim_->override_pitch(std::nullopt);
    if (p->size() == 1) return sim_->override_pitch(coupling::BladePitch{(*p)[0], (*p)[0], (*p)[0]});
    if (p->size() != 3)
      throw InputError("Simulation.set_pitch: give one collective pitch or three blade pitches [rad], got " +
                       std::to_string(p->size()) + " values");
    sim_->override_pitch(coupling::BladePitch{(*p)[0], (*p)[1], (*p)[2]});
  }
  py::tuple finish() {
    ensure_started();
    analysis::RunSummary s;
    {
      py::gil_scoped_release nogil;
      s = sim_->finish();
    }
    py::list cols;
    if (sink_)
      for (const auto& c : sink_->columns) cols.append(to_array(c));
    return py::make_tuple(names_, units_, cols, summary_dict(s));
  }

  double time() const { return sim_->time_s(); }
  bool done() const { return sim_->done(); }
  bool started() const { return sim_->started(); }
  py::array_t<double> q() {
    ensure_started();
    return to_array(sim_->state().q);
  }
  py::array_t<double> v() {
    ensure_started();
    return to_array(sim_->state().v);
  }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& units() const { return units_; }

 private:
  void ensure_started() {
    if (!sim_->started()) sim_->start(sink_.get());
  }
  /// The channels at the state reached: one evaluation of the models per step (a row's cost), kept
  /// for further reads until the next step or override.
  void evaluate() {
    ensure_started();
    if (fresh_ && step_ == steps_taken_) return;
    sim_->channel_values(row_);
    fresh_ = true;
    step_ = steps_taken_;
  }

  std::unique_ptr<MemorySink> sink_;
  std::unique_ptr<analysis::Simulation> sim_;
  std::vector<std::string> names_, units_;
  std::vector<double> row_;
  bool fresh_ = false;
  long steps_taken_ = 0, step_ = -1;
};

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation", "a run step by step (fowtsim.Simulation wraps it)")
      .def(py::init<const CaseHandle&, int, bool>(), py::arg("case"), py::arg("threads"), py::arg("record"))
      .def("start", &PySimulation::start)
      .def("step", &PySimulation::step, py::arg("n"))
      .def("advance_to", &PySimulation::advance_to, py::arg("t"))
      .def("values", &PySimulation::values)
      .def("value", &PySimulation::value, py::arg("name"))
      .def("set_torque", &PySimulation::set_torque, py::arg("torque"))
      .def("set_pitch", &PySimulation::set_pitch, py::arg("pitch"))
      .def("finish", &PySimulation::finish)
      .def_property_readonly("time", &PySimulation::time)
      .def_property_readonly("done", &PySimulation::done)
      .def_property_readonly("started", &PySimulation::started)
      .def_property_readonly("q", &PySimulation::q)
      .def_property_readonly("v", &PySimulation::v)
      .def_property_readonly("names", &PySimulation::names)
      .def_property_readonly("units", &PySimulation::units);
}

}  // namespace fowt::python
