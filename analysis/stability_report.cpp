#include "analysis/stability_report.hpp"

#include "analysis/stability_wind.hpp"
#include "core/error.hpp"
#include "coupling/assembly.hpp"

namespace fowt::analysis {

StabilityReport stability_report(const SystemDefinition& sys, const std::string& name) {
  if (sys.hull.members.empty()) throw InputError("stability: " + name + " has no hull (a fixed-base case)");
  if (sys.hull.potential_flow)
    throw InputError("stability: " + name + " has a potential-flow hull (platform.hull.model: potential_flow): "
                     "the righting arms at large angles need the hull's geometry, and its members carry drag only; "
                     "run stability on the strip model of the same hull (its linear restoring is in `fowtsim linear`'s "
                     "matrices)");
  const auto p = coupling::build_system(sys, {.waves = false}).platform;
  const coupling::StabilityOptions& o = sys.stability;
  StabilityReport r;
  r.has_windage = has_wind_heeling(sys);
  for (const StabilityCondition& c : stability_conditions(*p)) {
    StabilityConditionReport cr;
    cr.condition = c;
    try {
      cr.equilibrium = free_floating_equilibrium(*p, c);
    } catch (const NumericalError& err) {  // a result here, not a failure: the curves show why
      cr.equilibrium_error = err.what();
    }
    cr.wind_ms = c.name == "intact" ? o.wind_intact_ms : o.wind_damaged_ms;
    for (double axis : o.axes_rad) {
      const HeelingMoment hm = r.has_windage ? wind_heeling_moment(sys, *p, cr.wind_ms) : HeelingMoment{};
      cr.axes_rad.push_back(axis);
      cr.curves.push_back(gz_curve(*p, c, axis, o, hm));
    }
    r.conditions.push_back(std::move(cr));
  }
  return r;
}

}  // namespace fowt::analysis
