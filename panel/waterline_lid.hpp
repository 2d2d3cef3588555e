#pragma once
/// \file The interior free surface of a floating body, panelled: the lid of the extended boundary
/// integral equations that remove the irregular frequencies (WAMIT's IRR = 1 analogue; Lee, Newman
/// & Zhu 1996, "An extended boundary integral equation method for the removal of irregular
/// frequency effects", Int. J. Numer. Meth. Fluids 23). The waterline of the wetted surface (the
/// panel edges with both ends at z = 0, the symmetry unfolded) is chained into closed loops; each
/// loop is filled by rings of quadrilaterals towards its vertices' mean and triangles at the
/// centre, as many rings as the loop's mean radius holds of its mean edge length, so the lid's
/// panels are about the size of the waterline's. Each loop must be star-shaped about that centre
/// (columns, circles, convex waterlines): InputError otherwise, as for a waterline that does not close.
#include "panel/panel_mesh.hpp"

namespace fowt::panel {

/// The lid panels (all at z = 0, normals +z) of the mesh's wetted surface, in the mesh's symmetry:
/// with ISX / ISY set, only the x >= 0 / y >= 0 part, flags as the mesh's. The mesh's own lid
/// panels, if it has any, are ignored here (rigid_modes.hpp uses them instead of generating).
PanelMesh waterline_lid(const PanelMesh& mesh);

}  // namespace fowt::panel
