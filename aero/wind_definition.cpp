#include "aero/wind_definition.hpp"

namespace fowt::aero {

namespace {
struct Make {
  std::shared_ptr<const WindField> operator()(std::monostate) const { return std::make_shared<const StillAir>(); }
  std::shared_ptr<const WindField> operator()(const SteadyWindDefinition& d) const {
    return std::make_shared<const SteadyWind>(d.params, d.gust);
  }
  std::shared_ptr<const WindField> operator()(const FullFieldWindDefinition& d) const {
    return std::make_shared<const FullFieldWind>(d.data, d.options);
  }
};
}  // namespace

std::shared_ptr<const WindField> make_wind(const WindDefinition& def) { return std::visit(Make{}, def); }

}  // namespace fowt::aero
