#include "coupling/module_rotor.hpp"

#include "coupling/floating_platform.hpp"
#include "core/rotation.hpp"

namespace fowt::coupling {

void RotorModule::prepare_output(PlatformSnapshot& out) const { out.rotor.aero = rotor_->rotor().make_output(); }

void RotorModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  const int iv = dof_offset(), ip = iv + 1, ie = tower_->dof_offset();
  const TowerCoupling& tower = tower_->tower();
  rotor_->add_mass(s.body.orientation, tower, M, ie, iv);
  const double lf = s.load_fraction;
  VecX F_without_rotor;
  if (lf != 1.0) F_without_rotor = F;
  if (rotor_->n_blade_dofs() > 0) {  // elastic blades: their DOFs follow the azimuth
    const int ib = iv + 1;
    rotor_->add_forces(s.t_s, s.body, tower, tower_->eta(s.q), tower_->eta_dot(s.v), s.q(ip), s.v(iv), F, ie, iv,
                       out.rotor, s.q.data() + ib + 1, s.v.data() + ib, ib);
    rotor_->add_blade_mass(s.body, tower, tower_->eta(s.q), out.rotor, M, ie, iv, ib);
  } else {
    rotor_->add_forces(s.t_s, s.body, tower, tower_->eta(s.q), tower_->eta_dot(s.v), s.q(ip), s.v(iv), F, ie, iv,
                       out.rotor);
  }
  if (lf != 1.0) F = F_without_rotor + lf * (F - F_without_rotor);
}

void RotorModule::add_tangent(const LoadState& s, MatX& C, MatX& K) const {
  const int iv = dof_offset();
  C(iv, iv) += rotor_->brake_damping(s.v(iv)) + rotor_->generator_damping(s.v(iv));
  if (rotor_->n_blade_dofs() > 0) {
    const TowerCoupling& tower = tower_->tower();
    const aero::RotorKinematics kin = rotor_->kinematics(s.body, tower, tower_->eta(s.q), tower_->eta_dot(s.v),
                                                         s.q(iv + 1), s.v(iv), rotor_->pitch_rad());
    rotor_->add_blade_tangent(kin, C, K, iv + 1);
  }
  // The gyroscopic moment of the spin on the shaft frame, M = -w x h = [h]x w with
  // h = Jc Omega x_s (RotorCoupling::add_forces) and w = omega + R Phi_rot,top eta_dot the shaft
  // frame's angular velocity: on the platform's rotation rows and, through Phi_rot,top^T R^T, on
  // the tower modes. Its velocity derivative G^T [h]x G (G: w = G [omega; eta_dot]) and the one in
  // Omega, G^T Jc x_s x w, go into C = -dF/dv: with a spinning rotor this gyroscopic coupling of
  // the tower's top rotations is what a Jacobian without it misses most (Newton's contraction).
  // For the time domain only: in still water (the equilibrium, the linearisation) the linear
  // model takes the rotor's velocity derivatives, the gyroscopic ones with them, by finite
  // differences of add_forces (analysis/linear_model.cpp), which this would count twice.
  if (s.still_water) return;
  const TowerCoupling& tower = tower_->tower();
  const structure::FlexibleTower& tw = tower.tower();
  const int ie = tower_->dof_offset(), nm = tw.n_modes(), top = tw.top_node();
  const Mat3& R = s.body.orientation;
  const Vec6 d = tw.node_deflection(top, tower_->eta(s.q));
  const Mat3 R_top = R * (Mat3::Identity() + skew(d.tail<3>()));
  const Vec3 xs = R_top * aero::shaft_orientation(0.0, rotor_->drivetrain().shaft_tilt_up_rad).col(0);
  const double Jc = rotor_->spin_coupling_inertia();
  const Mat3 H = skew(Jc * s.v(iv) * xs);
  Eigen::Matrix<double, 3, Eigen::Dynamic> G(3, 3 + nm);
  G.leftCols<3>().setIdentity();
  for (int j = 0; j < nm; ++j) G.col(3 + j) = R * tw.mode_shape_at(top, j).tail<3>();
  const Vec3 w = s.body.omega_rads + R * tw.node_deflection(top, tower_->eta_dot(s.v)).tail<3>();
  const MatX D = G.transpose() * H * G;
  const VecX d_omega = G.transpose() * (Jc * xs.cross(w));
  auto index = [&](int a) { return a < 3 ? 3 + a : ie + (a - 3); };
  for (int a = 0; a < 3 + nm; ++a) {
    for (int b = 0; b < 3 + nm; ++b) C(index(a), index(b)) -= D(a, b);
    C(index(a), iv) -= d_omega(a);
  }
}

void RotorModule::accept_step(const LoadState& s, PlatformSnapshot& out) {
  (void)s;
  rotor_->accept(out.rotor);
}

namespace {
void checkpoint_node(StateArchive& a, aero::BladeNodeOutput& o) {
  for (double* x : {&o.alpha_rad, &o.phi_rad, &o.phi_root_rad, &o.phi_root_q1_rad, &o.a, &o.ap, &o.a_qs, &o.ap_qs,
                    &o.r_over_R, &o.vrel_ms, &o.vx_ms, &o.vy_ms, &o.cl, &o.cd, &o.cm, &o.fn_Nm, &o.ft_Nm, &o.mp_Nmm,
                    &o.residual})
    a.io(*x);
  a.io(o.region);
  a.io(o.position_m);
  a.io(o.tower_disturbance_ms);
  a.io(o.unsteady);
}
}  // namespace

void RotorModule::checkpoint(StateArchive& a, PlatformSnapshot& out) {
  rotor_->checkpoint(a);
  aero::RotorAeroOutput& o = out.rotor.aero;
  a.io(o.holds_solution);
  a.expect_size(o.nodes.size(), "blade elements");
  for (aero::BladeNodeOutput& n : o.nodes) checkpoint_node(a, n);
  if (!o.bl.empty()) {  // Beddoes-Leishman only (the output is sized by the rotor)
    a.expect_size(o.bl.size(), "Beddoes-Leishman elements");
    for (aero::BeddoesLeishmanState& b : o.bl) a.io(b);
  }
}

}  // namespace fowt::coupling
