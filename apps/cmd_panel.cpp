// fowtsim panel MESH.gdf [--limits] [--rho R] [--allow-open] [--max-aspect A] [--omega LIST -o DIR/NAME]
// The panel method's first slice (panel/, issue #29): a WAMIT low-order mesh read and checked
// (panel counts, symmetry, displaced volume, waterplane area, centre of buoyancy, the mesh checks'
// warnings; errors exit 2), and with --limits the Rankine added-mass matrices at zero and
// infinite frequency (panel/rigid_modes.hpp); with --omega the added mass and damping at those
// frequencies (panel/radiation.hpp), written with -o as WAMIT's NAME.1 (and NAME.hst from the
// mesh's hydrostatics) for the potential-flow hull to read. docs/panel.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "hydro/potential_flow_coefficients.hpp"
#include "io/wamit_first_order_write.hpp"
#include "panel/gdf_file.hpp"
#include "panel/hydrostatics.hpp"
#include "panel/mesh_check.hpp"
#include "panel/radiation.hpp"
#include "panel/rigid_modes.hpp"

namespace fowt::apps {
namespace {

struct PanelArgs {
  std::string mesh, omega, headings, output, depth;
  bool limits = false, allow_open = false, lid = false;
  double rho = 1025.0, max_aspect = 20.0;
};

void print_matrix(const char* title, const Mat6& a) {
  std::printf("%s [kg, kg m, kg m^2]\n", title);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) std::printf(" %13.5e", a(i, j));
    std::printf("\n");
  }
}

/// "A:B:S" (A to B in steps of S, B included to within S/1000) or "w1,w2,...": finite (and > 0
/// for frequencies).
std::vector<double> parse_list(const std::string& spec, const char* option, bool positive) {
  auto fail = [&](const std::string& why) {
    throw InputError(std::string("panel: ") + option + " '" + spec + "': " + why + "; expected START:STOP:STEP or a list a,b,..." +
                     (positive ? " of frequencies > 0 [rad/s]" : " of headings [deg]"));
  };
  auto number = [&](const std::string& t) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      fail("'" + t + "' is not a number");
    }
    if (used != t.size() || !std::isfinite(v)) fail("'" + t + "' is not a number");
    return v;
  };
  std::vector<std::string> parts;
  const char sep = spec.find(':') != std::string::npos ? ':' : ',';
  std::size_t b = 0;
  for (std::size_t e; (e = spec.find(sep, b)) != std::string::npos; b = e + 1) parts.push_back(spec.substr(b, e - b));
  parts.push_back(spec.substr(b));
  std::vector<double> w;
  if (sep == ':') {
    if (parts.size() != 3) fail("three numbers separated by ':' expected");
    const double lo = number(parts[0]), hi = number(parts[1]), step = number(parts[2]);
    if (!(step > 0.0) || !(hi >= lo)) fail("STEP must be > 0 and STOP >= START");
    const auto n = static_cast<long>(std::floor((hi - lo) / step + 1e-3));
    if (n > 100000) fail("more than 100000 frequencies");
    for (long k = 0; k <= n; ++k) w.push_back(lo + static_cast<double>(k) * step);
  } else {
    for (const std::string& t : parts) w.push_back(number(t));
  }
  if (positive)
    for (double x : w)
      if (!(x > 0.0)) fail("frequency " + std::to_string(x) + " is not > 0");
  return w;
}

void progress_bar(std::size_t done, std::size_t total) {
  std::fprintf(stderr, "\rfowtsim panel: frequency %zu of %zu", done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

/// --depth: a depth > 0 [m]; "inf", "infinite" or a negative value (WAMIT's HBOT < 0) for deep water.
double parse_depth(const std::string& spec) {
  if (spec.empty() || spec == "inf" || spec == "infinite") return std::numeric_limits<double>::infinity();
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(spec, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != spec.size() || std::isnan(v) || v == 0.0)
    throw InputError("panel: --depth '" + spec + "': expected the water depth > 0 [m], or inf (deep water; also a negative value, as WAMIT's HBOT)");
  return v < 0.0 ? std::numeric_limits<double>::infinity() : v;
}

std::string depth_text(double depth) {
  char b[32];
  std::snprintf(b, sizeof b, "%g m", depth);
  return b;
}

int run_panel(const PanelArgs& a) {
  if (!(a.rho > 0.0)) throw InputError("panel: --rho " + std::to_string(a.rho) + "; expected a density > 0");
  const double depth = parse_depth(a.depth);
  const bool finite_depth = std::isfinite(depth);
  const panel::GdfFile g = panel::read_gdf(a.mesh);
  panel::MeshCheckOptions opt;
  opt.allow_open = a.allow_open;
  opt.max_aspect_ratio = a.max_aspect;
  const panel::MeshCheck c = panel::check_mesh(g.mesh, opt);
  const panel::MeshVolumes v = panel::displaced_volume(g.mesh);
  const Vec3 cb = panel::centre_of_buoyancy(g.mesh);
  std::printf("mesh %s: %s\n", a.mesh.c_str(), g.title.c_str());
  std::printf("  ULEN %g m, GRAV %g m/s^2, symmetry: %s\n", g.ulen, g.gravity,
              g.mesh.symmetric_x && g.mesh.symmetric_y ? "x = 0 and y = 0"
              : g.mesh.symmetric_x                     ? "x = 0"
              : g.mesh.symmetric_y                     ? "y = 0"
                                                       : "none");
  std::printf("  panels: %zu given (%zu wetted, %zu lid at z = 0, %zu triangles)\n", g.mesh.panels.size(), c.wetted_panels,
              c.lid_panels, c.triangles);
  std::printf("  panel area %.4g to %.4g m^2, largest aspect ratio %.3g, open edges %zu\n", c.min_area, c.max_area, c.max_aspect,
              c.open_edges);
  std::printf("  displaced volume (VOLX, VOLY, VOLZ): %.6g %.6g %.6g m^3\n", v.x, v.y, v.z);
  std::printf("  waterplane area: %.6g m^2; centre of buoyancy: (%.6g, %.6g, %.6g) m\n", panel::waterplane_area(g.mesh), cb.x(),
              cb.y(), cb.z());
  for (const std::string& w : c.warnings) std::fprintf(stderr, "fowtsim panel: warning: %s\n", w.c_str());
  panel::require_valid_mesh(g.mesh, opt);
  const std::vector<double> omega = a.omega.empty() ? std::vector<double>{} : parse_list(a.omega, "--omega", true);
  std::vector<double> beta = a.headings.empty() ? std::vector<double>{} : parse_list(a.headings, "--headings", false);
  if (!beta.empty() && omega.empty()) throw InputError("panel: --headings " + a.headings + " needs --omega (the frequencies)");
  if (!a.output.empty() && omega.empty()) throw InputError("panel: -o " + a.output + " needs --omega (the frequencies to write)");
  if (a.lid && omega.empty()) throw InputError("panel: --lid needs --omega (the irregular frequencies are those of finite frequencies)");
  if (a.limits) {
    const panel::RigidModeOptions ro{a.rho, Vec3::Zero()};
    std::printf("added mass, rho %g kg/m^3, about the mesh's origin (Rankine source panels, symmetry used):\n", a.rho);
    if (!finite_depth) print_matrix("zero frequency", panel::limit_added_mass(g.mesh, panel::FreeSurface::zero_frequency, ro));
    print_matrix("infinite frequency", panel::limit_added_mass(g.mesh, panel::FreeSurface::infinite_frequency, ro, depth));
  }
  if (!omega.empty()) {
    panel::RadiationOptions rad{a.rho, g.gravity, Vec3::Zero(), {}, depth, a.lid};
    for (double b : beta) rad.headings_rad.push_back(b * kDegToRad);
    const panel::RadiationResult r = panel::solve_radiation(g.mesh, omega, rad, progress_bar);
    hydro::RadiationCoefficients c;
    c.omega_rads = r.omega;
    c.added_mass = r.added_mass;
    c.damping = r.damping;
    const panel::RigidModeOptions ro{a.rho, Vec3::Zero()};
    // In finite depth the zero-frequency limit is left out (its image series diverges; the .1 has no
    // PER = -1 rows), the infinite-frequency one has the bottom's images.
    if (!finite_depth) c.added_mass_zero = panel::limit_added_mass(g.mesh, panel::FreeSurface::zero_frequency, ro);
    c.added_mass_infinite = panel::limit_added_mass(g.mesh, panel::FreeSurface::infinite_frequency, ro, depth);
    c.has_zero = !finite_depth;
    c.has_infinite = true;
    std::printf("radiation: %zu frequencies, %zu panels (symmetry unfolded), rho %g kg/m^3, g %g m/s^2, depth %s%s\n", omega.size(),
                r.panels, a.rho, g.gravity, finite_depth ? depth_text(depth).c_str() : "infinite",
                a.lid ? ", irregular frequencies removed (lid)" : "");
    for (std::size_t k = 0; k < omega.size(); ++k)
      std::printf("  omega %8.4f rad/s: A11 %13.5e A33 %13.5e A55 %13.5e  B11 %13.5e B33 %13.5e B55 %13.5e\n", omega[k],
                  r.added_mass[k](0, 0), r.added_mass[k](2, 2), r.added_mass[k](4, 4), r.damping[k](0, 0), r.damping[k](2, 2),
                  r.damping[k](4, 4));
    if (!a.output.empty()) {
      const std::filesystem::path base(a.output);
      std::error_code ec;
      if (base.has_parent_path()) std::filesystem::create_directories(base.parent_path(), ec);
      if (ec) throw OutputError("panel: -o " + a.output + ": cannot create " + base.parent_path().string() + ": " + ec.message());
      hydro::HydrostaticCoefficients h;
      h.stiffness = panel::hydrostatic_stiffness(g.mesh, a.rho, g.gravity);
      io::write_wamit_radiation(a.output + ".1", c, g.ulen, a.rho);
      io::write_wamit_hydrostatics(a.output + ".hst", h, g.ulen, a.rho, g.gravity);
      std::printf("wrote %s.1, %s.hst", a.output.c_str(), a.output.c_str());
      if (!beta.empty()) {
        hydro::ExcitationCoefficients x;
        x.omega_rads = r.omega;
        x.heading_rad = rad.headings_rad;
        for (std::size_t h = 0; h < beta.size(); ++h)
          for (std::size_t k = 0; k < omega.size(); ++k) x.x.push_back(r.excitation[k][h]);
        io::write_wamit_excitation(a.output + ".3", x, g.ulen, a.rho, g.gravity);
        std::printf(", %s.3", a.output.c_str());
      }
      std::printf(" (WAMIT's non-dimensional form, ULEN %g m)\n", g.ulen);
    }
  }
  return 0;
}

}  // namespace

Action add_panel(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("panel", "a panel mesh (WAMIT .gdf) checked, and its added-mass limits (docs/panel.md)");
  auto a = std::make_shared<PanelArgs>();
  cmd->add_option("mesh", a->mesh, "the mesh: a WAMIT low-order geometric data file")->required()->type_name("MESH.gdf");
  cmd->add_flag("--limits", a->limits, "also solve for the added mass at zero and infinite frequency");
  cmd->add_option("--rho", a->rho, "water density [kg/m^3] (default 1025)")->type_name("R");
  cmd->add_option("--omega", a->omega, "solve the radiation problem at these frequencies [rad/s]: START:STOP:STEP or w1,w2,...")
      ->type_name("LIST");
  cmd->add_option("--headings", a->headings,
                  "also solve the diffraction problem for waves travelling towards these headings [deg]: START:STOP:STEP or b1,b2,...")
      ->type_name("LIST");
  cmd->add_option("-o,--output", a->output, "write WAMIT's DIR/NAME.1, DIR/NAME.hst (and DIR/NAME.3 with --headings; needs --omega)")->type_name("DIR/NAME");
  cmd->add_option("--depth", a->depth,
                  "water depth [m] (default inf: deep water; a negative value, as WAMIT's HBOT, is deep water too)")
      ->type_name("H");
  cmd->add_flag("--lid", a->lid,
                "remove the irregular frequencies (WAMIT's IRR = 1): a lid on the interior free surface, the mesh's own lid panels or "
                "one generated from the waterline");
  cmd->add_flag("--allow-open", a->allow_open, "edges with no neighbour are warnings, not errors");
  cmd->add_option("--max-aspect", a->max_aspect, "warn above this panel aspect ratio, longest edge^2 / area (default 20)")
      ->type_name("A");
  return [a] { return run_panel(*a); };
}

}  // namespace fowt::apps
