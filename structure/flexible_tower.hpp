#pragma once
/// \file A flexible tower on a moving base, reduced to its fixed-base modes (Craig-Bampton with a
/// single rigid interface node: the platform's six DOFs are the interface, the tower's elastic
/// motion relative to it is a sum of the fixed-base modes of the beam with the rotor-nacelle
/// assembly on top). ElastoDyn does the same with two fore-aft and two side-side modes; here the
/// modes come from the beam finite elements (with P-Delta), not from input polynomials.
///
/// Frames. The tower frame is the platform body frame translated to the tower base (`base_m`, body
/// frame), so beam axes = body axes. Absolute nodal displacements (small, body frame) are
/// u = T q_b + Phi eta, q_b the base motion. Each retained shape is scaled to a unit translation of
/// the top node in its dominant direction, so eta_k is the tower-top deflection of mode k [m]
/// (as ElastoDyn's TwFADOF1 ...). The generalised (modal) mass is then m_k = phi_k^T M phi_k.
///
/// Equations of the elastic DOFs (beam axes, a_b = base acceleration [linear; angular]):
///   diag(m_k) eta'' + B_eb a_b + diag(2 zeta_k omega_k m_k) eta' + diag(m_k omega_k^2) eta
///       = B_eb [g_b; 0] + Phi^T f_ext,            B_eb = Phi^T M_fT  (n x 6)
/// with g_b gravity in beam axes: tilting the base loads the modes through the same coupling
/// matrix as accelerating it. The base sees the reaction B_eb^T eta''. Velocity-dependent terms of
/// the moving frame on the elastic DOFs (Coriolis 2 w x u', centrifugal w x w x u) are neglected:
/// second order in small deflections times the platform's angular rate.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "core/wrench.hpp"
#include "structure/beam_model.hpp"
#include "structure/mass_properties.hpp"

namespace fowt::structure {

struct FlexibleTowerInput {
  BeamModelInput beam;                 ///< stations, mesh and tip body (the RNA), beam axes
  Vec3 base_m = Vec3::Zero();          ///< tower base in the platform body frame [m]
  int n_fore_aft = 2;                  ///< fixed-base bending modes about y kept (x deflection)
  int n_side_side = 2;                 ///< bending modes about x kept (y deflection)
  /// Damping ratio per retained mode (order: fore-aft 1.., side-side 1..) or one value for all.
  std::vector<double> damping_ratio = {0.01};
  bool operator==(const FlexibleTowerInput&) const = default;
};

/// A retained mode.
struct TowerMode {
  std::string name;        ///< "FA1", "FA2", "SS1", ...
  ModeKind kind;
  double freq_hz = 0.0;    ///< fixed-base frequency (with geometric stiffness)
  double damping_ratio = 0.0;
  double modal_mass_kg = 0.0;
  bool operator==(const TowerMode&) const = default;
};

class FlexibleTower {
 public:
  /// Validates, meshes, solves the fixed-base modes and keeps the requested ones. InputError if
  /// the beam has fewer bending modes of a kind than requested.
  static FlexibleTower create(const FlexibleTowerInput& in);

  int n_modes() const { return static_cast<int>(modes_.size()); }
  const std::vector<TowerMode>& modes() const { return modes_; }
  const BeamModel& beam() const { return beam_; }
  const Vec3& base_m() const { return base_; }
  double top_height_m() const { return beam_.node_z_m().back() - beam_.node_z_m().front(); }

  /// The undeformed tower and tip body as rigid masses in the platform body frame (the beam as one
  /// mass with its exact rigid 6x6, the tip body separately). The platform carries them.
  std::vector<RigidMass> rigid_masses() const;

  const VecX& modal_mass() const { return m_; }
  const VecX& modal_stiffness() const { return k_; }   ///< m_k omega_k^2
  const VecX& modal_damping() const { return c_; }     ///< 2 zeta_k omega_k m_k
  /// B_eb (n x 6): coupling of the elastic DOFs with the base acceleration [linear; angular].
  const MatX& base_coupling() const { return B_; }
  /// Rigid 6x6 mass of everything above the base, about the base node, beam axes.
  const Mat6& rigid_mass_about_base() const { return Mrig_; }
  /// Rigid 6x6 mass of the tip body about the top node, beam axes.
  const Mat6& tip_mass_about_top() const { return Mtip_; }

  /// Displacement [ux uy uz rx ry rz] of node `i` (0 = base) relative to the rigid base, beam axes.
  Vec6 node_deflection(int i, const VecX& eta) const;
  /// Shape of retained mode j at node i, [ux uy uz rx ry rz] per unit modal coordinate, beam axes.
  Vec6 mode_shape_at(int i, int j) const { return Phi_.block<6, 1>(6 * i, j); }
  /// Undeformed position of node i from the base, beam axes.
  Vec3 node_offset_m(int i) const;
  int n_nodes() const { return beam_.n_nodes(); }
  int top_node() const { return beam_.n_nodes() - 1; }
  /// Generalised force of a wrench applied at node i (force, moment about the deflected node, beam axes).
  VecX generalised_force(int i, const Wrench& w_beam) const;
  /// First moment of the deflection mass, sum m_j u_j [kg m] (beam axes): moves the tower's cog.
  Vec3 deflection_first_moment(const VecX& eta) const { return B_.leftCols<3>().transpose() * eta; }

  /// Loads the tower puts on the platform at the base node (about it, beam axes): gravity of the
  /// tower and tip body (with the weight moment of the deflection), minus their inertia (rigid
  /// base motion a_b with angular rate w_b, plus eta''), plus the external wrenches already summed
  /// about the base (`ext_about_base`). OpenFAST's TwrBs* sign: at rest Fz = -weight.
  Wrench base_loads(const Vec3& g_b, const Vec6& a_b, const Vec3& w_b, const VecX& eta_dd,
                    const VecX& eta, const Wrench& ext_about_base) const;
  /// Loads the tip body puts on the tower top (about the top node, beam axes), for the yaw-bearing
  /// channels: its gravity minus its inertia at the top node's acceleration, plus `ext_about_top`.
  Wrench top_loads(const Vec3& g_b, const Vec6& a_b, const Vec3& w_b, const VecX& eta_dd,
                   const Wrench& ext_about_top) const;

 private:
  BeamModel beam_;
  Vec3 base_ = Vec3::Zero();
  std::vector<TowerMode> modes_;
  MatX Phi_;   // n_dof x n (full, base rows zero)
  VecX m_, k_, c_;
  MatX B_;
  Mat6 Mrig_ = Mat6::Zero(), Mtip_ = Mat6::Zero();
};

}  // namespace fowt::structure
