#pragma once
/// \file The elastic blades' deflection at the BEM's nodes (coupling/elastic_blades.hpp makes it
/// from the blade modes; RotorKinematics::deflection points to it; null = rigid blades). Per node,
/// in the node's undeflected blade frame (rotor_aero.hpp: e_n out of plane, + downwind, e_t in
/// plane, + in the direction of rotation): the displacement of the aerodynamic centre, its rate
/// relative to the rotating blade frame, and the out-of-plane slope d(d_n)/ds.
///
/// What the BEM does with it (RotorAero::node_inflow, integrate_loads): the node sits at the
/// deflected position (the rotation about the shaft and the shaft frame's motion act on it there),
/// its deflection rate is subtracted from the relative wind (the modes' aerodynamic damping), and
/// the flapwise slope turns the element's normal about e_t (a local cone: e_n' = e_n - slope e_s,
/// normalised), along which Vx is taken and the normal force acts. The in-plane slope (a local
/// sweep) and the torsion are neglected.
#include <vector>

namespace fowt::aero {

struct BladeNodeDeflection {
  double d_n_m = 0.0, d_t_m = 0.0;       ///< displacement along e_n, e_t [m]
  double v_n_ms = 0.0, v_t_ms = 0.0;     ///< its rate, rotating frame [m/s]
  double slope_n = 0.0;                  ///< d(d_n)/ds, the flapwise slope [-]
  bool operator==(const BladeNodeDeflection&) const = default;
};

struct BladeDeflection {
  int n_blades = 0, n_nodes = 0;
  std::vector<BladeNodeDeflection> nodes;  ///< blade-major, as RotorAeroOutput::nodes
  const BladeNodeDeflection& node(int blade, int j) const { return nodes[static_cast<std::size_t>(blade * n_nodes + j)]; }
  BladeNodeDeflection& node(int blade, int j) { return nodes[static_cast<std::size_t>(blade * n_nodes + j)]; }
  bool operator==(const BladeDeflection&) const = default;
};

}  // namespace fowt::aero
