#pragma once
/// \file The free-surface (wave) Green function of infinite depth at a finite frequency, in WAMIT's
/// time convention Re{phi e^{i omega t}} (Newman 1985, "Algorithms for the free-surface Green
/// function", J. Eng. Math. 19, 57-67; Wehausen & Laitone 1960, eq. 13.17'):
///
///   G(x, xi) = 1/r + 1/r' + 2K [F(X, Y) - i pi e^{-Y} J0(X)],   K = omega^2 / g,
///   F(X, Y) = PV int_0^inf e^{-tY} J0(tX) / (t - 1) dt,   X = K R, Y = -K (z + zeta) >= 0,
///
/// R the horizontal distance, r' the distance to the image of xi in z = 0. The imaginary part
/// makes outgoing waves (H0^(2)(KR) far away). F is computed as follows (facts derived here, not
/// code from elsewhere):
///  - rho = sqrt(X^2 + Y^2) < 20: dF/dY + F = -1/rho (from the integral), so
///      F = -(pi/2) e^{-Y} [H0(X) + Y0(X)] - int_0^Y e^{t - Y} (X^2 + t^2)^{-1/2} dt
///    (the Y = 0 value, PV int J0(tX)/(t-1) dt = -(pi/2)[H0 + Y0], as Newman 1985 eq. 5), the
///    integral by Gauss-Legendre in t = X sinh u over sub-intervals on which the integrand changes
///    by less than e^1.5; on the axis (X = 0) F = -e^{-Y} Ei(Y);
///  - rho >= 20: the far-field expansion F ~ -pi e^{-Y} Y0(X) - sum_m m! P_m(Y/rho) / rho^(m+1)
///    (summed while its terms decrease: error below 1e-9 relative at rho = 20).
/// dF/dY = -1/rho - F exactly; dF/dX from the same pieces' derivatives.
///
/// K -> 0 gives the zero-frequency kind (1/r + 1/r'), K -> infinity the infinite-frequency kind
/// (1/r - 1/r'): the wave part tends to 0 and to -2/r'.
///
/// Over a panel: 1/r + 1/r' exactly (source_panel.hpp); the wave part at the centroid times the
/// area when the panel's image is beyond `far_ratio` of its diameters, else by a 3-point rule on
/// each triangle of the panel (exact for quadratics). Finite depth is a later slice of issue #29.
#include <complex>
#include <string>

#include "panel/green_function.hpp"

namespace fowt::panel {

/// F(X, Y) and its derivatives dF/dX, dF/dY (the real, principal-value part of the wave term).
struct WaveTerm {
  double f = 0.0, fx = 0.0, fy = 0.0;
};
/// X >= 0, Y >= 0, not both 0 (there F is logarithmically infinite: NumericalError).
WaveTerm wave_term(double X, double Y);

/// G's wave part 2K [F - i pi e^{-Y} J0(X)] at x of a point source at xi, and its gradient with
/// respect to x (both below or on z = 0).
struct WavePoint {
  std::complex<double> g;
  Eigen::Vector3cd grad;
};
WavePoint wave_part(double K, const Vec3& x, const Vec3& xi);

class WaveGreenFunction final : public GreenFunction {
 public:
  /// K = omega^2 / g [1/m], > 0.
  explicit WaveGreenFunction(double wavenumber, double far_ratio = 5.0);
  Influence influence(const PanelGeometry& source, const Vec3& x, bool self) const override;
  bool real_valued() const override { return false; }
  std::string name() const override;
  double wavenumber() const { return k_; }
  double free_surface_nu() const override { return k_; }

 private:
  double k_;
  double far_ratio_;
  RankineGreenFunction rankine_;
};

}  // namespace fowt::panel
