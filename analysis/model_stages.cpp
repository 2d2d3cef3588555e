#include "analysis/model_stages.hpp"

#include "analysis/slender_drift.hpp"
#include "coupling/assembly.hpp"

namespace fowt::analysis {

SystemDefinition resolve_model_stages(const SystemDefinition& def) {
  if (!def.slender_drift || def.wave_drift || def.wave_drift_qtf) return def;
  // The slender-body coefficients for this sea's headings (still water: none, the loads are zero;
  // the drift and its channels are there all the same, as with a QTF file).
  SystemDefinition out = def;
  const std::vector<hydro::WaveComponent> components = hydro::discretise(def.waves, def.sea, def.wave_discretisation);
  out.wave_drift = components.empty()
                       ? hydro::DriftCoefficients{}
                       : slender_body_drift(def, distinct_headings(components),
                                            !tabulated_kinematics(def, components.size()));
  out.slender_drift.reset();
  return out;
}

}  // namespace fowt::analysis
