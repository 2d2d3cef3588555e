#pragma once
/// \file The one builder: every model of a SystemDefinition built exactly once - the sea and its
/// kinematics table, the hull, the mooring with the fluid it feels (current and waves), the rigid
/// body with the tower's undeformed mass, the flexible tower, the rotor on it, the drift, the
/// compartments, the windage, and the controller. run, check, linear, stability, modes, mooring,
/// curve and sweep all build through it (docs/architecture.md).
#include <memory>
#include <vector>

#include "control/controller.hpp"
#include "coupling/floating_platform.hpp"
#include "coupling/system_definition.hpp"
#include "mooring/mooring_model.hpp"

namespace fowt::coupling {

struct BuildOptions {
  /// false: still water (no wave field, no kinematics table), for what needs only the calm system
  /// (static analyses, checking a case).
  bool waves = true;
};

/// A built system: the platform with every load module on it, and the controller (null: none).
struct System {
  std::unique_ptr<FloatingPlatform> platform;
  std::unique_ptr<control::Controller> controller;
  double wave_setup_s = 0.0;  ///< wall time of the sea's components and the kinematics table's set-up [s]
};

/// Builds every model of `def` once. The stages that need a model first (the slender-body drift's
/// RAOs: analysis/model_stages.hpp) must have run. Throws InputError for what only the models check.
System build_system(const SystemDefinition& def, const BuildOptions& options = {});

/// The mooring of `def` with both fluid hooks of lumped-mass lines wired: the current always, the
/// incident waves (`waves`, ramped as the hull's) when the lines ask for them. Null for none.
std::unique_ptr<mooring::MooringModel> build_mooring(const SystemDefinition& def,
                                                     std::shared_ptr<const hydro::WaveField> waves = nullptr);

/// The platform's pose at the start of a run as the case gives it (its initial displacement): the
/// lines' initial shape, the strips' positions for the kinematics table.
RigidMotion initial_pose(const SystemDefinition& def);

/// What the mooring sees of the sea (mooring/ does not include hydro/).
mooring::MooringEnvironment mooring_environment(const SystemDefinition& def);

/// Whether the hull reads the incident waves of a sea of `n_components` from a table (HydroDyn
/// WaveDisp = 0: `simulation.wave_kinematics: cached`, or automatic with more than 4 components)
/// or sums them at each strip's position.
bool tabulated_kinematics(const SystemDefinition& def, std::size_t n_components);

/// The time step of the tables over a run of a sea's kinematics and drift loads: a tenth of the
/// shortest wave period, at most 0.25 s; 1 s without waves.
double wave_table_step(const std::vector<hydro::WaveComponent>& components);

}  // namespace fowt::coupling
