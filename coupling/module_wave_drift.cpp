#include "coupling/module_wave_drift.hpp"

#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

void WaveDriftModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  (void)M;
  if (s.still_water) return;
  const Vec6 d = s.ramp * s.ramp * drift_->loads(s.t_s);  // second order in the wave amplitude
  out.drift = wrench_from_vector(d);
  F.head<6>() += d;
}

}  // namespace fowt::coupling
