#pragma once
/// \file The radiation (and diffraction) problem of the six rigid modes at finite frequencies, in deep water or of a
/// finite depth: the rigid-mode solve (rigid_modes.hpp) with the wave Green function (wave_green_function.hpp,
/// finite_depth_green_function.hpp) at each frequency, K = omega^2 / g, and the added mass and damping from its pressure integral
/// -rho integral phi_j n_i dS = A_ij - i B_ij / omega (WAMIT's e^{i omega t}: the force on the body
/// of a unit velocity of mode j is -(i omega A + B)). Symmetry is used as in the Rankine solve.
/// Irregular frequencies are removed with `irregular_lid`; without it, near them (for a floating
/// body, above K a of about 2-3 for its waterline's size a) A, B and X are wrong.
#include <limits>
#include <vector>

#include "core/types.hpp"
#include "panel/panel_mesh.hpp"

namespace fowt::panel {

struct RadiationOptions {
  double density = 1025.0;        ///< rho [kg/m^3]
  double gravity = 9.80665;       ///< g [m/s^2]
  Vec3 reference = Vec3::Zero();  ///< the point the rotations are about
  /// Diffraction: the headings of the incident waves (WAMIT's BETA, the direction they travel
  /// towards) [rad]; none: radiation only.
  std::vector<double> headings_rad;
  /// The water depth [m]: infinity (deep water, wave_green_function.hpp) or finite
  /// (finite_depth_green_function.hpp; the body above z = -depth).
  double depth = std::numeric_limits<double>::infinity();
  /// Remove the irregular frequencies with a lid on the interior free surface (rigid_modes.hpp).
  bool irregular_lid = false;
};

struct RadiationResult {
  std::vector<double> omega;  ///< [rad/s], as given
  std::vector<Mat6> added_mass;  ///< A(omega) [kg, kg m, kg m^2]
  std::vector<Mat6> damping;     ///< B(omega) [N s/m, N s, N m s]
  std::size_t panels = 0;        ///< the wetted panels solved (symmetry unfolded)
  /// With headings: the exciting force per unit amplitude [N/m, N m/m], excitation[w][h] at
  /// omega[w] and headings_rad[h], from the diffraction potentials; haskind the same by Haskind's
  /// relation from the radiation potentials.
  std::vector<std::vector<Vec6c>> excitation, haskind;
};

/// A(omega) and B(omega) at each omega (> 0, finite: InputError otherwise). `progress`, if given,
/// is called after each frequency with its index.
RadiationResult solve_radiation(const PanelMesh& mesh, const std::vector<double>& omega, const RadiationOptions& opt = {},
                                void (*progress)(std::size_t done, std::size_t total) = nullptr);

}  // namespace fowt::panel
