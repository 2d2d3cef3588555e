#include "coupling/rotor_coupling.hpp"

#include "aero/tower_drag.hpp"
#include "core/error.hpp"
#include "core/rotation.hpp"

#include <cmath>

namespace fowt::coupling {

RotorCoupling::RotorCoupling(std::shared_ptr<const aero::RotorAero> rotor, DrivetrainDefinition drive,
                             std::shared_ptr<const aero::WindField> wind)
    : rotor_(std::move(rotor)), drive_(drive), wind_(std::move(wind)) {
  if (rotor_->definition().n_blades > static_cast<int>(BladePitch{}.size()))
    throw InputError("rotor.n_blades: " + std::to_string(rotor_->definition().n_blades) +
                     "; the coupling carries a pitch for at most 3 blades (the controller interface's)");
  shaft_in_top_ = aero::shaft_orientation(0.0, drive_.shaft_tilt_up_rad);
  unsteady_ = rotor_->make_state();
}

aero::RotorKinematics RotorCoupling::kinematics(const RigidMotion& body, const TowerCoupling& tower,
                                                const Eigen::Ref<const VecX>& eta,
                                                const Eigen::Ref<const VecX>& eta_dot, double azimuth,
                                                double rotor_speed, const BladePitch& pitch) const {
  const structure::FlexibleTower& tw = tower.tower();
  const int top = tw.top_node();
  const Mat3& R = body.orientation;
  const Vec6 d = tw.node_deflection(top, eta);       // body axes
  const Vec6 dd = tw.node_deflection(top, eta_dot);
  const Mat3 R_top = R * (Mat3::Identity() + skew(d.tail<3>()));  // small elastic rotation
  const Vec3 top_b = tw.base_m() + tw.node_offset_m(top) + d.head<3>();
  const Vec3 r_top = R * top_b;
  const Vec3 r_apex = R_top * drive_.apex_from_tower_top_m;
  aero::RotorKinematics k;
  k.hub_position_m = body.position_m + r_top + r_apex;
  k.shaft_orientation = R_top * shaft_in_top_;
  const Vec3 w_top = body.omega_rads + R * dd.tail<3>();
  k.hub_velocity_ms = body.velocity_ms + body.omega_rads.cross(r_top) + R * dd.head<3>() + w_top.cross(r_apex);
  k.hub_omega_rads = w_top;
  k.azimuth_rad = azimuth;
  k.rotor_speed_rads = rotor_speed;
  k.set_collective_pitch(pitch[0]);  // every entry set; the rotor's blades then each their own
  for (int b = 0; b < rotor_->definition().n_blades; ++b)
    k.pitch_rad[static_cast<std::size_t>(b)] = pitch[static_cast<std::size_t>(b)];
  // The tower's axis now: from its base to the deflected top (for the tower influence on the inflow).
  const Vec3 r_base = R * tw.base_m();
  k.tower.base_m = body.position_m + r_base;
  k.tower.base_velocity_ms = body.velocity_ms + body.omega_rads.cross(r_base);
  k.tower.top_m = body.position_m + r_top;
  k.tower.top_velocity_ms = body.velocity_ms + body.omega_rads.cross(r_top) + R * dd.head<3>();
  return k;
}

void RotorCoupling::add_mass(const Mat3& R, const TowerCoupling& tower, MatX& M, int i_eta, int i_psi) const {
  const Vec3 xs_b = shaft_in_top_.col(0);
  const Vec3 xs = R * xs_b;
  const double Jc = spin_coupling_inertia();
  M(i_psi, i_psi) += drivetrain_inertia();
  for (int k = 0; k < 3; ++k) {
    M(i_psi, 3 + k) += Jc * xs(k);
    M(3 + k, i_psi) += Jc * xs(k);
  }
  const structure::FlexibleTower& tw = tower.tower();
  for (int j = 0; j < tw.n_modes(); ++j) {
    const double c = Jc * xs_b.dot(tw.mode_shape_at(tw.top_node(), j).tail<3>());
    M(i_psi, i_eta + j) += c;
    M(i_eta + j, i_psi) += c;
  }
}

void RotorCoupling::add_forces(double t_s, const RigidMotion& body, const TowerCoupling& tower,
                               const Eigen::Ref<const VecX>& eta, const Eigen::Ref<const VecX>& eta_dot, double azimuth,
                               double rotor_speed, VecX& F, int i_eta, int i_psi, RotorSnapshot& s, const double* q_b,
                               const double* v_b, int i_b) const {
  s.kin = kinematics(body, tower, eta, eta_dot, azimuth, rotor_speed, pitch_rad_);
  const bool elastic = blades_ && q_b && v_b;
  const int nb = elastic ? blades_->n_dofs() : 0;
  if (elastic) {
    blades_->deflect(s.kin, Eigen::Map<const VecX>(q_b, nb), Eigen::Map<const VecX>(v_b, nb), deflection_);
    s.kin.deflection = &deflection_;
  }
  // Held induction: solved at the first evaluation at this time, held at the next ones.
  const bool held = hold_induction_ && t_s == induction_t_s_ && s.aero.holds_solution;
  if (hold_induction_) induction_t_s_ = t_s;
  if (rotor_->has_unsteady_states()) {
    if (held) rotor_->evaluate_held(s.kin, *wind_, t_s, unsteady_, s.aero);
    else rotor_->evaluate(s.kin, *wind_, t_s, unsteady_, s.aero);
  } else {
    if (held) rotor_->evaluate_held(s.kin, *wind_, t_s, s.aero);
    else rotor_->evaluate(s.kin, *wind_, t_s, s.aero);
  }
  s.azimuth_rad = azimuth;
  s.rotor_speed_rads = rotor_speed;
  // The generator's torque (HSS): the law of its speed (an induction generator on the grid), or the
  // controller's held demand.
  s.gen_torque_Nm = drive_.generator
                        ? control::induction_generator(*drive_.generator, drive_.gearbox_ratio * rotor_speed).torque_Nm
                        : gen_torque_Nm_;
  s.pitch_rad = pitch_rad_;
  s.hub_wind_vector_ms = wind_->velocity(t_s, s.kin.hub_position_m);
  s.hub_wind_ms = s.hub_wind_vector_ms.norm();

  // Spin angular momentum carried by the shaft frame: its rotation turns it, the structure feels
  // -w_s x h (gyroscopic moment), applied at the apex like the aerodynamic moment.
  const Vec3 xs = s.kin.shaft_orientation.col(0);
  const Vec3 h = spin_coupling_inertia() * rotor_speed * xs;
  Wrench w = s.aero.hub_wrench;
  w.moment_Nm += -s.kin.hub_omega_rads.cross(h);
  // With psi measured relative to the nacelle (Lagrange), the shaft frame takes the whole
  // aerodynamic moment and the generator torque is internal to the drivetrain DOF: its virtual work
  // is -N Q_gen dpsi only (stator and rotor reactions cancel on the nacelle).
  const double q_gen_lss = drive_.gearbox_ratio * s.gen_torque_Nm;
  double q_blades = 0.0;  // the elastic blades' reaction torque on the shaft
  if (elastic) {
    blades_->evaluate(s.kin, s.aero, Eigen::Map<const VecX>(q_b, nb), Eigen::Map<const VecX>(v_b, nb), terms_, s.blades);
    w.force_N += terms_.on_hub.force_N;
    w.moment_Nm += terms_.on_hub.moment_Nm;
    q_blades = terms_.on_hub.moment_Nm.dot(xs);
    F.segment(i_b, nb) += terms_.F_b;
  }
  s.on_structure = w;

  // Platform rows: about the reference point.
  const Vec3 r = s.kin.hub_position_m - body.position_m;
  F.head<3>() += w.force_N;
  F.segment<3>(3) += w.moment_Nm + r.cross(w.force_N);
  // Tower modes: generalised force of the wrench moved to the top node, body axes.
  const structure::FlexibleTower& tw = tower.tower();
  if (tw.n_modes() > 0) {
    const Mat3& R = body.orientation;
    const Vec3 top_b = tw.base_m() + tw.node_offset_m(tw.top_node()) + tw.node_deflection(tw.top_node(), eta).head<3>();
    const Vec3 r_top_apex = s.kin.hub_position_m - (body.position_m + R * top_b);
    const Wrench at_top{R.transpose() * w.force_N, R.transpose() * (w.moment_Nm + r_top_apex.cross(w.force_N))};
    F.segment(i_eta, tw.n_modes()) += tw.generalised_force(tw.top_node(), at_top);
  }
  // Drivetrain: aerodynamic torque against the generator's and the brake's (low-speed shaft).
  F(i_psi) += s.aero.torque_Nm - q_gen_lss + brake_torque_lss(rotor_speed);
  if (elastic) F(i_psi) += q_blades;
  s.tower_drag = Wrench{};
  if (rotor_->definition().tower.drag) add_tower_drag(t_s, body, tower, eta, eta_dot, F, i_eta, s);
  if (drive_.nacelle_cd_area_m2 > 0.0) add_nacelle_drag(t_s, body, tower, F, i_eta, s);
}

void RotorCoupling::add_nacelle_drag(double t_s, const RigidMotion& body, const TowerCoupling& tower, VecX& F,
                                     int i_eta, RotorSnapshot& s) const {
  const aero::RotorKinematics& k = s.kin;
  const Mat3 R_top = k.shaft_orientation * shaft_in_top_.transpose();
  const Vec3 c = R_top * drive_.nacelle_drag_point_m;
  const Vec3 p = k.tower.top_m + c;
  const Vec3 v = k.tower.top_velocity_ms + k.hub_omega_rads.cross(c);
  const Vec3 f = aero::nacelle_drag(drive_.nacelle_cd_area_m2, wind_->velocity(t_s, p) - v,
                                    rotor_->definition().air_density_kgm3);
  const Vec3 r = p - body.position_m;
  F.head<3>() += f;
  F.segment<3>(3) += r.cross(f);
  s.tower_drag.force_N += f;
  s.tower_drag.moment_Nm += r.cross(f);
  const structure::FlexibleTower& tw = tower.tower();
  if (tw.n_modes() > 0) {
    const Mat3& R = body.orientation;
    F.segment(i_eta, tw.n_modes()) += tw.generalised_force(tw.top_node(), Wrench{R.transpose() * f, R.transpose() * c.cross(f)});
  }
}

double RotorCoupling::brake_torque_lss(double omega) const {
  if (!brake_on_ || drive_.brake_torque_hss_Nm <= 0.0) return 0.0;
  return -drive_.gearbox_ratio * drive_.brake_torque_hss_Nm * std::tanh(omega / drive_.brake_slip_rads);
}

double RotorCoupling::brake_damping(double omega) const {
  if (!brake_on_ || drive_.brake_torque_hss_Nm <= 0.0) return 0.0;
  const double c = std::cosh(omega / drive_.brake_slip_rads);
  return drive_.gearbox_ratio * drive_.brake_torque_hss_Nm / (drive_.brake_slip_rads * c * c);
}

double RotorCoupling::generator_damping(double omega) const {
  if (!drive_.generator) return 0.0;
  const double n = drive_.gearbox_ratio;
  return n * n * control::induction_generator(*drive_.generator, n * omega).dtorque_dspeed;
}

double RotorCoupling::electrical_power_W(const RotorSnapshot& s) const {
  const DrivetrainDefinition& d = drive_;
  if (d.generator) return control::induction_generator(*d.generator, d.gearbox_ratio * s.rotor_speed_rads).electrical_power_W;
  return d.generator_efficiency * s.gen_torque_Nm * d.gearbox_ratio * s.rotor_speed_rads;
}

void RotorCoupling::add_tower_drag(double t_s, const RigidMotion& body, const TowerCoupling& tower,
                                   const Eigen::Ref<const VecX>& eta, const Eigen::Ref<const VecX>& eta_dot, VecX& F,
                                   int i_eta, RotorSnapshot& s) const {
  // AeroDyn's TwrAero: drag per length at each beam element's midpoint on the wind relative to the
  // deflected, moving tower (midpoint rule: exact for the linear taper of the diameter), half of
  // each element's force lumped on each of its nodes for the tower modes.
  const structure::FlexibleTower& tw = tower.tower();
  const aero::TowerAeroDefinition& ta = rotor_->definition().tower;
  const Mat3& R = body.orientation;
  const Vec3 axis = R.col(2);  // beam axis along body z (the tower stands on the platform)
  const double rho = rotor_->definition().air_density_kgm3;
  const int n = tw.n_nodes(), nm = tw.n_modes();
  auto node = [&](int i, Vec3& r, Vec3& v) {
    Vec3 u_b = tw.node_offset_m(i) + tw.base_m(), du_b = Vec3::Zero();
    if (nm > 0) {
      u_b += tw.node_deflection(i, eta).head<3>();
      for (int j = 0; j < nm; ++j) du_b += tw.mode_shape_at(i, j).head<3>() * eta_dot(j);
    }
    r = R * u_b;
    v = body.velocity_ms + body.omega_rads.cross(r) + R * du_b;
  };
  Vec3 r0, v0, r1, v1;
  node(0, r0, v0);
  for (int e = 0; e + 1 < n; ++e, r0 = r1, v0 = v1) {
    node(e + 1, r1, v1);
    const double h0 = tw.node_offset_m(e).z(), h1 = tw.node_offset_m(e + 1).z(), hm = 0.5 * (h0 + h1);
    const Vec3 r = 0.5 * (r0 + r1), v = 0.5 * (v0 + v1);
    const Vec3 f = (h1 - h0) * aero::tower_drag_per_length(ta.diameter_at(hm), ta.cd_at(hm), axis,
                                                             wind_->velocity(t_s, body.position_m + r) - v, rho);
    F.head<3>() += f;
    F.segment<3>(3) += r.cross(f);
    s.tower_drag.force_N += f;
    s.tower_drag.moment_Nm += r.cross(f);
    if (nm > 0) {
      const Wrench half{0.5 * (R.transpose() * f), Vec3::Zero()};
      F.segment(i_eta, nm) += tw.generalised_force(e, half) + tw.generalised_force(e + 1, half);
    }
  }
}

void RotorCoupling::set_elastic_blades(std::shared_ptr<const ElasticBlades> b) {
  blades_ = std::move(b);
  if (blades_) {
    deflection_ = blades_->make_deflection();
    terms_ = blades_->make_terms();
  }
}

void RotorCoupling::add_blade_mass(const RigidMotion& body, const TowerCoupling& tower, const Eigen::Ref<const VecX>& eta,
                                   const RotorSnapshot& snap, MatX& M, int i_eta, int i_psi, int i_b) const {
  if (!blades_) return;
  const int nb = blades_->n_dofs();
  M.block(i_b, i_b, nb, nb) += terms_.M_bb;
  const Vec3 apex = snap.kin.hub_position_m, xs = snap.kin.shaft_orientation.col(0);
  const Vec3 lever = apex - body.position_m;
  const structure::FlexibleTower& tw = tower.tower();
  const int top = tw.top_node(), nm = tw.n_modes();
  const Mat3& R = body.orientation;
  Vec3 top_pos = body.position_m;
  if (nm > 0) top_pos += R * (tw.base_m() + tw.node_offset_m(top) + tw.node_deflection(top, eta).head<3>());
  for (int c = 0; c < nb; ++c) {
    const Vec3 S = terms_.S.col(c), H = terms_.H.col(c);
    const Vec3 Hp = H + lever.cross(S);  // about the platform's reference point
    const int j = i_b + c;
    for (int a = 0; a < 3; ++a) {
      M(a, j) += S(a);
      M(j, a) += S(a);
      M(3 + a, j) += Hp(a);
      M(j, 3 + a) += Hp(a);
    }
    const double mpsi = xs.dot(H);
    M(i_psi, j) += mpsi;
    M(j, i_psi) += mpsi;
    if (nm > 0) {
      const Vec3 Ht = H + (apex - top_pos).cross(S);  // about the tower top
      for (int m = 0; m < nm; ++m) {
        const Vec6 phi = tw.mode_shape_at(top, m);
        const double v = (R * phi.head<3>()).dot(S) + (R * phi.tail<3>()).dot(Ht);
        M(i_eta + m, j) += v;
        M(j, i_eta + m) += v;
      }
    }
  }
}

void RotorCoupling::add_blade_tangent(const aero::RotorKinematics& kin, MatX& C, MatX& K, int i_b) const {
  if (!blades_) return;
  for (int k = 0; k < blades_->n_blades(); ++k) {
    K.block<3, 3>(i_b + 3 * k, i_b + 3 * k) += blades_->stiffness(kin, k);
    C.block<3, 3>(i_b + 3 * k, i_b + 3 * k) += blades_->damping();
  }
}

void RotorCoupling::checkpoint(StateArchive& a) {
  a.io(gen_torque_Nm_);
  a.io(pitch_rad_);
  a.io(brake_on_);
  a.io(unsteady_.time_s);
  a.io(unsteady_.initialised);
  a.io(unsteady_.n_blades);
  a.io(unsteady_.n_nodes);
  a.io(unsteady_.nodes);  // plain data per element
  if (!unsteady_.bl.empty()) a.io(unsteady_.bl);  // Beddoes-Leishman (sized by the rotor: the same on restore)
}

}  // namespace fowt::coupling
