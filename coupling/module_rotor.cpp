#include "coupling/module_rotor.hpp"

#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

void RotorModule::prepare_output(PlatformSnapshot& out) const { out.rotor.aero = rotor_->rotor().make_output(); }

void RotorModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  const int iv = dof_offset(), ip = iv + 1, ie = tower_->dof_offset();
  const TowerCoupling& tower = tower_->tower();
  rotor_->add_mass(s.body.orientation, tower, M, ie, iv);
  const double lf = s.load_fraction;
  VecX F_without_rotor;
  if (lf != 1.0) F_without_rotor = F;
  rotor_->add_forces(s.t_s, s.body, tower, tower_->eta(s.q), tower_->eta_dot(s.v), s.q(ip), s.v(iv), F, ie, iv,
                     out.rotor);
  if (lf != 1.0) F = F_without_rotor + lf * (F - F_without_rotor);
}

void RotorModule::add_tangent(const LoadState& s, MatX& C, MatX& K) const {
  (void)K;
  const int iv = dof_offset();
  C(iv, iv) += rotor_->brake_damping(s.v(iv));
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
}

}  // namespace fowt::coupling
