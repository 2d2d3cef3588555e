// fowtsim linear CASE.yaml [-o DIR] [--plot] [--compare RUN_rao.csv]: static equilibrium, linearisation, damped modes, RAOs
// and response spectra from the case's own models (docs/linear.md).
// CSV: <case>_linear_modes.csv, <case>_linear_rao.csv, <case>_linear_spectra.csv (a spectral sea),
// <case>_linear_matrices.txt (M, B, K and their rotor and drag shares).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/commands.hpp"
#include "apps/plot_runner.hpp"
#include "core/error.hpp"
#include "core/rotation.hpp"
#include "analysis/frequency_response.hpp"
#include "analysis/linear_model.hpp"
#include "analysis/linear_modes.hpp"
#include "analysis/linear_screening.hpp"
#include "analysis/simulation.hpp"
#include "io/case_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

bool rotational(const std::string& dof) { return dof == "roll" || dof == "pitch" || dof == "yaw"; }

void write_matrix(std::ofstream& f, const char* name, const MatX& A, const std::vector<std::string>& names) {
  f << "# " << name << " (rows/columns: ";
  for (std::size_t i = 0; i < names.size(); ++i) f << (i ? ", " : "") << names[i];
  f << "; SI: N, m, rad, kg)\n";
  for (int i = 0; i < A.rows(); ++i) {
    for (int j = 0; j < A.cols(); ++j) f << (j ? "," : "") << A(i, j);
    f << '\n';
  }
  f << '\n';
}

}  // namespace

int cmd_linear(const std::vector<std::string>& args) {
  std::string case_path, out_dir = ".";
  bool plot = false;
  std::string compare;
  std::vector<std::string> overrides;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" || args[i] == "--output") {
      if (i + 1 >= args.size()) throw InputError("linear: " + args[i] + " needs a value");
      out_dir = args[++i];
    } else if (args[i] == "--plot") {
      plot = true;
    } else if (args[i] == "--set") {
      if (i + 1 >= args.size()) throw InputError("linear: --set needs key.path=VALUE");
      overrides.push_back(args[++i]);
    } else if (args[i] == "--compare") {
      if (i + 1 >= args.size()) throw InputError("linear: --compare needs a `fowtsim rao` CSV");
      compare = args[++i];
      if (!fs::exists(compare)) throw InputError("linear: --compare: no file " + compare);
      plot = true;
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw InputError("linear: unknown option '" + args[i] + "' (usage: fowtsim linear CASE.yaml [-o DIR] [--plot] [--compare RUN_rao.csv])");
    } else if (case_path.empty()) {
      case_path = args[i];
    } else {
      throw InputError("linear: one case file expected, got also '" + args[i] + "'");
    }
  }
  if (case_path.empty()) throw InputError("linear: usage: fowtsim linear CASE.yaml [-o DIR] [--plot]");
  io::LoadedCase lc = io::load_case(case_path, overrides);
  coupling::SystemDefinition sys = lc.system;
  const std::vector<hydro::WaveSystem> sea = sys.linear.sea.empty() ? sys.waves : sys.linear.sea;
  if (sys.hull.members.empty() && sys.sim.free_dofs != std::array<bool, 6>{false, false, false, false, false, false})
    throw InputError("linear: " + case_path + " has no hull");
  const auto t0 = std::chrono::steady_clock::now();
  analysis::LinearSetup setup = analysis::linear_setup(sys);
  analysis::Simulation& sim = *setup.sim;
  const coupling::DynamicState& s0 = setup.state;
  coupling::FloatingPlatform& p = sim.platform();
  analysis::LinearModel& lm = setup.model;
  const std::vector<std::string>& names = lm.dof_names;
  const int n = lm.n();

  fs::create_directories(out_dir);
  const std::string stem = (fs::path(out_dir) / fs::path(case_path).stem()).string();
  std::printf("fowtsim linear: %s\n\n", case_path.c_str());
  const RigidMotion eq = coupling::FloatingPlatform::unpack(s0.q, s0.v);
  const Vec3 ang = euler_from_rotation(eq.orientation);
  std::printf("Equilibrium (calm water, mean wind and current): surge %.3f m, sway %.3f m, heave %.3f m, "
              "roll %.3f deg, pitch %.3f deg, yaw %.3f deg\n",
              eq.position_m.x(), eq.position_m.y(), eq.position_m.z(), ang(0) * kRadToDeg, ang(1) * kRadToDeg,
              ang(2) * kRadToDeg);
  if (const auto& op = sim.start_operating_point())
    std::printf("Rotor held at %.3f rpm, pitch %.3f deg (its operating point)\n", op->rotor_speed_rads * 30.0 / kPi,
                op->pitch_rad * kRadToDeg);

  analysis::FrequencyResponse fr(p, lm);
  analysis::DragLinearisationOptions dopt;
  dopt.max_iterations = sys.linear.drag_iterations;
  dopt.tolerance = sys.linear.drag_tolerance;
  const analysis::DragLinearisationResult dr = fr.linearise_drag(sea, dopt);
  if (!sea.empty())
    std::printf("Drag linearised for the sea (%zu wave system(s)): %d iteration(s), last change %.2g%s\n", sea.size(),
                dr.iterations, dr.change, dr.converged ? "" : " (NOT converged: raise linear.drag_linearisation.iterations)");
  else
    std::printf("No sea given (environment.waves or linear.sea): drag linearised on the current alone\n");

  // Modes.
  const std::vector<analysis::LinearMode> modes = analysis::linear_modes(lm);
  {
    std::ofstream f(stem + "_linear_modes.csv");
    f << "mode,frequency_Hz,period_s,damped_period_s,damping_ratio,dominant";
    for (const auto& nm : names) f << ",shape_" << nm << "_abs,shape_" << nm << "_phase_deg";
    f << '\n';
    std::printf("\nModes of the linearised system (damping included):\n");
    std::printf("  %4s  %10s %10s %12s %8s  %s\n", "mode", "freq [Hz]", "period [s]", "damped [s]", "zeta [%]", "dominant DOF");
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const auto& m = modes[i];
      const std::string& dom = names[static_cast<std::size_t>(m.dominant)];
      std::printf("  %4zu  %10.5f %10.3f %12.3f %8.2f  %s\n", i + 1, m.natural_frequency_hz, m.natural_period_s(),
                  m.damped_period_s, 100.0 * m.damping_ratio, dom.c_str());
      f << i + 1 << ',' << m.natural_frequency_hz << ',' << m.natural_period_s() << ',' << m.damped_period_s << ','
        << m.damping_ratio << ',' << dom;
      for (const auto& c : m.shape) f << ',' << std::abs(c) << ',' << std::arg(c) * kRadToDeg;
      f << '\n';
    }
  }
  // RAOs.
  const std::vector<double>& w = sys.linear.omega_rads;
  const std::vector<double>& hd = sys.linear.headings_rad;
  {
    std::ofstream f(stem + "_linear_rao.csv");
    f << "# fowtsim linear: response per unit wave amplitude; phase = lead over the elevation at the origin\n";
    f << "heading_deg,frequency_Hz,period_s";
    for (const auto& nm : names)
      f << ',' << nm << (rotational(nm) ? "_deg/m" : "_m/m") << ',' << nm << "_phase_deg";
    f << '\n';
    for (double h : hd)
      for (double om : w) {
        const analysis::VecXc X = fr.response(om, h);
        f << h * kRadToDeg << ',' << om / (2.0 * kPi) << ',' << 2.0 * kPi / om;
        for (int j = 0; j < n; ++j) {
          const double sc = rotational(names[static_cast<std::size_t>(j)]) ? kRadToDeg : 1.0;
          f << ',' << sc * std::abs(X(j)) << ',' << std::arg(X(j)) * kRadToDeg;
        }
        f << '\n';
      }
  }
  // Response spectra and significant responses in the sea.
  bool any_spectral = false;
  for (const auto& ws : sea) any_spectral |= ws.kind != hydro::WaveKind::regular && ws.kind != hydro::WaveKind::still;
  if (any_spectral) {
    std::vector<double> ws;
    for (int i = 1; i <= 400; ++i) ws.push_back(0.005 * i);     // 0.005 .. 2 rad/s, fine
    for (int i = 1; i <= 100; ++i) ws.push_back(2.0 + 0.02 * i);  // 2.02 .. 4 rad/s, coarser
    const std::vector<VecX> S = fr.response_spectra(sea, ws);
    VecX m0 = VecX::Zero(n);
    for (std::size_t i = 1; i < ws.size(); ++i) m0 += 0.5 * (S[i] + S[i - 1]) * (ws[i] - ws[i - 1]);
    std::ofstream f(stem + "_linear_spectra.csv");
    f << "frequency_Hz";
    for (const auto& nm : names) f << ',' << nm << (rotational(nm) ? "_deg2/Hz" : "_m2/Hz");
    f << '\n';
    for (std::size_t i = 0; i < ws.size(); ++i) {
      f << ws[i] / (2.0 * kPi);
      for (int j = 0; j < n; ++j) {
        const double sc = rotational(names[static_cast<std::size_t>(j)]) ? kRadToDeg * kRadToDeg : 1.0;
        f << ',' << S[i](j) * sc * 2.0 * kPi;
      }
      f << '\n';
    }
    std::printf("\nResponse in the sea: standard deviation, significant amplitude (2 sigma):\n");
    for (int j = 0; j < n; ++j) {
      const bool rot = rotational(names[static_cast<std::size_t>(j)]);
      const double sd = std::sqrt(std::max(0.0, m0(j))) * (rot ? kRadToDeg : 1.0);
      std::printf("  %-18s %10.4f %10.4f %s\n", names[static_cast<std::size_t>(j)].c_str(), sd, 2.0 * sd, rot ? "deg" : "m");
    }
  }
  {
    std::ofstream f(stem + "_linear_matrices.txt");
    write_matrix(f, "M: mass incl. added mass", lm.M, names);
    write_matrix(f, "B: damping (all)", lm.B, names);
    write_matrix(f, "K: stiffness (all)", lm.K, names);
    write_matrix(f, "B_aero: rotor share of B", lm.B_aero, names);
    write_matrix(f, "K_aero: rotor share of K", lm.K_aero, names);
    write_matrix(f, "B_drag: linearised hull drag share of B", lm.B_drag, names);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\n%zu frequencies x %zu headings; %.3f s wall in all\n-> %s_linear_*.csv, %s_linear_matrices.txt\n",
              w.size(), hd.size(), wall, stem.c_str(), stem.c_str());
  if (plot) {
    const fs::path png = stem + "_linear_rao.png";
    std::vector<std::string> pa = {"linear_rao", "--out", png.string(), stem + "_linear_rao.csv"};
    if (!compare.empty()) pa.push_back(compare);  // a `fowtsim rao` table, overlaid dashed
    run_plot_script("linear", pa, {fs::path(stem + "_linear_rao.csv")});
    std::printf("-> %s\n", png.string().c_str());
  }
  return 0;
}

}  // namespace fowt::apps
