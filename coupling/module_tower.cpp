#include "coupling/module_tower.hpp"

#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

void TowerModule::prepare_output(PlatformSnapshot& out) const {
  out.tower.eta = VecX::Zero(n_dofs());
  out.tower.eta_dot = VecX::Zero(n_dofs());
}

void TowerModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  const int i = dof_offset();
  tower_->add_mass(s.body.orientation, M, i);
  tower_->add_forces(s.body, eta(s.q), eta_dot(s.v), F, i, out.tower);
}

void TowerModule::add_tangent(const LoadState& s, MatX& C, MatX& K) const {
  tower_->add_tangent(s.body.orientation, eta(s.q), C, K, dof_offset());
}

}  // namespace fowt::coupling
