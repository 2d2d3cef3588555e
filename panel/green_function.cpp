#include "panel/green_function.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "panel/source_panel.hpp"

namespace fowt::panel {

const char* to_string(FreeSurface f) {
  switch (f) {
    case FreeSurface::unbounded: return "unbounded fluid";
    case FreeSurface::zero_frequency: return "zero frequency (rigid free surface)";
    case FreeSurface::infinite_frequency: return "infinite frequency (phi = 0 on the free surface)";
  }
  return "?";
}

RankineGreenFunction::RankineGreenFunction(FreeSurface fs, double far_ratio, double depth) : fs_(fs), far_ratio_(far_ratio), depth_(depth) {
  if (std::isfinite(depth) && !(depth > 0.0)) throw InputError("Rankine Green function: depth " + std::to_string(depth) + " m; expected > 0");
  if (std::isfinite(depth) && fs != FreeSurface::infinite_frequency)
    throw InputError(std::string("Rankine Green function: ") + to_string(fs) +
                     " in finite depth is not available (only the infinite-frequency limit)");
}

std::string RankineGreenFunction::name() const {
  return std::string("Rankine, ") + to_string(fs_) + (std::isfinite(depth_) ? ", depth " + std::to_string(depth_) + " m" : "");
}

void RankineGreenFunction::real_influence(const PanelGeometry& g, const Vec3& x, bool self, double& phi, Vec3& grad) const {
  const SourceIntegral d = source_integral(g, x, self, far_ratio_);
  phi = d.phi;
  grad = d.grad;
  if (fs_ == FreeSurface::unbounded) return;
  // The image of the panel in z = 0 seen from x is the panel seen from x's image.
  const double s = fs_ == FreeSurface::zero_frequency ? 1.0 : -1.0;
  const Vec3 xi(x.x(), x.y(), -x.z());
  const SourceIntegral im = source_integral(g, xi, false, far_ratio_);
  phi += s * im.phi;
  grad += s * Vec3(im.grad.x(), im.grad.y(), -im.grad.z());
  if (!std::isfinite(depth_)) return;
  // The bottom's images (m != 0): the panel translated by 2 m h seen from x, i.e. the panel seen
  // from x - 2 m h; the reflected one seen from x's reflection 2 m h - z.
  for (int m = -30; m <= 30; ++m) {
    if (m == 0) continue;
    const double sign = (m % 2 == 0) ? 1.0 : -1.0, t = 2.0 * m * depth_;
    const SourceIntegral a = source_integral(g, Vec3(x.x(), x.y(), x.z() - t), false, far_ratio_);
    const SourceIntegral b = source_integral(g, Vec3(x.x(), x.y(), t - x.z()), false, far_ratio_);
    phi += sign * (a.phi - b.phi);
    grad += sign * (a.grad - Vec3(b.grad.x(), b.grad.y(), -b.grad.z()));
  }
}

Influence RankineGreenFunction::influence(const PanelGeometry& g, const Vec3& x, bool self) const {
  double phi;
  Vec3 grad;
  real_influence(g, x, self, phi, grad);
  return {phi, grad.cast<std::complex<double>>()};
}

}  // namespace fowt::panel
