#pragma once
/// \file Compartment water as a load module (FloodingCoupling): its weight and inertia on the
/// platform; its volumes are integrated after every accepted step from the orifice flows on the
/// sea surface outside (given by the platform: waves, ramp and mean level).
#include <memory>

#include "coupling/flooding_coupling.hpp"
#include "coupling/load_module.hpp"

namespace fowt::coupling {

class FloodingModule final : public LoadModule {
 public:
  FloodingModule(std::shared_ptr<FloodingCoupling> flooding, FloodingCoupling::OutsideLevel outside)
      : flooding_(std::move(flooding)), outside_(std::move(outside)) {}

  LoadStage stage() const override { return LoadStage::internal_water; }
  std::string name() const override { return "flooding"; }
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;
  void add_tangent(const LoadState& s, MatX& C, MatX& K) const override;
  void add_linearisation(const RigidMotion& pose, LinearContribution& lc) override;
  void begin_run(const LoadState& s) override;
  void accept_step(const LoadState& s, PlatformSnapshot& out) override;
  bool ended() const override { return ended_; }
  void checkpoint(StateArchive& a, PlatformSnapshot& out) override {
    (void)out;
    a.io(ended_);
    flooding_->checkpoint(a);
  }

  FloodingCoupling& flooding() { return *flooding_; }

 private:
  std::shared_ptr<FloodingCoupling> flooding_;
  FloodingCoupling::OutsideLevel outside_;
  bool ended_ = false;
};

}  // namespace fowt::coupling
