// fowtsim stability CASE.yaml [-o DIR] [--plot] [--set KEY=VALUE ...]
// Static stability, intact and damaged (coupling/stability.hpp): the free-floating equilibrium of
// each condition, righting-arm curves about the case's heel axes with the wind heeling moment, and
// their classification measures -> DIR/<case>_stability_gz.csv, DIR/<case>_stability.csv (docs/flooding.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "apps/plot_runner.hpp"
#include "core/error.hpp"
#include "core/rotation.hpp"
#include "analysis/stability.hpp"
#include "analysis/stability_report.hpp"
#include "io/case_file.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {
std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
double deg(double rad) { return rad / kDegToRad; }

struct StabilityArgs {
  std::string case_path;
  std::string out_dir = ".";
  bool plot = false;
  std::vector<std::string> overrides;
};

int run_stability(const StabilityArgs& a) {
  const std::string& case_path = a.case_path;
  const std::string& out_dir = a.out_dir;
  const io::LoadedCase lc = io::read_case(case_path, a.overrides);  // validated by the report's one build
  const coupling::SystemDefinition& sys = lc.system;
  const analysis::StabilityReport report = io::with_located_errors(lc, [&] { return analysis::stability_report(sys, case_path); });
  const coupling::StabilityOptions& o = sys.stability;
  io::require_output_dir(out_dir, "stability");
  const std::string stem = (fs::path(out_dir) / fs::path(case_path).stem()).string();
  const std::string gz_path = stem + "_stability_gz.csv", sum_path = stem + "_stability.csv";
  std::ofstream gz = io::open_output(gz_path, "stability"), sum = io::open_output(sum_path, "stability");
  const std::string head = "# fowtsim stability " + case_path + " (FNV-1a 64 " + lc.content_hash +
                           "); free floating (no mooring), still water, free to trim; heel about the horizontal axis "
                           "at axis_deg from x\n";
  gz << head << "condition,axis_deg,heel_deg,gz_m,righting_moment_MNm,heeling_moment_MNm,heave_m,trim_deg,downflooding_freeboard_m\n";
  sum << head
      << "condition,axis_deg,displacement_t,gm_m,equilibrium_heel_deg,wind_mps,wind_heel_deg,second_intercept_deg,"
         "vanishing_deg,range_deg,downflooding_deg,curve_end_deg,area_righting_MNm_rad,area_heeling_MNm_rad,area_ratio,criterion\n";
  const bool has_windage = report.has_windage;
  for (const analysis::StabilityConditionReport& cr : report.conditions) {
    const analysis::StabilityCondition& c = cr.condition;
    if (cr.equilibrium) {
      const RigidMotion& eq = *cr.equilibrium;
      const Vec3 e = euler_from_rotation(eq.orientation);
      std::printf("%s: equilibrium heave %.4f m, roll %.3f deg, pitch %.3f deg (heel %.3f deg)\n", c.name.c_str(),
                  eq.position_m.z(), deg(e(0)), deg(e(1)), deg(std::acos(std::clamp(eq.orientation(2, 2), -1.0, 1.0))));
    } else {
      std::printf("%s: NO EQUILIBRIUM - %s\n", c.name.c_str(), cr.equilibrium_error.c_str());
    }
    const double wind = cr.wind_ms;
    for (std::size_t k = 0; k < cr.curves.size(); ++k) {
      const double axis = cr.axes_rad[k];
      const analysis::GzCurve& curve = cr.curves[k];
      for (const auto& pt : curve.points)
        gz << c.name << "," << num(deg(axis)) << "," << num(deg(pt.heel_rad)) << "," << num(pt.gz_m) << ","
           << num(pt.righting_moment_Nm / 1e6) << "," << num(pt.heeling_moment_Nm / 1e6) << "," << num(pt.heave_m) << ","
           << num(deg(pt.trim_rad)) << "," << num(pt.downflooding_freeboard_m) << "\n";
      const analysis::GzSummary& s = curve.summary;
      const bool judged = has_windage && std::isfinite(s.area_ratio);
      sum << c.name << "," << num(deg(axis)) << "," << num(s.displacement_kg / 1000) << "," << num(s.gm_m) << ","
          << num(deg(s.equilibrium_heel_rad)) << "," << (has_windage ? num(wind) : "") << "," << num(deg(s.wind_heel_rad)) << ","
          << num(deg(s.second_intercept_rad)) << "," << num(deg(s.vanishing_rad)) << "," << num(deg(s.range_rad)) << ","
          << num(deg(s.downflooding_rad)) << "," << num(deg(s.curve_end_rad)) << "," << num(s.area_righting / 1e6) << "," << num(s.area_heeling / 1e6) << ","
          << num(s.area_ratio) << "," << (judged ? (s.criterion_met ? "met" : "not met") : "n/a") << "\n";
      // The vanishing angle, or why there is none: GZ stays positive to the curve's end.
      const std::string vanishing = std::isfinite(s.vanishing_rad) ? num(deg(s.vanishing_rad)) + " deg"
                                                                    : "beyond " + num(deg(s.curve_end_rad)) + " deg (GZ > 0 to the curve's end)";
      const std::string downflooding = std::isfinite(s.downflooding_rad) ? num(deg(s.downflooding_rad)) + " deg" : "none";
      std::printf("  axis %5.1f deg: GM %.3f m, equilibrium heel %.2f deg, vanishing %s, downflooding %s", deg(axis), s.gm_m,
                  deg(s.equilibrium_heel_rad), vanishing.c_str(), downflooding.c_str());
      if (s.curve_end_rad < o.heel_max_rad - 1e-9)
        std::printf(", no trim equilibrium beyond %s deg", num(deg(s.curve_end_rad)).c_str());
      if (judged)
        std::printf(", wind %.1f m/s: heel %s deg, area ratio %.2f (%s %.2f)", wind, num(deg(s.wind_heel_rad)).c_str(),
                    s.area_ratio, s.criterion_met ? ">=" : "<", o.area_ratio_required);
      std::printf("\n");
    }
  }
  if (!has_windage) std::printf("(no wind heeling moment: the case's platform has no `windage`)\n");
  io::close_output(gz, gz_path);
  io::close_output(sum, sum_path);
  std::printf("-> %s\n-> %s\n", gz_path.c_str(), sum_path.c_str());
  if (a.plot) {
    const std::string png = stem + "_stability.png";
    run_plot_script("stability", {"stability", "--out", png, gz_path}, {fs::path(gz_path), fs::path(sum_path)});
    std::printf("-> %s\n", png.c_str());
  }
  return 0;
}

}  // namespace

Action add_stability(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand(
      "stability", "intact and damaged static stability: equilibrium, GZ curves, wind heeling, downflooding -> CSV");
  auto a = std::make_shared<StabilityArgs>();
  add_input_file(*cmd, a->case_path, "CASE.yaml", "the case file (its `stability:` and `flooding:`; docs/flooding.md)");
  add_output_dir(*cmd, a->out_dir, "<case>_stability_gz.csv and <case>_stability.csv");
  add_plot(*cmd, a->plot, "the GZ curves into <case>_stability.png");
  add_case_overrides(*cmd, a->overrides);
  return [a] { return run_stability(*a); };
}

}  // namespace fowt::apps
