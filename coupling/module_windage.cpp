#include "coupling/module_windage.hpp"

#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

void WindageModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  (void)M;
  out.windage = windage_->loads(s.t_s, s.body, wind_.get(), waterline_z_m_);
  if (s.load_fraction != 1.0) out.windage = s.load_fraction * out.windage;
  F.head<6>() += to_vector(out.windage);
}

}  // namespace fowt::coupling
