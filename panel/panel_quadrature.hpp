#pragma once
/// \file The quadrature points of a flat panel for the smooth (wave) part of a Green function: the
/// panel's fan of triangles from its first vertex, each split into n x n similar triangles, 3 points
/// each (barycentric (2/3, 1/6, 1/6): exact for quadratics). n = 1 is the rule of the wave Green
/// functions near a panel's image; the lid of the irregular-frequency removal (x on the free
/// surface, on or beside the panel: the wave part's logarithm) takes n = 4.
#include <utility>
#include <vector>

#include "panel/panel_mesh.hpp"

namespace fowt::panel {

/// (point, weight) pairs, the weights summing to the panel's area.
std::vector<std::pair<Vec3, double>> panel_points(const PanelGeometry& g, int n = 1);

/// The subdivision the wave part needs at x: 4 on the free surface within two diameters of the
/// panel's image (the lid's rows), else 1.
int wave_subdivisions(const PanelGeometry& g, const Vec3& x);

}  // namespace fowt::panel
