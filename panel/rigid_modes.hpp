#pragma once
/// \file The Neumann problem of the six rigid-body modes with constant-strength source panels:
/// phi(x) = sum_j sigma_j integral_j G dS, the normal velocity at each panel's centroid equal to
/// the mode's (n, (x - x_ref) x n), solved densely (Eigen PartialPivLU, one factorisation for the
/// six right-hand sides); the influence matrix is filled in parallel over its rows (OpenMP). The
/// added mass A_ij = -rho integral phi_j n_i dS (n out of the body). Lid panels (z = 0 everywhere)
/// are left out of the wetted surface, and used (or generated) with `irregular_lid`; the mesh's
/// planes of symmetry are used when the reference point is on them, else unfolded.
#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/types.hpp"
#include "panel/green_function.hpp"
#include "panel/panel_mesh.hpp"

namespace fowt::panel {

struct RigidModeOptions {
  double density = 1025.0;           ///< rho [kg/m^3]
  Vec3 reference = Vec3::Zero();     ///< the point the rotations are about (WAMIT: the body origin)
  /// Remove the irregular frequencies (WAMIT's IRR = 1): sources also on the interior free surface
  /// (the mesh's own lid panels at z = 0, or waterline_lid.hpp's), whose potential is made zero
  /// there (the extended boundary integral equations, Lee, Newman & Zhu 1996): the interior
  /// Dirichlet problem that has the irregular frequencies as its eigenvalues then has none.
  bool irregular_lid = false;
};

using Mat6c = Eigen::Matrix<std::complex<double>, 6, 6>;

struct RigidModeSolution {
  Mat6 added_mass = Mat6::Zero();  ///< [kg, kg m, kg m^2]: the real part of `pressure_integral`
  /// -rho integral phi_j n_i dS (n out of the body), complex with the wave Green function: with
  /// WAMIT's e^{i omega t}, A - i B / omega (radiation.hpp).
  Mat6c pressure_integral = Mat6c::Zero();
  std::size_t panels = 0;          ///< the panels solved (the wetted surface, symmetry unfolded)
  Eigen::MatrixXcd potential;      ///< phi of each mode (column) at each panel's centroid, unit velocity
  /// With incident waves: the exciting force per unit wave amplitude [N/m, N m/m] of each heading,
  /// from the diffraction potentials (Froude-Krylov and scattering) and by Haskind's relation
  /// from the radiation potentials (a check: equal as the mesh is refined).
  std::vector<Vec6c> excitation, haskind;
};

/// The incident regular waves of the diffraction problem (with the wave Green function of
/// K = omega^2 / g, of the same depth): unit amplitude at the origin, travelling towards each heading (WAMIT's BETA).
struct IncidentWaves {
  double omega = 1.0;    ///< [rad/s]
  double gravity = 9.80665;
  std::vector<double> headings_rad;
  /// The water depth [m] (infinity: deep water): phi_0 carries cosh k(z + h) / cosh kh, k the
  /// propagating wavenumber of omega^2 / g = k tanh kh (dispersion.hpp).
  double depth = std::numeric_limits<double>::infinity();
};

/// The six modes' potentials and the added mass with the Green function g; with `waves`, also the
/// diffraction problems (the same factorisations, the incident waves split into the parity
/// classes of the mesh's symmetry) and their exciting force. Throws NumericalError if the
/// influence matrix is singular, InputError if the mesh has no wetted panel.
RigidModeSolution solve_rigid_modes(const PanelMesh& mesh, const GreenFunction& g, const RigidModeOptions& opt = {},
                                    const IncidentWaves* waves = nullptr);

/// The added mass at a Rankine limit (zero or infinite frequency) or in an unbounded fluid.
/// `depth`: finite only for the infinite-frequency limit (green_function.hpp).
Mat6 limit_added_mass(const PanelMesh& mesh, FreeSurface fs, const RigidModeOptions& opt = {},
                      double depth = std::numeric_limits<double>::infinity());

}  // namespace fowt::panel
