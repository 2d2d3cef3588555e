#pragma once
/// \file The system built at its calm-water static equilibrium (mean wind and current, no waves,
/// no initial offsets): what `fowtsim linear` linearises about (linear_screening.hpp) and what
/// Python's fowtsim.equilibrium returns.
#include "analysis/coupling_types.hpp"
#include <memory>

#include "analysis/simulation.hpp"

namespace fowt::analysis {

struct CalmEquilibrium {
  std::unique_ptr<Simulation> sim;  ///< built with the waves removed and t_end = dt
  DynamicState state;               ///< the equilibrium (rotor at its start speed)
};

/// Builds `sys` without waves, initial offsets or ramp, with `simulation.equilibrium` on, and takes
/// its initial state. Throws as Simulation's constructor (InputError, NumericalError when the
/// equilibrium solve fails).
CalmEquilibrium calm_equilibrium(SystemDefinition sys);

}  // namespace fowt::analysis
