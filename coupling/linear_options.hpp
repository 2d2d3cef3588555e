#pragma once
/// \file What `fowtsim linear` computes for a case (the case file's `linear` section).
#include <vector>

#include "core/types.hpp"
#include "hydro/sea_state.hpp"

namespace fowt::coupling {

struct LinearOptions {
  std::vector<double> omega_rads;    ///< RAO frequencies (default 200 from 0.005 to 0.35 Hz)
  std::vector<double> headings_rad;  ///< wave travel directions (default 0, 45, ..., 315 deg)
  /// The sea the drag is linearised for and the response spectra are computed in; empty: the
  /// case's own environment.waves.
  std::vector<hydro::WaveSystem> sea;
  int drag_iterations = 30;          ///< fixed-point iterations of the drag linearisation, >= 1
  double drag_tolerance = 1e-3;      ///< relative change of the drag coefficients to stop, > 0

  /// The defaults above, filled where empty.
  void fill_defaults() {
    if (omega_rads.empty())
      for (int i = 0; i < 200; ++i) omega_rads.push_back(2.0 * kPi * (0.005 + (0.35 - 0.005) * i / 199.0));
    if (headings_rad.empty())
      for (int i = 0; i < 8; ++i) headings_rad.push_back(i * kPi / 4.0);
  }
  bool operator==(const LinearOptions&) const = default;
};

}  // namespace fowt::coupling
