#pragma once
/// \file The flexible tower as a load module with DOFs: its modal coordinates after the platform's
/// six, its mass blocks and elastic, gravity and inertial loads (TowerCoupling). Its undeformed
/// mass must already be in the platform body's mass properties.
#include <memory>

#include "coupling/load_module.hpp"
#include "coupling/tower_coupling.hpp"

namespace fowt::coupling {

class TowerModule final : public LoadModule {
 public:
  explicit TowerModule(std::shared_ptr<const TowerCoupling> tower) : tower_(std::move(tower)) {}

  LoadStage stage() const override { return LoadStage::structure; }
  std::string name() const override { return "tower"; }
  int n_dofs() const override { return tower_->n(); }
  void prepare_output(PlatformSnapshot& out) const override;
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;
  void add_tangent(const LoadState& s, MatX& C, MatX& K) const override;

  const TowerCoupling& tower() const { return *tower_; }
  /// The modal coordinates and their rates in the system's q and v.
  auto eta(const VecX& q) const { return q.segment(dof_offset() + 1, n_dofs()); }
  auto eta_dot(const VecX& v) const { return v.segment(dof_offset(), n_dofs()); }

 private:
  std::shared_ptr<const TowerCoupling> tower_;
};

}  // namespace fowt::coupling
