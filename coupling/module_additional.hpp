#pragma once
/// \file Loads users add by hand, as in HydroDyn (AddF0, AddCLin, AddBLin, AddBQuad), as a load
/// module: about the reference point, global frame, on the displacement from the undisplaced pose
/// (origin, upright).
#include "coupling/load_module.hpp"

namespace fowt::coupling {

struct AdditionalLoads {
  Vec6 preload = Vec6::Zero();             ///< [N, N m]
  Mat6 stiffness = Mat6::Zero();           ///< [N/m, N/rad, N m/m, N m/rad]
  Mat6 damping = Mat6::Zero();             ///< linear [N s/m ...]
  Mat6 quadratic_damping = Mat6::Zero();   ///< F = -Bq (|v| v) componentwise
  bool operator==(const AdditionalLoads&) const = default;
};

class AdditionalLoadsModule final : public LoadModule {
 public:
  explicit AdditionalLoadsModule(AdditionalLoads loads) : loads_(loads) {}

  LoadStage stage() const override { return LoadStage::additional; }
  std::string name() const override { return "additional"; }
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;
  /// Stiffness, damping, and the quadratic damping linearised at the current velocity.
  void add_tangent(const LoadState& s, MatX& C, MatX& K) const override;
  void add_linearisation(const RigidMotion& pose, LinearContribution& lc) override;

 private:
  AdditionalLoads loads_;
  Vec3 x0_ = Vec3::Zero();  // the undisplaced pose, the loads' reference
  Mat3 R0_ = Mat3::Identity();
};

}  // namespace fowt::coupling
