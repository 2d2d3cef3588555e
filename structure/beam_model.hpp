#pragma once
/// \file A straight beam of varying section, meshed into BeamElements, with a rigid tip body:
/// global mass, elastic and geometric stiffness, fixed-base modes, and the mass coupling of its
/// elastic DOFs with a moving base (for the tower on the floating platform).
///
/// Beam frame: the axis is the beam frame's z axis (the tower frame of docs/conventions.md: fixed to
/// the platform at the tower base, x fore-aft, y side-side). Node i is at (0, 0, z_i), node 0 at
/// `base_z_m`, the last node at `top_z_m`. Global DOF of (node i, component c) = 6 i + c with
/// c = [ux uy uz rx ry rz] (BeamElement's order). Gravity acts along -z of the beam frame (an
/// upright beam); it enters only through the geometric stiffness (the static axial force).
#include <string>
#include <vector>

#include "core/types.hpp"
#include "structure/beam_element.hpp"
#include "structure/modal.hpp"

namespace fowt::structure {

/// Section properties at one station along the axis; linearly interpolated between stations (as
/// ElastoDyn does with its tower tables).
struct BeamStation {
  double z_m = 0.0;  ///< position along the axis, beam frame [m]; strictly increasing
  BeamSection section;
  bool operator==(const BeamStation&) const = default;
};

/// A rigid body carried by the top node (the rotor-nacelle assembly on a tower).
struct TipBody {
  double mass_kg = 0.0;
  Vec3 cog_m = Vec3::Zero();                 ///< centre of gravity from the top node, beam axes [m]
  Mat3 inertia_cog_kgm2 = Mat3::Zero();      ///< inertia tensor about its cog, beam axes [kg m^2]
  bool operator==(const TipBody&) const = default;
};

struct BeamModelInput {
  std::string source = "beam";               ///< file or key path, named in every error message
  std::vector<BeamStation> stations;         ///< must cover [base_z_m, top_z_m]
  double base_z_m = 0.0;                     ///< base node position along the axis [m]
  double top_z_m = 0.0;                      ///< top node position [m]; must be above the base
  int n_elements = 20;                       ///< uniform mesh; >= 1
  TipBody tip;                               ///< default: none
  double gravity_ms2 = 9.80665;              ///< acceleration of gravity along -z [m/s^2]; 0 = none
  double tip_axial_load_N = 0.0;             ///< extra compressive dead load at the top node [N]
  bool operator==(const BeamModelInput&) const = default;
};

/// Classification of a mode by where its kinetic energy (phi^T M phi over a DOF group) is.
enum class ModeKind { bending_x, bending_y, axial, torsion };  ///< bending_x = fore-aft on a tower

/// Immutable assembled model. All matrices are full (6 DOF per node, base node included) unless
/// the name says fixed_base (base node's six DOFs removed: rows/cols 6.. of the full ones).
class BeamModel {
 public:
  /// Validates (every problem collected, then one InputError naming `source` and the station),
  /// meshes and assembles.
  static BeamModel create(const BeamModelInput& in);

  int n_nodes() const { return static_cast<int>(node_z_m_.size()); }
  int n_dof() const { return 6 * n_nodes(); }
  static int dof(int node, int component) { return 6 * node + component; }
  int top_dof(int component) const { return dof(n_nodes() - 1, component); }
  const std::vector<double>& node_z_m() const { return node_z_m_; }
  const std::vector<BeamElement>& elements() const { return elements_; }
  /// Static axial force per element at its midpoint, tension > 0 [N] (gravity of the beam above,
  /// the tip body's weight and tip_axial_load_N).
  const std::vector<double>& element_axial_force_N() const { return axial_N_; }
  double beam_mass_kg() const { return beam_mass_kg_; }
  const TipBody& tip() const { return tip_; }

  /// Consistent mass, the tip body's 6x6 rigid mass matrix about the top node added:
  /// [[m 1, -m [c]x], [m [c]x, I_cog - m [c]x [c]x]] (c = tip.cog_m).
  const MatX& mass() const { return M_; }
  /// Elastic stiffness.
  const MatX& elastic_stiffness() const { return K_; }
  /// Geometric stiffness of the static gravity state: sum of BeamElement::geometric_stiffness with
  /// the element axial forces, plus the tip body's gravity-moment stiffness on the top rotations,
  /// sym((F.c) 1 - c F^T), F = (0, 0, -m_tip g) (= -m_tip g c_z on rx, ry: an upright pendulum).
  const MatX& geometric_stiffness() const { return Kg_; }

  MatX mass_fixed_base() const;
  /// K (+ Kg if `with_geometric`), base removed.
  MatX stiffness_fixed_base(bool with_geometric = true) const;

  /// Static deflection of the fixed-base beam under full-size nodal loads `f_full` (the base rows
  /// are ignored); returns a full-size vector with zero base rows.
  VecX static_deflection_fixed_base(const VecX& f_full, bool with_geometric = true) const;

  /// Fixed-base natural modes; shapes expanded to full size (zero base rows), mass-normalised.
  ModalResult modes_fixed_base(int n_modes = 0, bool with_geometric = true) const;

  /// Where a full-size shape's kinetic energy is: bending in x (ux, ry), in y (uy, rx), axial, torsion.
  ModeKind classify(const VecX& shape_full) const;

  // --- coupling with a moving base (the platform) ---------------------------------------------
  /// Rigid-body influence matrix T (n_dof x 6): nodal displacements of a rigid motion of the base
  /// node, [translation; small rotation] in beam axes. Node i rows: [1, -[r_i]x; 0, 1], r_i =
  /// (0, 0, z_i - base_z). The tip body needs no extra rows: it is lumped into the top node.
  MatX rigid_body_influence() const;
  /// T^T M T: the 6x6 mass matrix of the undeformed beam plus tip body about the base node, beam
  /// axes (the tower's share of the platform's rigid-body mass matrix).
  Mat6 rigid_mass_about_base() const;
  /// M_fT = M[free, :] T (n_free x 6), free = the non-base DOFs: inertial coupling between the
  /// base accelerations and the elastic DOFs. With absolute nodal displacements u = T q_b + [0; q_e]
  /// the mass matrix of [q_b; q_e] is [[T^T M T, M_fT^T], [M_fT, M_ff]], so the elastic equations
  /// read M_ff q_e'' + M_fT q_b'' + C_ff q_e' + K_ff q_e = f_e. Beam axes; q_b'' is the base
  /// acceleration expressed in the moving base frame. Velocity-dependent (centrifugal, gyroscopic)
  /// terms of the moving frame are not included (second order in small elastic deflections times
  /// the platform's angular rate); gravity in the moving frame is the coupling's job.
  MatX inertial_coupling() const;

 private:
  std::vector<double> node_z_m_;
  std::vector<BeamElement> elements_;
  std::vector<double> axial_N_;
  double beam_mass_kg_ = 0.0;
  double base_z_m_ = 0.0;
  TipBody tip_;
  MatX M_, K_, Kg_;
};

}  // namespace fowt::structure
