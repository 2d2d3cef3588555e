#pragma once
/// \file Linear analysis of a system as a few numbers, for design screening (`fowtsim sweep`) and the
/// setup shared with `fowtsim linear`: the equilibrium in calm water, the linearised system, the
/// drag linearised for the sea, and from them the natural periods, RAO peaks and significant
/// responses of the six platform DOFs.
#include "analysis/coupling_types.hpp"
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "analysis/frequency_response.hpp"
#include "analysis/linear_model.hpp"
#include "analysis/simulation.hpp"

namespace fowt::analysis {

/// The system at its calm-water equilibrium (mean wind and current, no waves), linearised.
struct LinearSetup {
  std::unique_ptr<Simulation> sim;
  DynamicState state;  ///< the equilibrium
  LinearModel model;
};

/// Builds the system of `sys` at its static equilibrium and linearises it (`fowtsim linear`).
LinearSetup linear_setup(SystemDefinition sys);

struct LinearScreening {
  static constexpr const char* kDofs[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::array<double, 6> period_s;         ///< natural period of the mode dominated by each DOF (NaN: none)
  std::array<double, 6> damping_ratio;    ///< its damping ratio
  std::array<double, 6> rao_peak;         ///< max |RAO| over the case's frequencies and headings [m/m, deg/m]
  std::array<double, 6> rao_peak_period_s;
  std::array<double, 6> significant;      ///< 2 sigma in the linear sea [m, deg] (NaN without a spectral sea)
  Vec6 equilibrium;                       ///< surge, sway, heave [m], roll, pitch, yaw [deg]
  /// When the sea is one regular wave: the RAO at its frequency and heading (the drag linearised for
  /// its amplitude), to compare with the time domain's first harmonic. NaN otherwise.
  std::array<double, 6> wave_rao;         ///< |RAO| [m/m, deg/m]
  std::array<double, 6> wave_rao_phase_deg;  ///< lead over the wave elevation at the origin
  double wave_period_s = NAN;
  double wave_heading_deg = NAN;
};

/// The screening numbers of `sys` (its `linear` section: frequencies, headings, sea). Coarser
/// integration grids than `fowtsim linear`'s (80 points for the drag linearisation, response
/// spectra every 0.02 rad/s to 2.5 rad/s): significant responses within about 1 % of its values.
LinearScreening screen_linear(const SystemDefinition& sys);

}  // namespace fowt::analysis
