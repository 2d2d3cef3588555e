// fowtsim mooring CASE.yaml [-o DIR] [--range M] [--n N]: the mooring system on its own at
// prescribed platform offsets (no dynamics): restoring force and line tensions vs surge, sway
// and heave offset, the 6x6 stiffness and the line shapes at zero offset, as CSV.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <string>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "coupling/assembly.hpp"
#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/output_file.hpp"
#include "mooring/quasi_static_mooring.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

struct MooringArgs {
  std::string case_path;
  std::string out_dir = ".";
  double range_m = 30.0;
  double n = 31;  ///< offsets per axis (checked to be an integer >= 3)
};

std::ofstream open_csv(const fs::path& p, const MooringArgs& a, const io::LoadedCase& c) {
  std::ofstream f = io::open_output(p.string(), "mooring");
  f << "# fowtsim " << FOWT_VERSION << "; case " << a.case_path << " (FNV-1a 64 " << c.content_hash << ")\n";
  f << std::setprecision(10);
  return f;
}

int run_mooring(const MooringArgs& a) {
  const io::LoadedCase c = io::read_case(a.case_path);  // validated by the mooring's one build
  if (!fowt::mooring::has_mooring(c.system.mooring)) throw InputError("mooring: " + a.case_path + " has no mooring (model: none)");
  std::unique_ptr<mooring::MooringModel> m = io::with_located_errors(c, [&] { return fowt::coupling::build_mooring(c.system); });
  io::require_output_dir(a.out_dir, "mooring");
  const std::string stem = fs::path(a.case_path).stem().string();
  const std::size_t nl = m->n_lines();

  // Offsets: the undisplaced pose (zero offset, identity orientation) moved along one axis.
  const fs::path off_path = fs::path(a.out_dir) / (stem + "_mooring_offsets.csv");
  {
    std::ofstream f = open_csv(off_path, a, c);
    f << "dof,offset_m,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm";
    for (std::size_t i = 0; i < nl; ++i) f << ",FAIRTEN" << i + 1 << "_N";
    for (std::size_t i = 0; i < nl; ++i) f << ",ANCHTEN" << i + 1 << "_N";
    f << "\n";
    const char* names[3] = {"surge", "sway", "heave"};
    const int n = static_cast<int>(a.n);
    for (int d = 0; d < 3; ++d) {
      for (int k = 0; k < n; ++k) {
        const double x = -a.range_m + 2.0 * a.range_m * k / (n - 1);
        RigidMotion p;
        p.position_m[d] = x;
        const Wrench w = m->loads(0.0, p);
        f << names[d] << "," << x << "," << w.force_N.x() << "," << w.force_N.y() << "," << w.force_N.z() << ","
          << w.moment_Nm.x() << "," << w.moment_Nm.y() << "," << w.moment_Nm.z();
        for (const auto& t : m->tensions()) f << "," << t.fairlead_N;
        for (const auto& t : m->tensions()) f << "," << t.anchor_N;
        f << "\n";
      }
    }
    io::close_output(f, off_path.string());
  }
  // Stiffness at zero offset.
  const fs::path k_path = fs::path(a.out_dir) / (stem + "_mooring_stiffness.csv");
  {
    const LinearContribution lin = m->linearise(RigidMotion{});
    std::ofstream f = open_csv(k_path, a, c);
    f << "# K = -d(Fx,Fy,Fz,Mx,My,Mz)/d(surge,sway,heave,roll,pitch,yaw) about the reference point; units N/m, N/rad, "
         "N m/m, N m/rad\n";
    f << "row,surge,sway,heave,roll,pitch,yaw\n";
    const char* names[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
    for (int i = 0; i < 6; ++i) {
      f << names[i];
      for (int j = 0; j < 6; ++j) f << "," << lin.stiffness(i, j);
      f << "\n";
    }
    io::close_output(f, k_path.string());
  }
  // Shapes at zero offset.
  const fs::path s_path = fs::path(a.out_dir) / (stem + "_mooring_shape.csv");
  {
    m->loads(0.0, RigidMotion{});
    std::ofstream f = open_csv(s_path, a, c);
    f << "line,node,x_m,y_m,z_m\n";
    if (const auto* q = dynamic_cast<const mooring::QuasiStaticMooring*>(m.get())) {
      for (std::size_t i = 0; i < nl; ++i) {
        const auto pts = q->line_shape(i, 20);
        for (std::size_t k = 0; k < pts.size(); ++k)
          f << i + 1 << "," << k << "," << pts[k].x() << "," << pts[k].y() << "," << pts[k].z() << "\n";
      }
    } else {
      f << "# " << m->name() << ": no line shapes\n";
    }
    io::close_output(f, s_path.string());
  }
  std::fprintf(stderr, "fowtsim mooring: %zu lines -> %s, %s, %s\n", nl, off_path.string().c_str(),
               k_path.string().c_str(), s_path.string().c_str());
  return 0;
}

}  // namespace

Action add_mooring(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand(
      "mooring", "mooring alone: restoring force and tensions vs offset, 6x6 stiffness, line shapes -> CSV");
  auto a = std::make_shared<MooringArgs>();
  add_input_file(*cmd, a->case_path, "CASE.yaml", "the case file (its mooring section; docs/case_format.md)");
  add_output_dir(*cmd, a->out_dir,
                 "<case>_mooring_offsets.csv, <case>_mooring_stiffness.csv and <case>_mooring_shape.csv");
  add_number(*cmd, "--range", a->range_m, "M", "offsets from -M to +M in surge, sway and heave [m] (default 30)");
  add_number(*cmd, "--n", a->n, "N", "offsets per axis, an integer >= 3 (default 31)");
  return [a] {
    if (!(a->range_m > 0.0)) throw InputError("mooring: --range must be > 0 m");
    if (a->n < 3 || a->n != std::floor(a->n)) throw InputError("mooring: --n must be an integer >= 3");
    return run_mooring(*a);
  };
}

}  // namespace fowt::apps
