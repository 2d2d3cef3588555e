#pragma once
/// \file The validated description of one floating system and its run: what io/ produces from a
/// case file and what the builder (coupling/assembly.hpp) builds the models from. Values only:
/// where a module comes in kinds, the kind is a std::variant of their parameters. All SI, angles
/// in rad.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/arkode_integrator.hpp"
#include "coupling/module_additional.hpp"
#include "coupling/hht_integrator.hpp"
#include "coupling/linear_options.hpp"
#include "coupling/stability_options.hpp"
#include "coupling/ramp.hpp"
#include "coupling/rotor_coupling.hpp"
#include "aero/rotor_aero.hpp"
#include "aero/windage.hpp"
#include "aero/wind_definition.hpp"
#include "control/controller_definition.hpp"
#include "control/shutdown_controller.hpp"
#include "hydro/current_profile.hpp"
#include "hydro/flooding.hpp"
#include "hydro/drift_qtf.hpp"
#include "hydro/slender_body_qtf.hpp"
#include "hydro/wave_drift.hpp"
#include "hydro/hull_definition.hpp"
#include "hydro/sea_environment.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/wave_field.hpp"
#include "mooring/mooring_definition.hpp"
#include "structure/flexible_tower.hpp"
#include "structure/mass_properties.hpp"

namespace fowt::coupling {

enum class IntegratorKind { hht, arkode };

/// How incident-wave kinematics reach the hull.
enum class WaveKinematicsMode {
  automatic,  ///< cached when the sea has more than a few components, else exact
  cached,     ///< tabulated at the strips' initial positions on a time grid (HydroDyn WaveDisp = 0)
  exact,      ///< summed over components at every strip's instantaneous position (costly)
};

struct SimulationOptions {
  double dt_s = 0.05;
  double t_end_s = 100.0;
  IntegratorKind integrator = IntegratorKind::hht;
  HhtOptions hht;
  ArkodeOptions arkode;
  Ramp ramp;
  Vec6 initial_displacement = Vec6::Zero();  ///< surge sway heave [m], roll pitch yaw [rad]
  Vec6 initial_velocity = Vec6::Zero();      ///< [m/s], [rad/s] (global)
  std::array<bool, 6> free_dofs = {true, true, true, true, true, true};
  /// Start from the static equilibrium (gravity, buoyancy, mooring, steady rotor loads, still
  /// water) instead of the initial displacement: platform offset and heel, tower deflection.
  bool equilibrium = false;
  double initial_tower_fa_m = 0.0;  ///< initial tower-top deflection in the first fore-aft mode [m]
  double initial_tower_ss_m = 0.0;  ///< ... in the first side-side mode [m]
  WaveKinematicsMode wave_kinematics = WaveKinematicsMode::automatic;
  double wave_cache_dt_s = 0.0;  ///< 0 = automatic (a tenth of the shortest wave period, at most 0.25 s)
  double wave_table_mb = 64.0;   ///< the table's samples held at most [MB = 2^20 bytes]; longer runs stream it in blocks
  /// Threads the run may use (the wave-kinematics cache's build): the caller's budget, not the
  /// case's (`run --threads`; a sweep's designs 1 each, as the sweep runs designs in parallel).
  int threads = 1;
  /// States no model here holds, which stop a run as a numerical failure (analysis/run_limits):
  /// heel (the body's z axis from the vertical) past max_heel; a moored platform further than
  /// max_offset from where it started (0: ten water depths; an unmoored one has no limit); the
  /// body's reference point below the seabed, always.
  double max_heel_rad = 1.5707963267948966;
  double max_offset_m = 0.0;
  bool operator==(const SimulationOptions&) const = default;
};

/// The time-series file `fowtsim run` writes (io/output_table.hpp): OpenFAST-style text `.out`, or
/// OpenFAST binary `.outb` (FileID 3, float64; `binary_int16`: FileID 2, 16-bit compressed).
enum class OutputFormat { text, binary, binary_int16 };

struct OutputOptions {
  std::vector<std::string> channels;  ///< empty = default set
  int decimation = 1;                 ///< write every n-th step
  OutputFormat format = OutputFormat::text;
  bool operator==(const OutputOptions&) const = default;
};

/// A rotor on the tower top, its wind and its controller.
struct RotorSetup {
  aero::RotorDefinition rotor;
  DrivetrainDefinition drivetrain;
  /// The controller; none (monostate) = fixed demands (initial_pitch, generator torque 0).
  control::ControllerDefinition controller;
  double initial_rotor_speed_rads = 0.0;  ///< used unless `steady_start`
  double initial_pitch_rad = 0.0;         ///< used unless `steady_start`
  /// Start at the steady operating point of the mean hub wind (rotor speed, pitch, torque).
  bool steady_start = true;
  /// `rotor.shutdown`: the controller wrapped in a ShutdownController (a grid loss or a scheduled
  /// stop: feather at a rate, torque off, IEC 61400-1 DLC 2.x / 5.1); none = never.
  std::optional<control::ShutdownParams> shutdown;
  /// `rotor.blades: {model: elastic}`: ElastoDyn's modal blades (coupling/elastic_blades.hpp); none = rigid.
  std::optional<ElasticBladesDefinition> elastic_blades;
  bool operator==(const RotorSetup&) const = default;
};

struct SystemDefinition {
  std::string title;
  hydro::SeaEnvironment sea;
  std::vector<hydro::WaveSystem> waves;
  hydro::Discretisation wave_discretisation;
  hydro::Stretching stretching = hydro::Stretching::wheeler;
  hydro::CurrentProfile current;
  std::vector<structure::RigidMass> masses;
  /// Flexible tower with the RNA on top (none = the tower and RNA are rigid masses, if any, of
  /// `masses`). Its undeformed mass is added to the platform's by the Simulation.
  std::optional<structure::FlexibleTowerInput> tower;
  /// Rotor with drivetrain DOF and controller (needs `tower`).
  std::optional<RotorSetup> rotor;
  /// The wind (monostate = still air).
  aero::WindDefinition wind;
  hydro::HullDefinition hull;
  /// Mean-drift coefficients for the second-order slow-drift loads (`platform.wave_drift`; none: off).
  std::optional<hydro::DriftCoefficients> wave_drift;
  /// `platform.wave_drift` with `method: full`: the full difference-frequency QTF (replaces
  /// `wave_drift`'s Newman approximation; none: off).
  std::optional<hydro::DriftQtf> wave_drift_qtf;
  /// Or the slender-body mean drift of the hull's members (`platform.wave_drift: {source:
  /// slender_body}`), built for the sea's headings when the platform is (coupling/slender_drift.hpp).
  std::optional<hydro::SlenderDriftOptions> slender_drift;
  /// Compartments, openings, prescribed flooding, downflooding points (empty: an intact hull).
  hydro::FloodingDefinition flooding;
  /// Wind drag on the above-water hull and topsides (`platform.windage`), in `wind`; none = no
  /// windage. Cylinders from the hull (`from_hull`) are already expanded into its items.
  std::optional<aero::WindageDefinition> windage;
  /// The mooring (monostate = none).
  mooring::MooringDefinition mooring;
  AdditionalLoads additional;
  SimulationOptions sim;
  OutputOptions out;
  LinearOptions linear;  ///< `fowtsim linear` (defaults filled by the reader)
  StabilityOptions stability;  ///< `fowtsim stability`
  bool operator==(const SystemDefinition&) const = default;
};

}  // namespace fowt::coupling
