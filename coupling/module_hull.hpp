#pragma once
/// \file The hull as a load module: buoyancy, wave excitation, drag and added mass of its members
/// (hydro::Hull) in the platform's sea and current.
#include <memory>

#include "coupling/load_module.hpp"
#include "hydro/current_profile.hpp"
#include "hydro/hull.hpp"
#include "hydro/wave_field.hpp"
#include "hydro/wave_kinematics_cache.hpp"

namespace fowt::coupling {

class HullModule final : public LoadModule {
 public:
  /// `cache` may be null (kinematics summed at each strip's position); `waves` not.
  HullModule(std::shared_ptr<const hydro::Hull> hull, std::shared_ptr<const hydro::WaveField> waves,
             std::shared_ptr<const hydro::WaveKinematicsCache> cache, hydro::CurrentProfile current);

  LoadStage stage() const override { return LoadStage::hydrodynamics; }
  std::string name() const override { return "hull"; }
  void prepare_output(PlatformSnapshot& out) const override;
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;
  void add_tangent(const LoadState& s, MatX& C, MatX& K) const override;
  void add_linearisation(const RigidMotion& pose, LinearContribution& lc) override;

  const std::shared_ptr<const hydro::Hull>& hull() const { return hull_; }
  const hydro::WaveKinematicsCache* cache() const { return cache_.get(); }
  const hydro::CurrentProfile& current() const { return current_; }

 private:
  std::shared_ptr<const hydro::Hull> hull_;
  std::shared_ptr<const hydro::WaveField> waves_;
  std::shared_ptr<const hydro::WaveKinematicsCache> cache_;
  hydro::CurrentProfile current_;
};

}  // namespace fowt::coupling
