// fowtsim curve CASE.yaml [--wind A:B:STEP] [-o DIR]
// fowtsim curve CASE.yaml --map --rpm RPM [--tsr A:B:STEP] [--pitch A:B:STEP] [-o DIR]
// Steady-state power/thrust/rotor-speed/pitch curve of the case's rotor and controller, or its aero
// map Cp, Ct over tip-speed ratio and pitch at a fixed rotor speed (coupling/power_curve.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "core/error.hpp"
#include "analysis/power_curve.hpp"
#include "io/case_file.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

/// "A:B:STEP" -> A, A + STEP, ... <= B (+ a rounding margin); a single number -> that number.
std::vector<double> range(const std::string& opt, const std::string& s) {
  std::vector<double> v;
  double a = 0, b = 0, d = 0;
  char c1 = 0, c2 = 0;
  int n = 0;
  if (std::sscanf(s.c_str(), "%lf%c%lf%c%lf%n", &a, &c1, &b, &c2, &d, &n) == 5 && c1 == ':' && c2 == ':' &&
      static_cast<std::size_t>(n) == s.size()) {
    if (!(d > 0.0) || !(b >= a)) throw InputError("curve: " + opt + " " + s + ": expected A:B:STEP with B >= A, STEP > 0");
    const long k = static_cast<long>(std::floor((b - a) / d + 1e-9));
    if (k > 100000) throw InputError("curve: " + opt + " " + s + ": more than 100000 points");
    for (long i = 0; i <= k; ++i) v.push_back(a + d * static_cast<double>(i));
    return v;
  }
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') throw InputError("curve: " + opt + " " + s + ": expected A:B:STEP or a number");
  v.push_back(x);
  return v;
}

struct CurveArgs {
  std::string case_path;
  std::string out_dir = ".";
  std::vector<double> winds = range("--wind", "3:25:1"), tsr = range("--tsr", "2:16:0.5"),
                      pitch = range("--pitch", "-2:30:2");
  bool map = false;
  double rpm = NAN;
  std::vector<std::string> overrides;
};

/// A range option (A:B:STEP or one number) into `v`, checked when given.
void add_range(CLI::App& cmd, const std::string& name, std::vector<double>& v, const std::string& help) {
  cmd.add_option_function<std::string>(name, [&v, name](const std::string& s) { v = range(name, s); }, help)
      ->type_name("A:B:STEP");
}

int run_curve(const CurveArgs& a) {
  const std::string& case_path = a.case_path;
  const std::string& out_dir = a.out_dir;
  const std::vector<double>&winds = a.winds, &tsr = a.tsr, &pitch = a.pitch;
  const double rpm = a.rpm;
  for (double w : winds)
    if (!(w > 0.0)) throw InputError("curve: --wind: speeds must be > 0 m/s");
  const io::LoadedCase lc = io::read_case(case_path, a.overrides);  // validated by the curve's one build
  io::require_output_dir(out_dir, "curve");
  const std::string stem = (fs::path(out_dir) / fs::path(case_path).stem()).string();
  if (a.map) {
    if (!(rpm > 0.0)) throw InputError("curve: --map needs --rpm RPM > 0");
    for (double l : tsr)
      if (!(l > 0.0)) throw InputError("curve: --tsr: tip-speed ratios must be > 0");
    std::vector<double> pr;
    for (double p : pitch) pr.push_back(p * kDegToRad);
    const auto m = io::with_located_errors(lc, [&] { return analysis::aero_map(lc.system, rpm * kRpmToRads, tsr, pr); });
    const std::string path = stem + "_aeromap.csv";
    std::ofstream f = io::open_output(path, "curve");
    f << "# fowtsim curve --map: rotor at " << rpm << " rpm, uniform wind, Cp and Ct on pi R_tip^2 (R_tip along the span)\n";
    f << "tsr_-,pitch_deg,wind_m/s,Cp_-,Ct_-,RotPwr_kW,RotThrust_kN\n";
    double best = -1e9, bt = 0, bp = 0;
    for (const auto& x : m) {
      f << x.tsr << ',' << x.pitch_rad * kRadToDeg << ',' << x.wind_ms << ',' << x.cp << ',' << x.ct << ','
        << x.power_W / 1e3 << ',' << x.thrust_N / 1e3 << '\n';
      if (x.cp > best) {
        best = x.cp;
        bt = x.tsr;
        bp = x.pitch_rad * kRadToDeg;
      }
    }
    io::close_output(f, path);
    std::printf("fowtsim curve --map: %zu points; largest Cp %.4f at TSR %.2f, pitch %.2f deg\n-> %s_aeromap.csv\n",
                m.size(), best, bt, bp, stem.c_str());
    return 0;
  }
  const auto c = io::with_located_errors(lc, [&] { return analysis::power_curve(lc.system, winds); });
  const std::string path = stem + "_curve.csv";
  std::ofstream f = io::open_output(path, "curve");
  f << "# fowtsim curve: steady state of the rotor and its baseline controller, rotor at rest on its tower\n";
  f << "wind_m/s,RotSpeed_rpm,BldPitch_deg,GenPwr_kW,RotPwr_kW,RotThrust_kN,RotTorq_kNm,GenTq_kNm,RtAeroCp_-,RtAeroCt_-,region3\n";
  std::printf("fowtsim curve: %s\n  %6s %8s %8s %9s %9s %9s %7s %7s\n", case_path.c_str(), "wind", "rpm", "pitch",
              "GenPwr kW", "RotPwr kW", "Thrust kN", "Cp", "Ct");
  for (const auto& p : c) {
    const double rpm_r = p.op.rotor_speed_rads * 30.0 / kPi;
    f << p.wind_ms << ',' << rpm_r << ',' << p.op.pitch_rad * kRadToDeg << ',' << p.gen_power_W / 1e3 << ','
      << p.op.aero_power_W / 1e3 << ',' << p.op.thrust_N / 1e3 << ',' << p.op.aero_torque_Nm / 1e3 << ','
      << p.op.gen_torque_Nm / 1e3 << ',' << p.op.cp << ',' << p.op.ct << ',' << (p.op.region3 ? 1 : 0) << '\n';
    std::printf("  %6.2f %8.3f %8.3f %9.1f %9.1f %9.1f %7.4f %7.4f\n", p.wind_ms, rpm_r, p.op.pitch_rad * kRadToDeg,
                p.gen_power_W / 1e3, p.op.aero_power_W / 1e3, p.op.thrust_N / 1e3, p.op.cp, p.op.ct);
  }
  io::close_output(f, path);
  std::printf("-> %s_curve.csv\n", stem.c_str());
  return 0;
}

}  // namespace

Action add_curve(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand(
      "curve", "steady power, thrust, rotor speed, pitch vs wind (or --map: rotor Cp, Ct over TSR and pitch) -> CSV");
  auto a = std::make_shared<CurveArgs>();
  add_input_file(*cmd, a->case_path, "CASE.yaml", "the case file (its rotor and controller; docs/case_format.md)");
  add_output_dir(*cmd, a->out_dir, "<case>_curve.csv (or with --map <case>_aeromap.csv)");
  add_range(*cmd, "--wind", a->winds, "hub-height wind speeds [m/s] (default 3:25:1)");
  cmd->add_flag("--map", a->map, "the aero map instead: Cp and Ct of the rotor at --rpm over --tsr and --pitch");
  cmd->add_option_function<std::string>(
         "--rpm", [a](const std::string& s) { a->rpm = range("--rpm", s).front(); },
         "rotor speed of the --map [rpm], > 0")
      ->type_name("RPM");
  add_range(*cmd, "--tsr", a->tsr, "tip-speed ratios of the --map (default 2:16:0.5)");
  add_range(*cmd, "--pitch", a->pitch, "blade pitch angles of the --map [deg] (default -2:30:2)");
  add_case_overrides(*cmd, a->overrides);
  return [a] { return run_curve(*a); };
}

}  // namespace fowt::apps
