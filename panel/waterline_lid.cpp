#include "panel/waterline_lid.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "panel/mesh_generation.hpp"

namespace fowt::panel {
namespace {

std::string where(const PanelMesh& m) { return m.source.empty() ? std::string("mesh") : m.source; }

std::string point(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g)", v.x(), v.y(), v.z());
  return b;
}

}  // namespace

PanelMesh waterline_lid(const PanelMesh& mesh) {
  const PanelMesh full = unfold_symmetry(wetted_part(mesh));
  const double tol = 1e-6 * std::max(mesh_scale(mesh), 1e-3);
  // The waterline edges, in the panels' order (each edge once: the surface is cut at z = 0).
  struct Edge {
    Vec3 a, b;
    int line;
  };
  std::vector<Edge> edges;
  for (const Panel& p : full.panels) {
    std::vector<Vec3> v;
    for (const Vec3& x : p.v)
      if (v.empty() || (x - v.back()).norm() > tol) v.push_back(x);
    if (v.size() > 1 && (v.front() - v.back()).norm() <= tol) v.pop_back();
    for (std::size_t k = 0; k < v.size(); ++k) {
      const Vec3 &a = v[k], &b = v[(k + 1) % v.size()];
      if (std::abs(a.z()) <= tol && std::abs(b.z()) <= tol) edges.push_back({a, b, p.source_line});
    }
  }
  PanelMesh lid;
  lid.source = mesh.source;
  std::vector<bool> used(edges.size(), false);
  for (std::size_t s = 0; s < edges.size(); ++s) {
    if (used[s]) continue;
    // Chain the loop from edge s.
    std::vector<Vec3> loop;
    std::size_t e = s;
    while (true) {
      used[e] = true;
      loop.push_back(edges[e].a);
      if ((edges[e].b - edges[s].a).norm() <= tol) break;
      std::size_t next = edges.size();
      for (std::size_t k = 0; k < edges.size(); ++k)
        if (!used[k] && (edges[k].a - edges[e].b).norm() <= tol) {
          next = k;
          break;
        }
      if (next == edges.size())
        throw InputError(where(mesh) + (edges[e].line > 0 ? ":" + std::to_string(edges[e].line) : std::string()) +
                         ": the waterline does not close at " + point(edges[e].b) +
                         " (no wetted panel's edge at z = 0 starts there); expected closed waterlines to put the irregular-frequency lid on");
      e = next;
    }
    if (loop.size() < 3) continue;
    // Counter-clockwise seen from above (the lid's normal +z), its centre and size.
    double area2 = 0.0, perimeter = 0.0;
    Vec3 c = Vec3::Zero();
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const Vec3 &a = loop[k], &b = loop[(k + 1) % loop.size()];
      area2 += a.x() * b.y() - b.x() * a.y();
      perimeter += (b - a).norm();
      c += a;
    }
    if (area2 < 0.0) std::reverse(loop.begin(), loop.end());
    c /= static_cast<double>(loop.size());
    c.z() = 0.0;
    double radius = 0.0;
    for (const Vec3& a : loop) radius += (a - c).norm() / static_cast<double>(loop.size());
    const int rings = std::max(1, static_cast<int>(std::lround(radius / (perimeter / static_cast<double>(loop.size())))));
    auto ring = [&](int k, std::size_t i) {
      Vec3 p = c + (1.0 - static_cast<double>(k) / rings) * (loop[i % loop.size()] - c);
      p.z() = 0.0;
      return p;
    };
    for (int k = 0; k < rings; ++k)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        Panel p;
        p.v = k + 1 < rings ? std::array<Vec3, 4>{ring(k, i), ring(k, i + 1), ring(k + 1, i + 1), ring(k + 1, i)}
                            : std::array<Vec3, 4>{ring(k, i), ring(k, i + 1), c, c};
        const PanelGeometry g = panel_geometry(p);
        if (!(g.area > 0.0) || g.normal.z() < 0.5)
          throw InputError(where(mesh) + ": the waterline loop through " + point(loop[i]) +
                           " is not star-shaped about its centre " + point(c) +
                           "; the irregular-frequency lid cannot be generated (give the lid panels at z = 0 in the mesh)");
        lid.panels.push_back(p);
      }
  }
  if (lid.panels.empty()) throw InputError(where(mesh) + ": no waterline (no wetted panel's edge at z = 0) to put the irregular-frequency lid on");
  if (mesh.symmetric_x || mesh.symmetric_y) {
    PanelMesh part = symmetric_part(lid, mesh.symmetric_x, mesh.symmetric_y);
    part.source = mesh.source;
    return part;
  }
  return lid;
}

}  // namespace fowt::panel
