#include "analysis/calm_equilibrium.hpp"

namespace fowt::analysis {

CalmEquilibrium calm_equilibrium(SystemDefinition sys) {
  // The equilibrium in calm water with the mean wind and current; no time-domain sea needed.
  sys.waves.clear();
  sys.sim.initial_displacement.setZero();
  sys.sim.initial_velocity.setZero();
  sys.sim.initial_tower_fa_m = sys.sim.initial_tower_ss_m = 0.0;
  sys.sim.equilibrium = true;
  sys.sim.t_end_s = sys.sim.dt_s;
  sys.sim.ramp = Ramp{};
  CalmEquilibrium e;
  e.sim = std::make_unique<Simulation>(sys);
  e.state = e.sim->initial_state();
  return e;
}

}  // namespace fowt::analysis
