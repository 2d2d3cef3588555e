#include "panel/panel_quadrature.hpp"

#include <cmath>

namespace fowt::panel {

std::vector<std::pair<Vec3, double>> panel_points(const PanelGeometry& g, int n) {
  std::vector<std::pair<Vec3, double>> out;
  auto rule = [&out](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = k == 0 ? a : k == 1 ? b : c;
      out.emplace_back((2.0 / 3.0) * p + (1.0 / 6.0) * (a + b + c - p), area / 3.0);
    }
  };
  for (int t = 1; t + 1 < g.n; ++t) {
    const Vec3 &a = g.v[0], &b = g.v[t], &c = g.v[t + 1];
    if (n <= 1) {
      rule(a, b, c);
      continue;
    }
    const Vec3 u = (b - a) / n, v = (c - a) / n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        const Vec3 p = a + i * u + j * v;
        rule(p, p + u, p + v);
        if (i + j + 1 < n) rule(p + u, p + u + v, p + v);
      }
  }
  return out;
}

int wave_subdivisions(const PanelGeometry& g, const Vec3& x) {
  const Vec3 image(g.centroid.x(), g.centroid.y(), -g.centroid.z());
  const bool on_surface = std::abs(x.z()) <= 1e-9 * std::max(1.0, g.diameter);
  return on_surface && (x - image).norm() < 2.0 * g.diameter ? 4 : 1;
}

}  // namespace fowt::panel
