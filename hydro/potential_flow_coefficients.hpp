#pragma once
/// \file First-order potential-flow coefficients of a hull, as a panel code gives them (WAMIT
/// `.1`, `.3`, `.hst`; HAMS, Capytaine and NEMOH write the same formats) and as HydroDyn's
/// state-space fits give them (`.ss`, `.ssexctn`). Plain data, dimensional (SI), about the
/// platform reference point in the platform's axes at its mean position (where the panel code
/// put the body). The readers (io/wamit_first_order.hpp, io/hydrodyn_state_space.hpp) make the
/// files' non-dimensional values dimensional; hydro/radiation_*.hpp and the potential-flow hull
/// use them.
#include <array>
#include <complex>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace fowt::hydro {

/// Added mass A(w) [kg, kg m, kg m^2] and radiation damping B(w) [N s/m, N s, N m s] over
/// frequency (WAMIT `.1`).
struct RadiationCoefficients {
  std::vector<double> omega_rads;  ///< finite frequencies, ascending, > 0
  std::vector<Mat6> added_mass;    ///< A(omega_rads[i])
  std::vector<Mat6> damping;       ///< B(omega_rads[i])
  Mat6 added_mass_infinite = Mat6::Zero();  ///< A(inf): WAMIT's row of period PER = 0
  bool has_infinite = false;
  Mat6 added_mass_zero = Mat6::Zero();  ///< A(0): WAMIT's row of period PER = -1
  bool has_zero = false;
  std::string source;  ///< the file, for messages
  bool operator==(const RadiationCoefficients&) const = default;
};

/// First-order wave excitation per unit wave amplitude [N/m, N m/m] (WAMIT `.3`, diffraction
/// plus Froude-Krylov), WAMIT's convention: a regular wave of elevation
/// eta(t) = Re{a e^{i w t}} at the reference point, travelling towards beta, gives the force
/// F(t) = Re{a X(w, beta) e^{i w t}}.
struct ExcitationCoefficients {
  std::vector<double> omega_rads;   ///< ascending, > 0
  std::vector<double> heading_rad;  ///< WAMIT's BETA (the direction the wave travels towards), ascending
  /// x[h * omega_rads.size() + i] = X(omega_rads[i], heading_rad[h])
  std::vector<Vec6c> x;
  std::string source;

  const Vec6c& at(std::size_t heading, std::size_t omega) const { return x[heading * omega_rads.size() + omega]; }
  bool operator==(const ExcitationCoefficients&) const = default;
};

/// Hydrostatic restoring of the wetted surface about the reference point (WAMIT `.hst`): the
/// water plane and the buoyancy's moment arm only, no gravity term [N/m, N, N m/rad].
struct HydrostaticCoefficients {
  Mat6 stiffness = Mat6::Zero();
  std::string source;
  bool operator==(const HydrostaticCoefficients&) const = default;
};

/// A state-space fit of the radiation memory (HydroDyn's `.ss`, RdtnMod 2):
///   dx/dt = A x + B v,   F_memory = -C x,
/// v the platform's six velocities, F_memory the radiation force beyond -A(inf) dv/dt, so that
/// C e^{A t} B is the retardation kernel K(t).
struct StateSpaceRadiation {
  MatX a;  ///< n x n
  MatX b;  ///< n x 6
  MatX c;  ///< 6 x n
  std::array<int, 6> states_per_dof{};
  std::string source;
  bool operator==(const StateSpaceRadiation&) const = default;
};

/// A state-space fit of the first-order excitation for one heading (HydroDyn's `.ssexctn`,
/// ExctnMod 2), causal by a time shift tc:
///   dx/dt = A x + B eta(t + tc),   F = C x,
/// eta the wave elevation at the reference point.
struct StateSpaceExcitation {
  double heading_rad = 0.0;
  double time_offset_s = 0.0;  ///< tc
  MatX a;                      ///< n x n
  MatX b;                      ///< n x 1
  MatX c;                      ///< 6 x n
  std::array<int, 6> states_per_dof{};
  std::string source;
  bool operator==(const StateSpaceExcitation&) const = default;
};

}  // namespace fowt::hydro
