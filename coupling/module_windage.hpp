#pragma once
/// \file Wind drag on the above-water hull and topsides (aero::Windage) as a load module: in the
/// case's wind (null = still air), above the still-water level; not ramped (as the rotor's loads),
/// and in still water too (the static equilibrium feels the mean wind), times the load fraction.
#include <memory>

#include "aero/wind_field.hpp"
#include "aero/windage.hpp"
#include "coupling/load_module.hpp"

namespace fowt::coupling {

class WindageModule final : public LoadModule {
 public:
  WindageModule(std::shared_ptr<const aero::Windage> windage, std::shared_ptr<const aero::WindField> wind,
                double waterline_z_m)
      : windage_(std::move(windage)), wind_(std::move(wind)), waterline_z_m_(waterline_z_m) {}

  LoadStage stage() const override { return LoadStage::wind; }
  std::string name() const override { return "windage"; }
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;

  const aero::Windage& windage() const { return *windage_; }

 private:
  std::shared_ptr<const aero::Windage> windage_;
  std::shared_ptr<const aero::WindField> wind_;
  double waterline_z_m_ = 0.0;
};

}  // namespace fowt::coupling
