#pragma once
/// \file One linear (Airy) wave component; a sea is a list of them.

namespace fowt::hydro {

/// Elevation of this component: a cos(omega t - k (x cos(beta) + y sin(beta)) + phase), about the SWL.
/// `direction_rad` (beta) is the direction the wave travels towards, from +x counter-clockwise
/// (0 = along +x, with the wind; docs/conventions.md).
struct WaveComponent {
  double amplitude_m = 0.0;      ///< a [m]
  double omega_rads = 0.0;       ///< circular frequency [rad/s], > 0
  double wavenumber_radm = 0.0;  ///< k from the finite-depth dispersion relation [rad/m]
  double phase_rad = 0.0;        ///< phase [rad]
  double direction_rad = 0.0;    ///< propagation direction beta [rad]
  bool operator==(const WaveComponent&) const = default;
};

}  // namespace fowt::hydro
