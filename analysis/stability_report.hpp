#pragma once
/// \file `fowtsim stability` as data (the CLI writes it to CSV, Python returns it as arrays): for
/// each loading condition of the case (intact, damaged), the free-floating equilibrium and the
/// righting-arm curves about the case's heel axes with the wind heeling moment (stability.hpp,
/// stability_wind.hpp, the case's `stability:` section; docs/flooding.md).
#include "analysis/coupling_types.hpp"
#include <optional>
#include <string>
#include <vector>

#include "analysis/stability.hpp"
#include "coupling/system_definition.hpp"

namespace fowt::analysis {

struct StabilityConditionReport {
  StabilityCondition condition;
  std::optional<RigidMotion> equilibrium;  ///< none: the condition has no equilibrium (it sinks or capsizes)
  std::string equilibrium_error;           ///< then why (the solver's message)
  double wind_ms = 0.0;                    ///< the heeling wind of this condition (intact or damaged)
  std::vector<double> axes_rad;            ///< one curve per axis
  std::vector<GzCurve> curves;
};

struct StabilityReport {
  bool has_windage = false;  ///< the platform has `windage` (else no heeling moment, no criterion)
  std::vector<StabilityConditionReport> conditions;
};

/// The whole analysis of `sys`; `name` (the case file) stands for it in messages. Throws
/// InputError for a case without a hull or with a potential-flow hull (no geometry for the large
/// angles); a condition without equilibrium is a result, not an error.
StabilityReport stability_report(const SystemDefinition& sys, const std::string& name);

}  // namespace fowt::analysis
