#pragma once
/// \file Second-order slow-drift loads as a load module (hydro::WaveDrift, tabulated for the
/// platform's sea), scaled by the square of the wave ramp; none in still water.
#include <memory>

#include "coupling/load_module.hpp"
#include "hydro/wave_drift.hpp"

namespace fowt::coupling {

class WaveDriftModule final : public LoadModule {
 public:
  explicit WaveDriftModule(std::shared_ptr<const hydro::WaveDrift> drift) : drift_(std::move(drift)) {}

  LoadStage stage() const override { return LoadStage::wave_drift; }
  std::string name() const override { return "wave_drift"; }
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;

  const hydro::WaveDrift& drift() const { return *drift_; }

 private:
  std::shared_ptr<const hydro::WaveDrift> drift_;
};

}  // namespace fowt::coupling
