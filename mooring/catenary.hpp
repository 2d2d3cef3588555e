#pragma once
/// \file The elastic catenary of one mooring line in its vertical plane, with optional seabed
/// contact and Coulomb-like seabed friction (MAP++ / FAST's quasi-static line).
///
/// Frame of the line plane: origin at the anchor, x horizontal from the anchor towards the
/// fairlead, z up. The fairlead is at (l, h) with l >= 0 the horizontal span and h > 0 the height
/// of the fairlead above the anchor [m]. Unknowns: H, V [N], the horizontal and vertical
/// components of the tension at the fairlead (the force the line exerts on the fairlead is
/// -H along x and -V along z in this plane).
///
/// Equations (Irvine 1981; Jonkman 2007, NREL/TP-500-41958, Appendix; MAP++ theory manual,
/// Masciola et al. 2013), w the apparent weight per unstretched length, L the unstretched
/// length, EA the axial stiffness, Cb the seabed friction coefficient:
///
/// Fully suspended (V - wL >= 0, or no seabed contact allowed):
///   l = H/w [asinh(V/H) - asinh((V - wL)/H)] + H L / EA
///   h = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + ((V - wL)/H)^2)] + (V L - w L^2 / 2) / EA
/// Partly on the seabed (V < wL), grounded length L_B = L - V/w:
///   l = L_B + H/w asinh(V/H) + H L / EA
///       + Cb w / (2 EA) [ -L_B^2 + (L_B - H/(Cb w)) max(L_B - H/(Cb w), 0) ]
///   h = H/w [sqrt(1 + (V/H)^2) - 1] + V^2 / (2 EA w)
/// The friction term is zero for Cb = 0. Horizontal tension at the anchor
/// H_a = max(H - Cb w L_B, 0) (friction may consume the whole tension before the anchor).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/state_archive.hpp"

namespace fowt::mooring {

/// Properties of one line as the catenary sees them.
struct CatenaryProperties {
  double length_m = 0.0;              ///< unstretched length L [m], > 0
  double weight_per_length_Nm = 0.0;  ///< apparent weight in water w [N/m], > 0
  double ea_N = 0.0;                  ///< axial stiffness EA [N], > 0 (may be +inf: inextensible)
  double seabed_friction = 0.0;       ///< seabed friction coefficient Cb [-], >= 0
  bool seabed_contact = true;         ///< anchor on the seabed: the line may lie on it
  bool operator==(const CatenaryProperties&) const = default;
};

/// Solver settings.
struct CatenaryOptions {
  double tolerance = 1e-10;  ///< convergence: |residual of l and h| < tolerance * L [-]
  int max_iterations = 100;  ///< Newton iterations before NumericalError
  /// A fairlead farther than L (1 + max_strain) from its anchor is reported as "cannot reach"
  /// (InputError): the elastic model would need a tension above max_strain * EA [-].
  double max_strain = 0.1;
  bool operator==(const CatenaryOptions&) const = default;
};

/// Solution of one line.
struct CatenarySolution {
  double horizontal_N = 0.0;         ///< H at the fairlead [N]
  double vertical_N = 0.0;           ///< V at the fairlead [N]
  double anchor_horizontal_N = 0.0;  ///< H_a at the anchor [N]
  double anchor_vertical_N = 0.0;    ///< V_a at the anchor [N] (0 when part of the line is grounded)
  double fairlead_tension_N = 0.0;   ///< sqrt(H^2 + V^2) [N]
  double anchor_tension_N = 0.0;     ///< sqrt(H_a^2 + V_a^2) [N]
  double grounded_length_m = 0.0;    ///< unstretched length on the seabed L_B [m]
  double touchdown_distance_m = 0.0; ///< horizontal anchor-to-touchdown distance, stretched [m]
  bool converged = false;
  int iterations = 0;                ///< Newton iterations used
  /// d(H, V)/d(l, h) at the solution = inverse of the Jacobian d(l, h)/d(H, V):
  /// [[dH/dl, dH/dh], [dV/dl, dV/dh]] [N/m].
  Eigen::Matrix2d dHV_dlh = Eigen::Matrix2d::Zero();
  bool operator==(const CatenarySolution&) const = default;
};

/// Saves or restores a solution member by member (checkpoints: a quasi-static line's warm start).
void checkpoint(StateArchive& a, CatenarySolution& s);

/// One line's catenary: immutable properties, cheap allocation-free `solve`.
class Catenary {
 public:
  /// Validates the properties; throws InputError naming `name` (e.g. "mooring.lines[1]").
  Catenary(std::string name, const CatenaryProperties& props, const CatenaryOptions& options = {});

  /// The forward equations: the fairlead position (l, h) [m] of the line with fairlead tension
  /// components (H, V) [N], H > 0, V > 0.
  Eigen::Vector2d span(double H_N, double V_N) const;
  /// Jacobian d(l, h)/d(H, V) [m/N]: [[dl/dH, dl/dV], [dh/dH, dh/dV]].
  Eigen::Matrix2d span_jacobian(double H_N, double V_N) const;

  /// Starting point of Peyrot & Goulois (1979), as in MAP++ and FAST (improved for taut lines).
  Eigen::Vector2d initial_guess(double l_m, double h_m) const;

  /// Solves for (H, V) from the initial guess above. Throws InputError if the fairlead cannot be
  /// reached (see CatenaryOptions::max_strain) or the geometry is invalid (l < 0, h <= 0),
  /// NumericalError if Newton does not converge.
  CatenarySolution solve(double l_m, double h_m) const;
  /// As above, from the guess (H0, V0) [N] (e.g. the previous time step's solution); a guess
  /// that is not positive and finite falls back to `initial_guess`.
  CatenarySolution solve(double l_m, double h_m, double H0_N, double V0_N) const;

  /// Node positions (x from the anchor towards the fairlead, z above the anchor) [m] at n >= 2
  /// equally spaced unstretched arc lengths from the anchor (s = 0) to the fairlead (s = L).
  std::vector<Eigen::Vector2d> shape(const CatenarySolution& solution, int n) const;

  const std::string& name() const { return name_; }
  const CatenaryProperties& properties() const { return p_; }

 private:
  void evaluate(double H, double V, Eigen::Vector2d& lh, Eigen::Matrix2d* jac) const;
  [[noreturn]] void throw_unreachable(double l_m, double h_m) const;

  std::string name_;
  CatenaryProperties p_;
  CatenaryOptions opt_;
};

}  // namespace fowt::mooring
