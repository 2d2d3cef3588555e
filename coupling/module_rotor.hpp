#pragma once
/// \file The rotor as a load module with one DOF (azimuth in q, rotor speed in v), on the tower
/// top (RotorCoupling): drivetrain inertia, aerodynamic, gyroscopic and drivetrain loads. In
/// still water its aerodynamic loads are scaled by the load fraction (the static equilibrium's
/// continuation).
#include <memory>

#include "coupling/load_module.hpp"
#include "coupling/module_tower.hpp"
#include "coupling/rotor_coupling.hpp"

namespace fowt::coupling {

class RotorModule final : public LoadModule {
 public:
  /// `tower`: the module of the tower it stands on (added to the same platform, before it).
  RotorModule(std::shared_ptr<RotorCoupling> rotor, const TowerModule& tower) : rotor_(std::move(rotor)), tower_(&tower) {}

  LoadStage stage() const override { return LoadStage::rotor; }
  std::string name() const override { return "rotor"; }
  /// The azimuth, then (elastic blades) flap 1, flap 2, edge 1 of each blade.
  int n_dofs() const override { return 1 + rotor_->n_blade_dofs(); }
  void prepare_output(PlatformSnapshot& out) const override;
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;
  /// The shaft brake is stiff (regularised Coulomb friction): its damping goes into the Jacobian,
  /// and so does the gyroscopic moment's velocity derivative (the spin couples the tower top's
  /// rotations: in the demo case the first Newton correction cut the tower modes' increment about
  /// 25 times without it, about 250 times with it; the later ones about 60 times either way); not
  /// in still water, where the linear model takes it by finite differences with the aerodynamics.
  /// The aerodynamic derivatives are left out (soft beside the inertia on these DOFs; Newton
  /// converges without them); the linear analysis takes them from RotorAero::linearise.
  void add_tangent(const LoadState& s, MatX& C, MatX& K) const override;
  /// The unsteady aerodynamic states, from the step's last evaluation (at its time; its state is
  /// that of the last Newton iterate, within the Newton tolerance of the step's end).
  void accept_step(const LoadState& s, PlatformSnapshot& out) override;
  /// The held demands (torque, pitch, brake) and the unsteady aerodynamic states; the azimuth
  /// and the speed are in q and v.
  /// The BEM's roots of the last evaluation (the next one's warm start) are in `out.rotor`.
  void checkpoint(StateArchive& a, PlatformSnapshot& out) override;

  RotorCoupling& rotor() { return *rotor_; }

 private:
  std::shared_ptr<RotorCoupling> rotor_;
  const TowerModule* tower_;
};

}  // namespace fowt::coupling
