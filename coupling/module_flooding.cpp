#include "coupling/module_flooding.hpp"

#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

void FloodingModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  Mat6 Mw = Mat6::Zero();
  Vec6 f = F.head<6>();
  flooding_->add_loads(s.body, Mw, f, out.flooding);
  F.head<6>() = f;
  M.topLeftCorner<6, 6>() += Mw;
}

void FloodingModule::add_tangent(const LoadState& s, MatX& C, MatX& K) const {
  (void)C;
  Mat6 K6 = K.topLeftCorner<6, 6>();
  flooding_->add_stiffness(s.body, K6);
  K.topLeftCorner<6, 6>() = K6;
}

void FloodingModule::add_linearisation(const RigidMotion& pose, LinearContribution& lc) {
  Mat6 Mw = Mat6::Zero();
  Vec6 fw = Vec6::Zero();
  FloodingSnapshot fs;
  flooding_->add_loads(pose, Mw, fw, fs);
  lc.mass += Mw;
  flooding_->add_stiffness(pose, lc.stiffness);
}

void FloodingModule::begin_run(const LoadState& s) {
  ended_ = false;
  flooding_->start(s.t_s, s.body, outside_);
}

void FloodingModule::accept_step(const LoadState& s, PlatformSnapshot& out) {
  ended_ = flooding_->accept(s.t_s, s.body, outside_, out.flooding) || ended_;
}

}  // namespace fowt::coupling
