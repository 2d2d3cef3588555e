// fowtsim._core: the C++ core for Python (pybind11). The Python-facing API is python/fowtsim/__init__.py,
// which wraps these functions into fowtsim.load / Model / run / read_out / linear (docs/python.md).
//
// What is bound is the CLI's own path, with no file written:
//   load   io::load_case(path, overrides) / io::load_case_text       (fowtsim run CASE --set ...)
//   run    analysis::Simulation(def).run(sink), the sink keeping the rows in memory (cmd_run.cpp)
//   linear analysis::linear_setup, FrequencyResponse, linear_modes     (cmd_linear.cpp)
//   read   io::read_output_table (.out or .outb)
// The GIL is released while C++ runs (loading, building, integrating, linearising), so Python
// threads can run several models at once: a Simulation shares nothing with another one.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "analysis/frequency_response.hpp"
#include "analysis/linear_model.hpp"
#include "analysis/linear_modes.hpp"
#include "analysis/linear_screening.hpp"
#include "analysis/simulation.hpp"
#include "core/error.hpp"
#include "core/rotation.hpp"
#include "coupling/output_sink.hpp"
#include "io/case_file.hpp"
#include "io/output_table.hpp"
#include "python/case_handle.hpp"

namespace py = pybind11;

namespace fowt::python {

namespace {

CaseHandle load_path(const std::string& path, const std::vector<std::string>& overrides) {
  py::gil_scoped_release nogil;
  return CaseHandle{io::load_case(path, overrides)};
}

CaseHandle load_text(const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  py::gil_scoped_release nogil;
  return CaseHandle{io::load_case_text(text, name, overrides)};
}


/// Runs the case: (names, units, columns, summary). `progress` (None or a callable of the fraction
/// done) is called with the GIL held; an exception it raises ends the run.
py::tuple run_case(const CaseHandle& c, int threads, const py::object& progress) {
  coupling::SystemDefinition sys = c.loaded.system;
  sys.sim.threads = threads > 0 ? threads : default_threads();
  MemorySink sink(expected_rows(sys));
  std::function<void(double)> cb;
  if (!progress.is_none()) {
    cb = [&progress](double f) {
      py::gil_scoped_acquire gil;
      progress(f);
    };
  }
  analysis::RunSummary s;
  {
    py::gil_scoped_release nogil;
    analysis::Simulation sim(sys);
    s = sim.run(sink, cb);
  }
  py::list names, units, cols;
  for (std::size_t i = 0; i < sink.info.size(); ++i) {
    names.append(sink.info[i].name);
    units.append(sink.info[i].unit);
    cols.append(to_array(sink.columns[i]));
  }
  return py::make_tuple(names, units, cols, summary_dict(s));
}

py::tuple read_out(const std::string& path) {
  io::OutTable t;
  {
    py::gil_scoped_release nogil;
    t = io::read_output_table(path);  // text .out or OpenFAST binary .outb
  }
  py::list cols;
  for (const auto& c : t.columns) cols.append(to_array(c));
  return py::make_tuple(t.names, t.units, cols, t.title);
}

bool rotational(const std::string& dof) { return dof == "roll" || dof == "pitch" || dof == "yaw"; }

/// `fowtsim linear` without its files: equilibrium, matrices, modes, RAOs (SI units, radians).
py::dict linear(const CaseHandle& c) {
  const coupling::SystemDefinition& sys = c.loaded.system;
  const std::vector<hydro::WaveSystem> sea = sys.linear.sea.empty() ? sys.waves : sys.linear.sea;
  if (sys.hull.members.empty() && sys.sim.free_dofs != std::array<bool, 6>{false, false, false, false, false, false})
    throw InputError("linear: " + c.loaded.path + " has no hull");
  analysis::LinearSetup setup;
  std::unique_ptr<analysis::FrequencyResponse> fr;
  analysis::DragLinearisationResult dr;
  std::vector<analysis::LinearMode> modes;
  const std::size_t nh = sys.linear.headings_rad.size(), nw = sys.linear.omega_rads.size();
  std::vector<std::complex<double>> rao;
  int n = 0;
  {
    py::gil_scoped_release nogil;
    setup = analysis::linear_setup(sys);
    fr = std::make_unique<analysis::FrequencyResponse>(setup.sim->platform(), setup.model);
    analysis::DragLinearisationOptions dopt;
    dopt.max_iterations = sys.linear.drag_iterations;
    dopt.tolerance = sys.linear.drag_tolerance;
    dr = fr->linearise_drag(sea, dopt);
    modes = analysis::linear_modes(setup.sim->platform(), setup.model);
    n = setup.model.n();
    rao.resize(nh * nw * static_cast<std::size_t>(n));
    for (std::size_t ih = 0; ih < nh; ++ih)
      for (std::size_t iw = 0; iw < nw; ++iw) {
        const analysis::VecXc X = fr->response(sys.linear.omega_rads[iw], sys.linear.headings_rad[ih]);
        for (int j = 0; j < n; ++j) rao[(ih * nw + iw) * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = X(j);
      }
  }
  const analysis::LinearModel& lm = setup.model;
  py::dict r;
  r["dof_names"] = lm.dof_names;
  // The equilibrium pose: surge sway heave [m], roll pitch yaw [rad].
  const RigidMotion eq = coupling::FloatingPlatform::unpack(setup.state.q, setup.state.v);
  const Vec3 ang = euler_from_rotation(eq.orientation);
  py::dict e;
  const char* dofs[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) e[dofs[i]] = eq.position_m(i);
  for (int i = 0; i < 3; ++i) e[dofs[3 + i]] = ang(i);
  r["equilibrium"] = e;
  if (const auto& op = setup.sim->start_operating_point()) {
    py::dict o;
    o["rotor_speed_rads"] = op->rotor_speed_rads;
    o["pitch_rad"] = op->pitch_rad;
    r["operating_point"] = o;
  } else {
    r["operating_point"] = py::none();
  }
  r["M"] = to_array(lm.M);
  r["B"] = to_array(lm.B);
  r["K"] = to_array(lm.K);
  r["B_aero"] = to_array(lm.B_aero);
  r["K_aero"] = to_array(lm.K_aero);
  r["B_drag"] = to_array(lm.B_drag);
  py::dict d;
  d["iterations"] = dr.iterations;
  d["converged"] = dr.converged;
  d["change"] = dr.change;
  r["drag_linearisation"] = d;

  const auto nm = static_cast<py::ssize_t>(modes.size());
  py::array_t<double> f(nm), per(nm), dper(nm), zeta(nm);
  py::array_t<std::complex<double>> shapes({nm, static_cast<py::ssize_t>(n)});
  py::list dominant;
  auto sh = shapes.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < nm; ++i) {
    const analysis::LinearMode& m = modes[static_cast<std::size_t>(i)];
    f.mutable_at(i) = m.natural_frequency_hz;
    per.mutable_at(i) = m.natural_period_s();
    dper.mutable_at(i) = m.damped_period_s;
    zeta.mutable_at(i) = m.damping_ratio;
    dominant.append(lm.dof_names[static_cast<std::size_t>(m.dominant)]);
    for (py::ssize_t j = 0; j < static_cast<py::ssize_t>(n) && j < static_cast<py::ssize_t>(m.shape.size()); ++j)
      sh(i, j) = m.shape[static_cast<std::size_t>(j)];
  }
  py::dict md;
  md["frequency_hz"] = f;
  md["period_s"] = per;
  md["damped_period_s"] = dper;
  md["damping_ratio"] = zeta;
  md["dominant"] = dominant;
  md["shape"] = shapes;
  r["modes"] = md;

  r["omega_rads"] = to_array(sys.linear.omega_rads);
  r["headings_rad"] = to_array(sys.linear.headings_rad);
  py::array_t<std::complex<double>> ra({static_cast<py::ssize_t>(nh), static_cast<py::ssize_t>(nw), static_cast<py::ssize_t>(n)});
  if (!rao.empty()) std::memcpy(ra.mutable_data(), rao.data(), rao.size() * sizeof(std::complex<double>));
  r["rao"] = ra;
  py::list rot;
  for (const auto& name : lm.dof_names) rot.append(rotational(name));
  r["rotational"] = rot;
  return r;
}

}  // namespace

int default_threads() {
  if (const char* e = std::getenv("OMP_NUM_THREADS")) {
    const int n = std::atoi(e);
    if (n > 0) return n;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::size_t expected_rows(const coupling::SystemDefinition& sys) {
  const double steps = sys.sim.dt_s > 0 ? sys.sim.t_end_s / sys.sim.dt_s : 0.0;
  return std::isfinite(steps) && steps < 1e8 ? static_cast<std::size_t>(steps) / std::max(1, sys.out.decimation) + 2 : 0;
}

py::dict summary_dict(const analysis::RunSummary& s) {
  py::dict sum;
  sum["t_reached_s"] = s.t_reached_s;
  sum["wall_s"] = s.wall_s;
  sum["wave_setup_wall_s"] = s.wave_setup_wall_s;
  sum["setup_wall_s"] = s.setup.total_s();  // the Simulation's set-up and start() (no case reading)
  sum["speed"] = s.wall_s > 0 ? s.t_reached_s / s.wall_s : 0.0;
  sum["steps"] = s.stats.steps;
  sum["newton_iterations"] = s.stats.newton_iterations;
  sum["rejected_steps"] = s.stats.rejected;
  sum["force_evaluations"] = s.stats.force_evaluations;
  sum["tangent_evaluations"] = s.stats.tangent_evaluations;
  sum["events"] = s.events;
  py::list log;
  for (const auto& e : s.event_log) {
    py::dict d;
    d["time_s"] = e.time_s;
    d["kind"] = e.kind;
    d["detail"] = e.detail;
    log.append(d);
  }
  sum["event_log"] = log;
  sum["ended_by"] = s.ended_by;
  return sum;
}

}  // namespace fowt::python

PYBIND11_MODULE(_core, m) {
  using namespace fowt::python;
  m.doc() = "fowtsim's C++ core (use the package fowtsim: docs/python.md)";
  m.attr("__version__") = FOWT_VERSION;
  m.attr("built_for") = FOWT_PYTHON_INTERPRETER;

  // fowtsim.Error <- fowtsim.InputError, fowtsim.NumericalError: Python exceptions (Exception
  // subclasses) carrying the C++ message (file, line, key path). The last registered is tried first.
  static py::exception<fowt::Error> error(m, "Error", PyExc_Exception);
  static py::exception<fowt::InputError> input_error(m, "InputError", error.ptr());
  static py::exception<fowt::NumericalError> numerical_error(m, "NumericalError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fowt::InputError& e) {
      input_error(e.what());
    } catch (const fowt::NumericalError& e) {
      numerical_error(e.what());
    } catch (const fowt::Error& e) {
      error(e.what());
    }
  });

  py::class_<CaseHandle>(m, "Case", "a loaded case (the C++ SystemDefinition); fowtsim.Model holds one")
      .def_property_readonly("path", [](const CaseHandle& c) { return c.loaded.path; })
      .def_property_readonly("content_hash", [](const CaseHandle& c) { return c.loaded.content_hash; })
      .def_property_readonly("title", [](const CaseHandle& c) { return c.loaded.system.title; })
      .def_property_readonly("t_end", [](const CaseHandle& c) { return c.loaded.system.sim.t_end_s; })
      .def_property_readonly("dt", [](const CaseHandle& c) { return c.loaded.system.sim.dt_s; })
      .def_property_readonly("channels", [](const CaseHandle& c) { return c.loaded.system.out.channels; })
      .def_property_readonly("decimation", [](const CaseHandle& c) { return c.loaded.system.out.decimation; });

  m.def("load_path", &load_path, py::arg("path"), py::arg("overrides"));
  m.def("load_text", &load_text, py::arg("text"), py::arg("name"), py::arg("overrides"));
  m.def("run", &run_case, py::arg("case"), py::arg("threads"), py::arg("progress"));
  m.def("read_out", &read_out, py::arg("path"));
  m.def("linear", &linear, py::arg("case"));
  bind_simulation(m);
  bind_case_tree(m);
  bind_post(m);
  bind_analyses(m);
}
