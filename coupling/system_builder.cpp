#include "coupling/system_builder.hpp"

#include <algorithm>
#include <optional>

#include "core/error.hpp"
#include "coupling/module_additional.hpp"
#include "coupling/module_flooding.hpp"
#include "coupling/module_hull.hpp"
#include "coupling/module_mooring.hpp"
#include "coupling/module_rotor.hpp"
#include "coupling/module_tower.hpp"
#include "coupling/module_wave_drift.hpp"
#include "coupling/module_windage.hpp"
#include "coupling/mooring_wave_kinematics.hpp"
#include "coupling/slender_drift.hpp"
#include "mooring/lumped_mass_mooring.hpp"

namespace fowt::coupling {

std::unique_ptr<FloatingPlatform> build_platform(const SystemDefinition& def, hydro::WaveField wave_field,
                                                 std::shared_ptr<const hydro::WaveKinematicsCache> cache) {
  auto waves = std::make_shared<const hydro::WaveField>(std::move(wave_field));
  auto hull = std::make_shared<const hydro::Hull>(def.hull, def.sea);
  std::unique_ptr<mooring::MooringModel> moor;
  if (def.make_mooring) moor = def.make_mooring();
  // Lumped-mass lines that asked for waves (`mooring: {waves: true}`) get the incident-wave
  // kinematics, ramped as the hull's; their current hook is set by io/ (current only).
  if (auto* lm = dynamic_cast<mooring::LumpedMassMooring*>(moor.get()); lm && lm->wants_wave_kinematics() && !waves->still())
    lm->set_wave_kinematics(mooring_wave_kinematics(waves, def.sim.ramp));
  std::vector<structure::RigidMass> masses = def.masses;
  std::shared_ptr<const TowerCoupling> tower;
  if (def.tower) {
    tower = std::make_shared<const TowerCoupling>(structure::FlexibleTower::create(*def.tower), def.sea.gravity_ms2);
    for (const auto& m : tower->tower().rigid_masses()) masses.push_back(m);
  }
  structure::RigidBody body(structure::MassProperties::combine(masses), def.sea.gravity_ms2);
  auto p = std::make_unique<FloatingPlatform>(std::move(body), waves, def.sim.ramp, def.sim.free_dofs);
  // The load modules (coupling/load_module.hpp); their stages fix the order they are summed in.
  p->add(std::make_unique<HullModule>(hull, waves, std::move(cache), def.current));
  if (moor) p->add(std::make_unique<MooringModule>(std::move(moor)));
  p->add(std::make_unique<AdditionalLoadsModule>(def.additional));
  const TowerModule* tower_module = nullptr;
  if (tower) tower_module = &static_cast<TowerModule&>(p->add(std::make_unique<TowerModule>(tower)));
  // The slender-body coefficients for this sea's headings (still water: none, the loads are zero;
  // the drift and its channels are there all the same, as with a QTF file).
  std::optional<hydro::DriftCoefficients> slender;
  if (def.slender_drift && !def.wave_drift && !def.wave_drift_qtf)
    slender = waves->components().empty() ? hydro::DriftCoefficients{}
                                           : slender_body_drift(def, distinct_headings(waves->components()),
                                                                p->wave_cache() == nullptr);
  const hydro::DriftCoefficients* drift = def.wave_drift ? &*def.wave_drift : slender ? &*slender : nullptr;
  if (drift || def.wave_drift_qtf) {  // tabulated over the run for this sea (zero in still water)
    double wmax = 0.0;
    for (const auto& c : waves->components()) wmax = std::max(wmax, c.omega_rads);
    const double dt = wmax > 0.0 ? std::min(0.25, 2.0 * kPi / wmax / 10.0) : 1.0;
    std::shared_ptr<const hydro::WaveDrift> wd =
        def.wave_drift_qtf  // method full
            ? std::make_shared<const hydro::WaveDrift>(*def.wave_drift_qtf, waves->components(), def.sim.t_end_s + dt, dt)
            : std::make_shared<const hydro::WaveDrift>(*drift, waves->components(), def.sim.t_end_s + dt, dt);
    p->add(std::make_unique<WaveDriftModule>(std::move(wd)));
  }
  if (!def.flooding.empty())
    p->add(std::make_unique<FloodingModule>(
        std::make_shared<FloodingCoupling>(def.flooding, def.sea.density_kgm3, def.sea.gravity_ms2), p->sea_surface()));
  if (def.rotor) {
    if (!tower_module) throw InputError("rotor: needs a `tower` section to stand on");
    std::shared_ptr<const aero::WindField> wind = def.wind;
    if (!wind) wind = std::make_shared<const aero::StillAir>();
    auto rotor = std::make_shared<const aero::RotorAero>(def.rotor->rotor);
    p->add(std::make_unique<RotorModule>(std::make_shared<RotorCoupling>(rotor, def.rotor->drivetrain, wind),
                                         *tower_module));
  }
  // Windage: the above-water hull and topsides in the same wind as the rotor (not ramped), above
  // the still-water level.
  if (def.windage)
    p->add(std::make_unique<WindageModule>(std::make_shared<const aero::Windage>(*def.windage), def.wind,
                                           def.sea.mean_level_m));
  return p;
}

}  // namespace fowt::coupling
