#pragma once
/// \file The Green function of the boundary-integral solve, as the panels see it: the potential
/// (and gradient) at a point of a unit source density spread over one panel, the integral of
/// G(x, xi) over the panel. G = 1/r plus whatever makes the potential satisfy the free-surface
/// (and bottom) condition. The Rankine kinds below are the frequency limits; the wave Green
/// function of finite frequencies (complex: radiating waves) is the next slice of issue #29 and
/// implements the same interface (real_valued() false), its 1/r and image parts from here.
#include <complex>
#include <limits>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "panel/panel_mesh.hpp"

namespace fowt::panel {

struct Influence {
  std::complex<double> phi;  ///< the integral of G over the panel at x [m]
  Eigen::Vector3cd grad;     ///< its gradient with respect to x
};

class GreenFunction {
 public:
  virtual ~GreenFunction() = default;
  /// At x of a unit source density on `source`; `self`: x is its own centroid, on the fluid side.
  virtual Influence influence(const PanelGeometry& source, const Vec3& x, bool self) const = 0;
  /// Whether every influence is real (the solve then runs in real arithmetic).
  virtual bool real_valued() const = 0;
  virtual std::string name() const = 0;
  /// nu = omega^2 / g of the free-surface condition dG/dz = nu G (0 for the Rankine kinds).
  virtual double free_surface_nu() const { return 0.0; }
};

/// The free-surface condition of the Rankine limits: none (an unbounded fluid), the zero-frequency
/// limit (dphi/dz = 0 on z = 0, a rigid wall: the image source with the same sign) and the
/// infinite-frequency limit (phi = 0 on z = 0: the image with the opposite sign).
enum class FreeSurface { unbounded, zero_frequency, infinite_frequency };
const char* to_string(FreeSurface f);

/// G = 1/r + s / r', r' the distance to the image point below z = 0 (reflected in the waterplane),
/// s = +1 (zero frequency), -1 (infinite frequency), 0 (unbounded fluid): exact panel integrals
/// near a panel, a point source far from it (source_panel.hpp).
///
/// With a finite `depth` h (the bottom z = -h, dG/dz = 0 there), the infinite-frequency kind is the
/// image series sum_m (-1)^m [1 / |x - xi_m| - 1 / |x - xi'_m|], xi_m = (xi, eta, zeta + 2 m h),
/// xi'_m = (xi, eta, -zeta + 2 m h), m = -30..30 (the pairs decay as 1/m^3 and alternate: the
/// remainder below 1e-6 of the first term for a body within h of the surface). The zero-frequency
/// kind has no finite-depth form here (its image series of one sign diverges): InputError.
class RankineGreenFunction final : public GreenFunction {
 public:
  explicit RankineGreenFunction(FreeSurface fs, double far_ratio = 5.0, double depth = std::numeric_limits<double>::infinity());
  Influence influence(const PanelGeometry& source, const Vec3& x, bool self) const override;
  bool real_valued() const override { return true; }
  std::string name() const override;
  /// The real influence (what influence() returns as complex).
  void real_influence(const PanelGeometry& source, const Vec3& x, bool self, double& phi, Vec3& grad) const;

 private:
  FreeSurface fs_;
  double far_ratio_;
  double depth_;
};

}  // namespace fowt::panel
