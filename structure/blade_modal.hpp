#pragma once
/// \file The elastic blade as ElastoDyn models it (Jonkman's ElastoDyn theory; OpenFAST
/// modules/elastodyn, routine Coeff): three modal DOFs per blade, flap 1, flap 2 and edge 1, whose
/// shapes are the blade file's polynomials phi(x) = sum_{p=2..6} c_p x^p, x = r / L (r from the
/// root, L = TipRad - HubRad), each normalised to a unit tip deflection.
///
/// Discretisation, as ElastoDyn's: BldNodes equal elements of length dr = L / n, one node at the
/// centre of each, the file's distributed properties interpolated linearly in BlFract at the nodes
/// (mass x AdjBlMs, flap stiffness x AdjFlSt, edge stiffness x AdjEdSt: the caller applies the
/// factors), integrals as sums over the nodes.
///
/// The pretwist. A mode's polynomial is its curvature in the blade's principal axes, which turn
/// with the structural twist theta_s(r). The displacement in the (pitched, untwisted) blade frame,
/// x out of the rotor plane (downwind), y in it, is that curvature rotated by theta_s and integrated
/// twice from the root (ElastoDyn's "twisted shape functions" Phi, Psi):
///   flap k: (X'', Y'') = phi_k'' (cos theta_s, -sin theta_s),  edge: (X'', Y'') = phi_e'' (sin theta_s, cos theta_s).
/// The elastic stiffness stays in the principal axes (no flap-edge stiffness coupling), the mass
/// sees the twisted displacements, so the twist couples flap and edge through the mass matrix.
///
/// Generalised matrices (DOF order flap 1, flap 2, edge 1):
///   M_ij = sum m dr (X_i X_j + Y_i Y_j) + m_tip (X_i X_j + Y_i Y_j)(tip)       (ElastoDyn's equations of motion)
///   K: KBF_ij = sqrt(t_i t_j) sum EI_flap dr phi_i'' phi_j'' (t = FlStTunr), KBE = sum EI_edge dr phi_e''^2
///   C: CBF_ij = zeta_j KBF_ij / (pi f_j), CBE = zeta_e KBE / (pi f_e), f the frequency without tip mass
///      and without rotation (ElastoDyn's FreqBF(:,1), FreqBE(:,1))
///   centrifugal stiffening at rotor speed W: W^2 Kc, Kc_ij = sum FMomAbvNd dr (X_i' X_j' + Y_i' Y_j'),
///      FMomAbvNd(r) = int_r^L m(s) (HubRad + s) ds + m_tip TipRad (ElastoDyn's first mass moment
///      above a node about the rotor axis; precone neglected, cos^2 2.5 deg = 0.998): the work of the
///      centrifugal force through the blade's axial shortening (ElastoDyn's AxRedBld)
///   spin softening: -W^2 S, S_ij = sum m dr e_i e_j + tip, e = -sin(pitch) X + cos(pitch) Y the
///      displacement in the rotor plane (a mass moved in the plane of rotation away from the blade
///      axis is pulled further out): ElastoDyn's kinematics carry it; its summary's KBECent does not.
/// Gravity: ElastoDyn applies it through the same kinematics, a generalised force (the weight on
/// the twisted shapes, once per revolution) and an axial-shortening stiffness whose sign follows
/// the blade's azimuth (zero mean over a revolution): `gravity_force`, `axial_stiffness`. The
/// rotating-frame natural frequencies (`modes_at`) leave it out, as a Campbell diagram does.
/// Coriolis: with no precone, the Coriolis force of a bending velocity is along the blade axis,
/// second order in the deflection (not in the linear modes).
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace fowt::structure {

struct BladeModalInput {
  std::string source;                         ///< named in messages (the blade file)
  std::vector<double> span_fraction;          ///< BlFract, 0 at the root .. 1 at the tip
  std::vector<double> twist_deg;              ///< StrcTwst [deg]
  std::vector<double> mass_per_length_kgm;    ///< BMassDen x AdjBlMs [kg/m]
  std::vector<double> flap_stiffness_Nm2;     ///< FlpStff x AdjFlSt [N m^2]
  std::vector<double> edge_stiffness_Nm2;     ///< EdgStff x AdjEdSt [N m^2]
  /// Coefficients of x^2 .. x^6 (BldFl1Sh, BldFl2Sh, BldEdgSh); each must sum to 1 (ElastoDyn's check).
  std::array<double, 5> flap1_shape{}, flap2_shape{}, edge1_shape{};
  std::array<double, 3> damping_ratio{};      ///< flap 1, flap 2, edge 1 [fraction of critical] (BldFlDmp/100)
  std::array<double, 2> flap_stiffness_tuner{1.0, 1.0};  ///< FlStTunr(1..2)
  double hub_radius_m = 0.0;                  ///< HubRad: rotor axis to the blade root [m]
  double tip_radius_m = 0.0;                  ///< TipRad [m]
  int n_nodes = 17;                           ///< BldNodes
  double tip_mass_kg = 0.0;                   ///< TipMass [kg]
  bool operator==(const BladeModalInput&) const = default;
};

/// ElastoDyn's per-mode natural frequencies as its summary reports them (the diagonal terms with
/// the untwisted shapes: FreqBF(K,I,1..3), FreqBE(K,1,1..3)) [Hz], order flap 1, flap 2, edge 1.
struct ElastoDynBladeFrequencies {
  std::array<double, 3> no_tip_mass{};        ///< no rotation, no tip mass (..,1)
  std::array<double, 3> with_tip_mass{};      ///< no rotation (..,2)
  std::array<double, 3> rotating{};           ///< with the centrifugal term KBFCent/KBECent at W (..,3)
};

/// One natural mode of the rotating blade (rotating frame, no gravity, no aerodynamics).
struct BladeMode {
  std::string name;         ///< its largest DOF by modal kinetic energy: "flap1", "flap2", "edge1"
  double freq_hz = 0.0;     ///< undamped
  double damping_ratio = 0.0;  ///< phi^T C phi / (2 omega) of the mass-normalised shape
  Vec3 shape = Vec3::Zero();   ///< in the modal DOFs, largest entry +1
};

class BladeModalModel {
 public:
  /// Validates (InputError "SOURCE: ..." naming what is wrong) and integrates.
  static BladeModalModel create(const BladeModalInput& in);

  const Mat3& mass() const { return M_; }            ///< with the twisted shapes and the tip mass
  const Mat3& stiffness() const { return K_; }       ///< elastic, with the tuners
  const Mat3& damping() const { return C_; }         ///< structural (not symmetric in general)
  const Mat3& centrifugal_stiffness() const { return Kc_; }  ///< per (rad/s)^2
  /// Spin softening per (rad/s)^2 at blade pitch `pitch_rad` (positive to feather).
  Mat3 spin_softening(double pitch_rad) const;
  /// K + W^2 (Kc - S(pitch)): the stiffness of the blade rotating at W [rad/s].
  Mat3 stiffness_at(double omega_rads, double pitch_rad = 0.0) const;
  /// The three modes at W, ascending frequency. NumericalError if the stiffness is not positive.
  std::array<BladeMode, 3> modes_at(double omega_rads, double pitch_rad = 0.0) const;
  /// ElastoDyn's summary-file frequencies at W.
  ElastoDynBladeFrequencies elastodyn_frequencies(double omega_rads) const;
  /// ElastoDyn's diagonal generalised masses with the untwisted shapes and the tip mass (MBF(1,1),
  /// MBF(2,2), MBE(1,1)) [kg], and its centrifugal terms per (rad/s)^2 (KBFCent, KBECent) [kg].
  std::array<double, 3> elastodyn_mass() const {
    return {m_untw_[0] + tip_mass_, m_untw_[1] + tip_mass_, m_untw_[2] + tip_mass_};
  }
  const std::array<double, 3>& elastodyn_centrifugal() const { return kc_untw_; }

  /// Geometric stiffness of a uniform acceleration a along the blade axis, towards the tip
  /// [m/s^2] (gravity on a blade pointing down: +g): sum N dr (X_i' X_j' + Y_i' Y_j'),
  /// N(r) = a (mass above r, ElastoDyn's half-element sums, tip mass included).
  Mat3 axial_stiffness(double accel_axial_mps2) const;
  /// Generalised force of a uniform acceleration field (a_x out of plane, a_y in plane, blade
  /// frame) on the blade's mass: gravity, Q_i = sum m dr (a_x X_i + a_y Y_i) + tip.
  Vec3 gravity_force(double accel_x_mps2, double accel_y_mps2) const;

  double mass_kg() const { return mass_kg_; }        ///< the blade and its tip mass
  double length_m() const { return L_; }
  int n_nodes() const { return static_cast<int>(r_.size()); }
  double node_radius_m(int j) const { return r_[static_cast<std::size_t>(j)]; }  ///< from the root
  /// Displacement (x, y) of node j (n_nodes(): the tip) per unit modal coordinate of DOF i.
  double shape_x(int i, int j) const { return X_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; }
  double shape_y(int i, int j) const { return Y_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; }
  /// Slopes d/dr of the same [1/m per unit modal coordinate] (0 at the root).
  double slope_x(int i, int j) const { return dX_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; }
  double slope_y(int i, int j) const { return dY_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; }
  /// The mass node j stands for, m dr [kg]; j = n_nodes(): the tip mass, at length_m().
  double node_mass_kg(int j) const {
    return j == n_nodes() ? tip_mass_ : m_[static_cast<std::size_t>(j)];
  }
  double hub_radius_m() const { return hub_radius_; }  ///< HubRad: the rotor axis to the root [m]
  /// Tip deflection (x out of plane, y in plane, blade frame) at the modal coordinates q.
  std::array<double, 2> tip_deflection(const Vec3& q) const;

 private:
  std::vector<double> r_, m_;                            // node radius from the root, m dr per node
  std::array<std::vector<double>, 3> X_, Y_, dX_, dY_;   // twisted shapes and slopes, nodes + tip
  std::vector<double> mom_above_, mass_above_;           // FMomAbvNd, mass above each node
  Mat3 M_ = Mat3::Zero(), K_ = Mat3::Zero(), C_ = Mat3::Zero(), Kc_ = Mat3::Zero();
  std::array<double, 3> m_untw_{}, kc_untw_{};            // ElastoDyn's MBF/MBE, KBFCent/KBECent per W^2
  double tip_mass_ = 0.0, mass_kg_ = 0.0, L_ = 0.0, hub_radius_ = 0.0;
};

/// phi^(d)(x) of a mode-shape polynomial (coefficients of x^2 .. x^6), d = 0, 1, 2, in units of
/// 1/L^d (ElastoDyn's SHP).
double mode_shape(const std::array<double, 5>& c, double x, double length_m, int derivative);

}  // namespace fowt::structure
