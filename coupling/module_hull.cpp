#include "coupling/module_hull.hpp"

#include <cmath>

#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

HullModule::HullModule(std::shared_ptr<const hydro::Hull> hull, std::shared_ptr<const hydro::WaveField> waves,
                       std::shared_ptr<const hydro::WaveKinematicsCache> cache, hydro::CurrentProfile current)
    : hull_(std::move(hull)), waves_(std::move(waves)), cache_(std::move(cache)), current_(current) {}

void HullModule::prepare_output(PlatformSnapshot& out) const { out.hull = hull_->make_output(); }

void HullModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  // Calm (static equilibrium, linearisation): no waves, the current scaled by the root of the load
  // fraction (its drag about in proportion).
  const hydro::WaveInput win = s.still_water ? hydro::WaveInput{} : hydro::WaveInput{waves_.get(), cache_.get()};
  hull_->evaluate(s.t_s, s.body, win, current_, s.still_water ? std::sqrt(s.load_fraction) : s.ramp, out.hull);
  F.head<6>() += to_vector(out.hull.total);
  M.topLeftCorner<6, 6>() += out.hull.added_mass;
}

void HullModule::add_tangent(const LoadState& s, MatX& C, MatX& K) const {
  const LinearContribution h = hull_->linearise(s.body);
  K.topLeftCorner<6, 6>() += h.stiffness;
  C.topLeftCorner<6, 6>() += h.damping;
}

void HullModule::add_linearisation(const RigidMotion& pose, LinearContribution& lc) { lc += hull_->linearise(pose); }

}  // namespace fowt::coupling
