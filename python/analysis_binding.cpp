// fowtsim._core's analyses besides linear (bindings.cpp): the calm-water equilibrium, the steady power
// curve and aero map (`fowtsim curve`), static stability (`fowtsim stability`) and design studies
// (`fowtsim sweep`), over the library functions the CLI subcommands call:
//   equilibrium  analysis::calm_equilibrium            (what `fowtsim linear` linearises about)
//   curve        analysis::power_curve, aero_map       (apps/cmd_curve.cpp)
//   stability    analysis::stability_report            (apps/cmd_stability.cpp)
//   sweep        apps::read_study, apps::run_study     (apps/cmd_sweep.cpp)
// Tables come back as dicts of numpy arrays keyed by the columns of the CLI's CSV files, in their
// units (python/fowtsim/__init__.py wraps them into fowtsim.Table). The GIL is released meanwhile.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "analysis/calm_equilibrium.hpp"
#include "analysis/power_curve.hpp"
#include "analysis/stability_report.hpp"
#include "apps/sweep_run.hpp"
#include "apps/sweep_study.hpp"
#include "core/error.hpp"
#include "core/rotation.hpp"
#include "python/case_handle.hpp"

namespace py = pybind11;

namespace fowt::python {
namespace {

double deg(double rad) { return rad / kDegToRad; }

/// Named columns in order, each a list of doubles (a numpy array) or of texts (a list of str).
class Columns {
 public:
  std::vector<double>& num(const std::string& name) {
    if (!nums_.count(name)) order_.push_back(name);
    return nums_[name];
  }
  std::vector<std::string>& text(const std::string& name) {
    if (!texts_.count(name)) order_.push_back(name);
    return texts_[name];
  }
  py::dict to_dict() const {
    py::dict d;
    for (const auto& n : order_) {
      if (nums_.count(n)) {
        d[py::str(n)] = to_array(nums_.at(n));
      } else {
        d[py::str(n)] = py::cast(texts_.at(n));
      }
    }
    return d;
  }

 private:
  std::vector<std::string> order_;
  std::map<std::string, std::vector<double>> nums_;
  std::map<std::string, std::vector<std::string>> texts_;
};

py::dict pose_dict(const RigidMotion& m) {
  const Vec3 a = euler_from_rotation(m.orientation);
  py::dict e;
  e["surge"] = m.position_m(0);
  e["sway"] = m.position_m(1);
  e["heave"] = m.position_m(2);
  e["roll"] = a(0);
  e["pitch"] = a(1);
  e["yaw"] = a(2);
  return e;
}

/// The calm-water equilibrium: pose, state, operating point, and the case's output channels there.
py::dict equilibrium(const CaseHandle& c) {
  std::vector<double> row;
  analysis::CalmEquilibrium e;
  std::vector<std::string> names, units;
  {
    py::gil_scoped_release nogil;
    e = analysis::calm_equilibrium(c.loaded.system);
    e.sim->start(nullptr);  // the first row's state: the equilibrium at t = 0
    e.sim->channel_values(row);
    for (const auto& ch : e.sim->channels()) {
      names.push_back(ch.info.name);
      units.push_back(ch.info.unit);
    }
  }
  py::dict r;
  r["pose"] = pose_dict(coupling::FloatingPlatform::unpack(e.state.q, e.state.v));
  r["q"] = to_array(e.state.q);
  r["v"] = to_array(e.state.v);
  if (const auto& op = e.sim->start_operating_point()) {
    py::dict o;
    o["rotor_speed_rads"] = op->rotor_speed_rads;
    o["pitch_rad"] = op->pitch_rad;
    o["gen_torque_Nm"] = op->gen_torque_Nm;
    o["thrust_N"] = op->thrust_N;
    r["operating_point"] = o;
  } else {
    r["operating_point"] = py::none();
  }
  py::dict ch, un;
  for (std::size_t i = 0; i < names.size() && i < row.size(); ++i) {
    ch[py::str(names[i])] = row[i];
    un[py::str(names[i])] = units[i];
  }
  r["channels"] = ch;
  r["units"] = un;
  return r;
}

void check_positive(const std::vector<double>& v, const std::string& what) {
  for (double x : v)
    if (!(x > 0.0) || !std::isfinite(x))
      throw InputError("curve: " + what + " must be finite and > 0, got " + std::to_string(x));
}

/// `fowtsim curve`: the columns of <case>_curve.csv.
py::dict curve(const CaseHandle& c, const std::vector<double>& winds) {
  if (winds.empty()) throw InputError("curve: winds: give at least one wind speed [m/s]");
  check_positive(winds, "winds: the wind speeds [m/s]");
  std::vector<analysis::CurvePoint> pts;
  {
    py::gil_scoped_release nogil;
    pts = analysis::power_curve(c.loaded.system, winds);
  }
  Columns t;
  for (const auto& p : pts) {
    t.num("wind_m/s").push_back(p.wind_ms);
    t.num("RotSpeed_rpm").push_back(p.op.rotor_speed_rads * 30.0 / kPi);
    t.num("BldPitch_deg").push_back(p.op.pitch_rad * kRadToDeg);
    t.num("GenPwr_kW").push_back(p.gen_power_W / 1e3);
    t.num("RotPwr_kW").push_back(p.op.aero_power_W / 1e3);
    t.num("RotThrust_kN").push_back(p.op.thrust_N / 1e3);
    t.num("RotTorq_kNm").push_back(p.op.aero_torque_Nm / 1e3);
    t.num("GenTq_kNm").push_back(p.op.gen_torque_Nm / 1e3);
    t.num("RtAeroCp_-").push_back(p.op.cp);
    t.num("RtAeroCt_-").push_back(p.op.ct);
    t.num("region3").push_back(p.op.region3 ? 1.0 : 0.0);
  }
  return t.to_dict();
}

/// `fowtsim curve --map`: the columns of <case>_aeromap.csv.
py::dict aero_map(const CaseHandle& c, double rpm, const std::vector<double>& tsr, const std::vector<double>& pitch_deg) {
  if (!(rpm > 0.0) || !std::isfinite(rpm)) throw InputError("curve: rpm: the rotor speed of the map must be finite and > 0 rpm");
  if (tsr.empty() || pitch_deg.empty()) throw InputError("curve: tsr and pitch: give at least one value each");
  check_positive(tsr, "tsr: the tip-speed ratios");
  std::vector<double> pr;
  for (double p : pitch_deg) {
    if (!std::isfinite(p)) throw InputError("curve: pitch: the pitch angles [deg] must be finite");
    pr.push_back(p * kDegToRad);
  }
  std::vector<analysis::AeroMapPoint> m;
  {
    py::gil_scoped_release nogil;
    m = analysis::aero_map(c.loaded.system, rpm * kRpmToRads, tsr, pr);
  }
  Columns t;
  for (const auto& x : m) {
    t.num("tsr_-").push_back(x.tsr);
    t.num("pitch_deg").push_back(x.pitch_rad * kRadToDeg);
    t.num("wind_m/s").push_back(x.wind_ms);
    t.num("Cp_-").push_back(x.cp);
    t.num("Ct_-").push_back(x.ct);
    t.num("RotPwr_kW").push_back(x.power_W / 1e3);
    t.num("RotThrust_kN").push_back(x.thrust_N / 1e3);
  }
  return t.to_dict();
}

/// `fowtsim stability`: the columns of <case>_stability_gz.csv and <case>_stability.csv (NaN where
/// the CSV cell is empty), the equilibria, and whether there is a wind heeling moment.
py::dict stability(const CaseHandle& c) {
  analysis::StabilityReport rep;
  {
    py::gil_scoped_release nogil;
    rep = analysis::stability_report(c.loaded.system, c.loaded.path);
  }
  Columns gz, sum;
  py::dict eqs, errs;
  for (const auto& cr : rep.conditions) {
    const std::string& name = cr.condition.name;
    if (cr.equilibrium) {
      py::dict e = pose_dict(*cr.equilibrium);
      e["heel"] = std::acos(std::clamp((*cr.equilibrium).orientation(2, 2), -1.0, 1.0));
      eqs[py::str(name)] = e;
    } else {
      eqs[py::str(name)] = py::none();
      errs[py::str(name)] = cr.equilibrium_error;
    }
    for (std::size_t k = 0; k < cr.curves.size(); ++k) {
      const double axis = deg(cr.axes_rad[k]);
      for (const auto& pt : cr.curves[k].points) {
        gz.text("condition").push_back(name);
        gz.num("axis_deg").push_back(axis);
        gz.num("heel_deg").push_back(deg(pt.heel_rad));
        gz.num("gz_m").push_back(pt.gz_m);
        gz.num("righting_moment_MNm").push_back(pt.righting_moment_Nm / 1e6);
        gz.num("heeling_moment_MNm").push_back(pt.heeling_moment_Nm / 1e6);
        gz.num("heave_m").push_back(pt.heave_m);
        gz.num("trim_deg").push_back(deg(pt.trim_rad));
        gz.num("downflooding_freeboard_m").push_back(pt.downflooding_freeboard_m);
      }
      const analysis::GzSummary& s = cr.curves[k].summary;
      const bool judged = rep.has_windage && std::isfinite(s.area_ratio);
      sum.text("condition").push_back(name);
      sum.num("axis_deg").push_back(axis);
      sum.num("displacement_t").push_back(s.displacement_kg / 1000);
      sum.num("gm_m").push_back(s.gm_m);
      sum.num("equilibrium_heel_deg").push_back(deg(s.equilibrium_heel_rad));
      sum.num("wind_mps").push_back(rep.has_windage ? cr.wind_ms : NAN);
      sum.num("wind_heel_deg").push_back(deg(s.wind_heel_rad));
      sum.num("second_intercept_deg").push_back(deg(s.second_intercept_rad));
      sum.num("vanishing_deg").push_back(deg(s.vanishing_rad));
      sum.num("range_deg").push_back(deg(s.range_rad));
      sum.num("downflooding_deg").push_back(deg(s.downflooding_rad));
      sum.num("curve_end_deg").push_back(deg(s.curve_end_rad));
      sum.num("area_righting_MNm_rad").push_back(s.area_righting / 1e6);
      sum.num("area_heeling_MNm_rad").push_back(s.area_heeling / 1e6);
      sum.num("area_ratio").push_back(s.area_ratio);
      sum.text("criterion").push_back(judged ? (s.criterion_met ? "met" : "not met") : "n/a");
    }
  }
  py::dict r;
  r["gz"] = gz.to_dict();
  r["summary"] = sum.to_dict();
  r["equilibrium"] = eqs;
  r["equilibrium_error"] = errs;
  r["has_windage"] = rep.has_windage;
  return r;
}

bool is_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(x);
}

/// `fowtsim sweep`: the study run (its files in OUTPUT as the CLI's), the summary as columns.
/// `progress` (None or a callable) gets the CLI's progress lines; an exception it raises is
/// raised after the study ends (it cannot stop OpenMP's loop).
py::dict sweep(const std::string& study_path, const std::string& output, int threads, bool hdf5, const py::object& progress) {
  apps::StudyDefinition st;
  apps::SweepRun run;
  apps::SweepRunOptions o;
  o.output_dir = output;
  o.threads = threads;
  o.hdf5 = hdf5;
  bool callback_failed = false;
  py::object callback_error;
  if (!progress.is_none()) {
    o.on_line = [&](const std::string& s) {
      py::gil_scoped_acquire gil;
      if (callback_failed) return;
      try {
        progress(s);
      } catch (py::error_already_set& e) {
        callback_failed = true;
        callback_error = e.value();
      }
    };
  }
  {
    py::gil_scoped_release nogil;
    st = apps::read_study(study_path);
    run = apps::run_study(st, o);
  }
  if (callback_failed) {
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(callback_error.ptr())), callback_error.ptr());
    throw py::error_already_set();
  }
  Columns t;
  const apps::SweepSummary& s = run.summary;
  std::vector<bool> numeric(st.parameters.size(), true);
  for (const auto& dv : st.design_values)
    for (std::size_t j = 0; j < dv.size() && j < numeric.size(); ++j) numeric[j] = numeric[j] && is_number(dv[j]);
  t.num("design");
  t.text("stage");
  t.text("status");
  for (std::size_t j = 0; j < st.parameters.size(); ++j)
    if (numeric[j]) t.num(st.parameters[j].name);
    else t.text(st.parameters[j].name);
  for (const auto& m : s.metrics) t.num(m);
  for (std::size_t i = 0; i < s.results.size(); ++i)
    for (std::size_t k = 0; k < s.stages.size(); ++k) {
      const apps::StageResult& r = s.results[i][k];
      t.num("design").push_back(static_cast<double>(i + 1));
      t.text("stage").push_back(s.stages[k]);
      t.text("status").push_back(r.status);
      for (std::size_t j = 0; j < st.parameters.size(); ++j) {
        const std::string& v = st.design_values[i][j];
        if (numeric[j]) t.num(st.parameters[j].name).push_back(std::strtod(v.c_str(), nullptr));
        else t.text(st.parameters[j].name).push_back(v);
      }
      std::map<std::string, double> m(r.metrics.begin(), r.metrics.end());
      for (const auto& name : s.metrics) t.num(name).push_back(m.count(name) ? m[name] : NAN);
    }
  py::dict r;
  r["summary"] = t.to_dict();
  r["complete"] = run.complete;
  r["output_dir"] = run.output_dir;
  r["files"] = run.files;
  r["computed"] = run.computed;
  r["reused"] = run.reused;
  r["failed"] = run.failed_rows;
  r["threads"] = run.threads;
  r["wall_s"] = run.wall_s;
  py::list params;
  for (const auto& p : st.parameters) params.append(p.name);
  r["parameters"] = params;
  r["metric_stages"] = s.metric_stages;
  return r;
}

}  // namespace

void bind_analyses(py::module_& m) {
  m.def("equilibrium", &equilibrium, py::arg("case"));
  m.def("curve", &curve, py::arg("case"), py::arg("winds"));
  m.def("aero_map", &aero_map, py::arg("case"), py::arg("rpm"), py::arg("tsr"), py::arg("pitch_deg"));
  m.def("stability", &stability, py::arg("case"));
  m.def("sweep", &sweep, py::arg("study"), py::arg("output"), py::arg("threads"), py::arg("hdf5"), py::arg("progress"));
}

}  // namespace fowt::python
