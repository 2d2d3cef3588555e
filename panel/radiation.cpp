#include "panel/radiation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "panel/finite_depth_green_function.hpp"
#include "panel/rigid_modes.hpp"
#include "panel/wave_green_function.hpp"

namespace fowt::panel {

RadiationResult solve_radiation(const PanelMesh& mesh, const std::vector<double>& omega, const RadiationOptions& opt,
                                void (*progress)(std::size_t, std::size_t)) {
  if (!(opt.gravity > 0.0)) throw InputError("panel radiation: gravity " + std::to_string(opt.gravity) + "; expected > 0");
  for (double w : omega)
    if (!(w > 0.0) || !std::isfinite(w))
      throw InputError("panel radiation: frequency " + std::to_string(w) + " rad/s; expected a finite frequency > 0");
  if (!(opt.depth > 0.0)) throw InputError("panel radiation: depth " + std::to_string(opt.depth) + " m; expected > 0 (or infinite)");
  if (std::isfinite(opt.depth)) {
    double zmin = 0.0;
    for (const Panel& p : mesh.panels)
      for (const Vec3& v : p.v) zmin = std::min(zmin, v.z());
    if (zmin < -opt.depth)
      throw InputError((mesh.source.empty() ? std::string("panel radiation: the mesh") : mesh.source + ": the mesh") + " reaches z = " +
                       std::to_string(zmin) + " m, below the sea bed at depth " + std::to_string(opt.depth) + " m (--depth)");
  }
  RadiationResult r;
  r.omega = omega;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double w = omega[i];
    const double nu = w * w / opt.gravity;
    std::unique_ptr<GreenFunction> g;
    if (std::isfinite(opt.depth)) g = std::make_unique<FiniteDepthGreenFunction>(nu, opt.depth);
    else g = std::make_unique<WaveGreenFunction>(nu);
    const IncidentWaves waves{w, opt.gravity, opt.headings_rad, opt.depth};
    const RigidModeSolution s = solve_rigid_modes(mesh, *g, {opt.density, opt.reference, opt.irregular_lid}, opt.headings_rad.empty() ? nullptr : &waves);
    if (!opt.headings_rad.empty()) r.excitation.push_back(s.excitation), r.haskind.push_back(s.haskind);
    r.added_mass.push_back(s.pressure_integral.real());
    r.damping.push_back(-w * s.pressure_integral.imag());
    r.panels = s.panels;
    if (progress) progress(i + 1, omega.size());
  }
  return r;
}

}  // namespace fowt::panel
