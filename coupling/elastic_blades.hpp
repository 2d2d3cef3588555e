#pragma once
/// \file The elastic blades in the coupled system (`rotor.blades: {model: elastic}`): per blade
/// ElastoDyn's three modal DOFs, flap 1, flap 2, edge 1 (structure/blade_modal.hpp), after the
/// rotor's azimuth DOF. Rigid blades stay the default.
///
/// Kinematics (first order in the deflection). Node j of blade k, at rho_j = HubRad + r_j from the
/// apex along the (coned) span axis e_s, moves with the shaft frame, spins with the rotor and
/// deflects by u = sum_i q_i (X_ij x_b + Y_ij y_b): the twisted shapes in the pitched blade frame,
/// x_b = cos(p) e_n + sin(p) e_t (flapwise, downwind at zero pitch), y_b = sin(p) e_n - cos(p) e_t
/// (towards the trailing edge), e_n, e_t, e_s as in aero/rotor_aero.hpp.
///
/// Equations (Lagrange with the kinetic energy 1/2 sum m |v_frame(x) + u qdot|^2). With the
/// blade's first moments S_i = sum m u_i, P_i = sum m rho u_i, H_i = e_s x P_i (about the apex):
/// - mass: the blade's M_bb (blade_modal, twisted shapes, tip mass) and its coupling with the
///   platform's translation (S_i), rotation (H_i + (apex - ref) x S_i), the rotor azimuth
///   (x_s . H_i: the edge modes and the drivetrain) and the tower modes (through the top node's
///   translation and rotation): the blades' inertial reaction reaches the hub;
/// - blade rows: the BEM's element loads projected on the twisted shapes at the nodes, gravity
///   g . S_i at the blade's azimuth, the centrifugal force of a coned blade -W^2 sin(beta) x_s . P_i,
///   the structural damping, K + W^2 (Kc - S(pitch)) at the current rotor speed (centrifugal
///   stiffening, spin softening) and the axial stiffness of gravity along the blade (its sign
///   follows the azimuth);
/// - hub rows (the rest of the blades' momentum rate, a wrench at the apex): -(2 W x S qdot +
///   W x (W x S q)) and -(W x H qdot + W G qdot + W^2 x_s x G q), G_i = -sin(beta) P_i - e_s (x_s . P_i)
///   (the change of the rotor's inertia tensor: the centrifugal moment of the deflected mass), and
///   the weight of the deflected mass, (S q) x g.
/// Left out: the hub's own angular velocity and acceleration in the blade rows (the platform's
/// rotation beside the rotor speed), the Coriolis terms of second order, the change of the rotor's
/// inertia tensor with the deflection in the mass matrix, torsion, precone in the centrifugal
/// stiffness (blade_modal). The aerodynamic loads on the platform rows are the BEM's on the
/// deflected, moving blade (rotor_aero.hpp, blade_deflection.hpp).
#include <array>
#include <memory>

#include "aero/blade_deflection.hpp"
#include "aero/rotor_aero.hpp"
#include "core/types.hpp"
#include "core/wrench.hpp"
#include "structure/blade_modal.hpp"

namespace fowt::coupling {

/// `rotor.blades: {model: elastic}` as data.
struct ElasticBladesDefinition {
  structure::BladeModalInput modal;  ///< the ElastoDyn blade file's modal model (every blade the same)
  bool operator==(const ElasticBladesDefinition&) const = default;
};

/// The blades at the last evaluation, for the outputs (blade k < n_blades).
struct ElasticBladeSnapshot {
  int n_blades = 0;
  std::array<Vec3, 3> q{}, qdot{};           ///< modal coordinates (flap 1, flap 2, edge 1) [m at the tip], rates
  std::array<double, 3> oop_tip_m{};         ///< tip deflection along x_c (e_n: out of the coned plane, + downwind): OoPDefl, TipDxc
  std::array<double, 3> ip_tip_m{};          ///< along y_c (-e_t: in plane, towards the trailing edge): IPDefl, TipDyc
  /// Root moments (force summation about the root: aerodynamic, gravity, centrifugal on the
  /// deflected blade) without the modal accelerations' inertia, which the channels add from the
  /// state's accelerations: RootMyc = root_myc + myc_per_qdd . qdd [N m], about y_c (+ from
  /// downwind forces); RootMxc about x_c (+ from driving forces, along e_t).
  std::array<double, 3> root_myc_Nm{}, root_mxc_Nm{};
  std::array<Vec3, 3> myc_per_qdd{}, mxc_per_qdd{};  ///< [N m per m/s^2]
  bool operator==(const ElasticBladeSnapshot&) const = default;
};

/// One evaluation's terms, sized once (ElasticBlades::make_terms).
struct ElasticBladeTerms {
  MatX M_bb;                                    ///< 3B x 3B, block diagonal
  Eigen::Matrix<double, 3, Eigen::Dynamic> S;   ///< first moments S_i, global [kg]
  Eigen::Matrix<double, 3, Eigen::Dynamic> H;   ///< first moments of momentum about the apex, global [kg m]
  VecX F_b;                                     ///< generalised forces on the blade rows [N]
  Wrench on_hub;                                ///< the reaction beyond the mass coupling, at the apex, global
};

class ElasticBlades {
 public:
  /// The modal model (InputError from blade_modal naming the file) on the rotor's blades; the
  /// blade's length must be the BEM blade's (hub radius + span) within 1 %.
  ElasticBlades(const ElasticBladesDefinition& def, const aero::RotorDefinition& rotor, double gravity_ms2);

  int n_blades() const { return n_blades_; }
  int n_dofs() const { return 3 * n_blades_; }
  const structure::BladeModalModel& model() const { return model_; }
  aero::BladeDeflection make_deflection() const;
  ElasticBladeTerms make_terms() const;

  /// The deflection at the BEM's nodes for the blades' modal coordinates q and rates v (3 per
  /// blade) at the kinematics' pitch.
  void deflect(const aero::RotorKinematics& kin, const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& v,
               aero::BladeDeflection& d) const;
  /// The terms of the blade DOFs for the rotor's kinematics and the BEM's output on the deflected
  /// blades; fills `snap`.
  void evaluate(const aero::RotorKinematics& kin, const aero::RotorAeroOutput& aero, const Eigen::Ref<const VecX>& q,
                const Eigen::Ref<const VecX>& v, ElasticBladeTerms& t, ElasticBladeSnapshot& snap) const;
  /// Stiffness and damping of blade k's DOFs at rotor speed W, its azimuth and pitch (the Newton
  /// tangent; the aerodynamic derivatives are not in it).
  Mat3 stiffness(const aero::RotorKinematics& kin, int k) const;
  const Mat3& damping() const { return model_.damping(); }

 private:
  struct Frame {
    Vec3 e_s, e_n, e_t, x_b, y_b;
  };
  Frame frame(const aero::RotorKinematics& kin, int k) const;

  structure::BladeModalModel model_;
  int n_blades_ = 3;
  double precone_rad_ = 0.0, g_ = 9.81;
  int n_aero_ = 0;
  // Per DOF i: sum m (X, Y), sum m rho (X, Y), sum m r (X, Y) (r from the root) over the nodes and the tip.
  std::array<Eigen::Vector2d, 3> A_{}, B_{}, Br_{};
  // Per aero node j, DOF i: the shapes and slopes interpolated at the node's span (x: X, y: Y).
  std::vector<std::array<Eigen::Vector2d, 3>> shape_a_, slope_a_;
  std::vector<double> weight_a_;  // the BEM's trapezoidal weights [m]
};

}  // namespace fowt::coupling
