#include "coupling/assembly.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <sstream>

#include "aero/wind_definition.hpp"
#include "control/controller_definition.hpp"
#include "core/error.hpp"
#include "core/rotation.hpp"
#include "coupling/module_additional.hpp"
#include "coupling/module_flooding.hpp"
#include "coupling/module_hull.hpp"
#include "coupling/module_potential_flow.hpp"
#include "coupling/module_mooring.hpp"
#include "coupling/module_rotor.hpp"
#include "coupling/module_tower.hpp"
#include "coupling/module_wave_drift.hpp"
#include "coupling/module_windage.hpp"
#include "coupling/mooring_wave_kinematics.hpp"
#include "mooring/linear_mooring.hpp"
#include "mooring/lumped_mass_mooring.hpp"
#include "mooring/mooring_definition.hpp"
#include "mooring/quasi_static_mooring.hpp"

namespace fowt::coupling {

bool tabulated_kinematics(const SystemDefinition& def, std::size_t n_components) {
  return n_components > 0 && (def.sim.wave_kinematics == WaveKinematicsMode::cached ||
                              (def.sim.wave_kinematics == WaveKinematicsMode::automatic && n_components > 4));
}

double wave_table_step(const std::vector<hydro::WaveComponent>& components) {
  double wmax = 0.0;
  for (const auto& c : components) wmax = std::max(wmax, c.omega_rads);
  return wmax > 0.0 ? std::min(0.25, 2.0 * kPi / wmax / 10.0) : 1.0;
}

RigidMotion initial_pose(const SystemDefinition& def) {
  const Vec6& d = def.sim.initial_displacement;
  RigidMotion pose;
  pose.position_m = d.head<3>();
  pose.orientation = rotation_from_euler(d(3), d(4), d(5));
  return pose;
}

mooring::MooringEnvironment mooring_environment(const SystemDefinition& def) {
  return {def.sea.density_kgm3, def.sea.gravity_ms2, def.sea.depth_m};
}

namespace {

std::shared_ptr<const hydro::WaveKinematicsCache> kinematics_table(const SystemDefinition& def, const hydro::Hull& hull,
                                                                   const hydro::WaveField& field) {
  if (!tabulated_kinematics(def, field.components().size())) return nullptr;
  double dt = def.sim.wave_cache_dt_s;
  if (dt <= 0.0) dt = wave_table_step(field.components());
  // The strips at the pose the run starts from (its initial displacement; about its equilibrium).
  return std::make_shared<const hydro::WaveKinematicsCache>(field, hull.cache_points(initial_pose(def)),
                                                            def.sim.t_end_s + 2.0 * dt, dt,
                                                            static_cast<std::size_t>(std::max(1, def.sim.threads)),
                                                            static_cast<std::size_t>(def.sim.wave_table_mb * 1048576.0));
}

/// The potential-flow hull, after the strips in the same stage (its loads join their HydroF*i),
/// with its excitation tabulated over the run for this sea (none in still water).
std::unique_ptr<PotentialFlowModule> potential_flow_module(const SystemDefinition& def, const hydro::WaveField& waves) {
  auto pf = std::make_shared<const hydro::PotentialFlowDefinition>(*def.hull.potential_flow);
  std::shared_ptr<const hydro::WaveExcitation> exc;
  if (!waves.still()) {
    const double dt = wave_table_step(waves.components());
    if (pf->excitation_model == hydro::ExcitationModel::coefficients && pf->excitation)
      exc = std::make_shared<const hydro::WaveExcitation>(*pf->excitation, waves.components(), def.sim.t_end_s + 2.0 * dt, dt);
    else if (pf->excitation_model == hydro::ExcitationModel::state_space && pf->excitation_ss)
      exc = std::make_shared<const hydro::WaveExcitation>(*pf->excitation_ss, waves.components(), def.sim.t_end_s + 2.0 * dt, dt);
  }
  return std::make_unique<PotentialFlowModule>(std::move(pf), def.sea, std::move(exc), def.sim.dt_s);
}

/// A builder's message as errors of the case's key `key`: each line not already under it prefixed.
InputError under_key(const InputError& e, const std::string& key) {
  std::istringstream lines(e.what());
  std::string out;
  for (std::string l; std::getline(lines, l);) {
    const bool under = l.rfind(key + ":", 0) == 0 || l.rfind(key + ".", 0) == 0 || l.rfind(key + "[", 0) == 0;
    out += (out.empty() ? "" : "\n") + (under ? l : key + ": " + l);
  }
  return InputError(out);
}

/// The flexible tower; what only the model can check (stations, stiffness, mesh, mode count) said
/// as errors of the case's `tower` key, each line of the message.
structure::FlexibleTower tower_model(const structure::FlexibleTowerInput& in) {
  try {
    return structure::FlexibleTower::create(in);
  } catch (const InputError& e) {
    throw under_key(e, "tower");
  }
}

/// The rotor's aerodynamics; what only the model can check (blade span against the airfoils,
/// precone, ...) said as errors of the case's `rotor` key.
std::shared_ptr<const aero::RotorAero> rotor_model(const aero::RotorDefinition& def) {
  try {
    return std::make_shared<const aero::RotorAero>(def);
  } catch (const InputError& e) {
    throw under_key(e, "rotor");
  }
}

/// The elastic blades; what only their modal model can check (ElastoDyn's mode-shape sums, the
/// stiffness) said as errors of the case's `rotor.blades` key, each line of the message.
std::shared_ptr<const ElasticBlades> elastic_blades(const SystemDefinition& def) {
  try {
    return std::make_shared<const ElasticBlades>(*def.rotor->elastic_blades, def.rotor->rotor, def.sea.gravity_ms2);
  } catch (const InputError& e) {
    throw under_key(e, "rotor.blades");
  }
}

struct MakeMooring {
  const SystemDefinition& def;
  const std::shared_ptr<const hydro::WaveField>& waves;
  mooring::MooringEnvironment env() const { return mooring_environment(def); }

  std::unique_ptr<mooring::MooringModel> operator()(std::monostate) const { return nullptr; }
  std::unique_ptr<mooring::MooringModel> operator()(const mooring::LinearMooringDefinition& d) const {
    return std::make_unique<mooring::LinearMooring>(d.stiffness, wrench_from_vector(d.preload));
  }
  std::unique_ptr<mooring::MooringModel> operator()(const mooring::QuasiStaticMooringDefinition& d) const {
    return std::make_unique<mooring::QuasiStaticMooring>(d.lines, env(), initial_pose(def));
  }
  std::unique_ptr<mooring::MooringModel> operator()(const mooring::LumpedMassMooringDefinition& d) const {
    // The lines feel the current on their relative velocity, and with `waves: true` the waves.
    mooring::FluidVelocity fluid;
    if (def.current.kind != hydro::CurrentKind::none)
      fluid = [current = def.current, sea = def.sea](const Vec3& r, double) { return current.velocity(r.z(), sea); };
    auto m = std::make_unique<mooring::LumpedMassMooring>(d.lines, env(), d.options, initial_pose(def), fluid);
    if (m->wants_wave_kinematics() && waves && !waves->still())
      m->set_wave_kinematics(mooring_wave_kinematics(waves, def.sim.ramp));
    return m;
  }
};

}  // namespace

std::unique_ptr<mooring::MooringModel> build_mooring(const SystemDefinition& def,
                                                     std::shared_ptr<const hydro::WaveField> waves) {
  return std::visit(MakeMooring{def, waves}, def.mooring);
}

System build_system(const SystemDefinition& def, const BuildOptions& options) {
  // The slender-body drift's coefficients come from its stage (resolve_model_stages); in still water
  // they are none (its loads are zero, its channels there all the same).
  std::optional<hydro::DriftCoefficients> still_drift;
  if (def.slender_drift && !def.wave_drift && !def.wave_drift_qtf) {
    if (options.waves) throw Error("build_system: the slender-body drift stage has not run (resolve_model_stages)");
    still_drift = hydro::DriftCoefficients{};
  }
  const hydro::DriftCoefficients* drift = def.wave_drift ? &*def.wave_drift : still_drift ? &*still_drift : nullptr;
  const auto t_waves = std::chrono::steady_clock::now();
  auto waves = std::make_shared<const hydro::WaveField>(
      options.waves ? hydro::WaveField(hydro::discretise(def.waves, def.sea, def.wave_discretisation), def.sea,
                                       def.stretching)
                    : hydro::WaveField());
  double wave_setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_waves).count();
  auto hull = std::make_shared<const hydro::Hull>(def.hull, def.sea);
  std::unique_ptr<mooring::MooringModel> moor = build_mooring(def, waves);
  std::vector<structure::RigidMass> masses = def.masses;
  std::shared_ptr<const TowerCoupling> tower;
  if (def.tower) {
    tower = std::make_shared<const TowerCoupling>(tower_model(*def.tower), def.sea.gravity_ms2);
    for (const auto& m : tower->tower().rigid_masses()) masses.push_back(m);
  }
  structure::RigidBody body(structure::MassProperties::combine(masses), def.sea.gravity_ms2);
  System sys;
  sys.platform = std::make_unique<FloatingPlatform>(std::move(body), waves, def.sim.ramp, def.sim.free_dofs);
  FloatingPlatform& p = *sys.platform;
  // The load modules (coupling/load_module.hpp); their stages fix the order they are summed in.
  const auto t_table = std::chrono::steady_clock::now();
  auto table = kinematics_table(def, *hull, *waves);
  wave_setup_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_table).count();
  sys.wave_setup_s = wave_setup_s;
  p.add(std::make_unique<HullModule>(hull, waves, std::move(table), def.current));
  if (def.hull.potential_flow) p.add(potential_flow_module(def, *waves));
  if (moor) p.add(std::make_unique<MooringModule>(std::move(moor)));
  p.add(std::make_unique<AdditionalLoadsModule>(def.additional));
  const TowerModule* tower_module = nullptr;
  if (tower) tower_module = &static_cast<TowerModule&>(p.add(std::make_unique<TowerModule>(tower)));
  if (drift || def.wave_drift_qtf) {  // tabulated over the run for this sea (zero in still water)
    const double dt = wave_table_step(waves->components());
    p.add(std::make_unique<WaveDriftModule>(
        def.wave_drift_qtf  // method full
            ? std::make_shared<const hydro::WaveDrift>(*def.wave_drift_qtf, waves->components(), def.sim.t_end_s + dt, dt)
            : std::make_shared<const hydro::WaveDrift>(*drift, waves->components(), def.sim.t_end_s + dt, dt)));
  }
  if (!def.flooding.empty())
    p.add(std::make_unique<FloodingModule>(
        std::make_shared<FloodingCoupling>(def.flooding, def.sea.density_kgm3, def.sea.gravity_ms2), p.sea_surface()));
  // One wind for the rotor and the windage (null: still air).
  const std::shared_ptr<const aero::WindField> wind = aero::has_wind(def.wind) ? aero::make_wind(def.wind) : nullptr;
  if (def.rotor) {
    if (!tower_module) throw InputError("rotor: needs a `tower` section to stand on");
    auto rotor = rotor_model(def.rotor->rotor);
    auto coupling =
        std::make_shared<RotorCoupling>(rotor, def.rotor->drivetrain, wind ? wind : std::make_shared<const aero::StillAir>());
    if (def.rotor->elastic_blades) coupling->set_elastic_blades(elastic_blades(def));
    p.add(std::make_unique<RotorModule>(std::move(coupling), *tower_module));
    sys.controller = control::make_controller(def.rotor->controller);
  }
  // Windage: the above-water hull and topsides in the same wind as the rotor (not ramped), above
  // the still-water level.
  if (def.windage)
    p.add(std::make_unique<WindageModule>(std::make_shared<const aero::Windage>(*def.windage), wind, def.sea.mean_level_m));
  return sys;
}

}  // namespace fowt::coupling
