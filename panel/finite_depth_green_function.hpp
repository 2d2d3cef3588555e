#pragma once
/// \file The free-surface Green function of water of finite depth h at a finite frequency, in
/// WAMIT's time convention Re{phi e^{i omega t}} (Wehausen & Laitone 1960, eq. 13.18; John 1950;
/// Newman 1985, "Algorithms for the free-surface Green function", J. Eng. Math. 19, 57-67):
///
///   G = 1/r + 1/r2 + PV int_0^inf f(k) J0(kR) dk - i pi Res_k0[f] J0(k0 R),
///   f(k) = 2 (k + nu) e^{-kh} cosh k(z+h) cosh k(zeta+h) / (k sinh kh - nu cosh kh),
///
/// nu = omega^2 / g, k0 tanh(k0 h) = nu (dispersion.hpp), r2 the distance to the image of xi in
/// the bottom z = -h. It satisfies dG/dz = nu G on z = 0, dG/dz = 0 on z = -h, and radiates
/// (H0^(2)(k0 R) far away); h -> infinity gives the infinite-depth function
/// (wave_green_function.hpp). Evaluated as follows (the formulas carry over, not code):
///  - R >= h / 2: John's (1950) eigenfunction series
///      G = -pi C0 [Y0(k0 R) + i J0(k0 R)] + sum_n C_n K0(k_n R),
///      C0 = 2 k0 cosh k0(z+h) cosh k0(zeta+h) / (k0 h + sinh k0h cosh k0h)  (= Res_k0[f]),
///      C_n = 4 (k_n^2 + nu^2) / ((k_n^2 + nu^2) h - nu) cos k_n(z+h) cos k_n(zeta+h),
///    summed while e^{-k_n R} > 1e-15;
///  - R < h / 2: the infinite-depth function of the same nu plus the difference
///      1/r2 - 1/r' + PV int_0^inf [f(k) - f_inf(k)] J0(kR) dk,  f_inf = (k + nu) e^{k(z+zeta)} / (k - nu),
///    whose integrand decays as e^{-k (2h - |z - zeta|)}: Gauss-Legendre (8 points a segment)
///    to k = 30 / (2h - |z - zeta|), the two poles k0 and nu subtracted over the whole range and
///    added back as their principal values in closed form (nu's vanishes into f_inf's, already
///    in the infinite-depth part), or left out when the integrand is below e^{-30} at them.
/// Over a panel as the infinite-depth kind: 1/r + 1/r' and the bottom image 1/r2 exact
/// (source_panel.hpp), the rest at the centroid or by 3 points a triangle near the panel's
/// free-surface image.
#include <complex>
#include <string>
#include <vector>

#include "panel/green_function.hpp"
#include "panel/wave_green_function.hpp"

namespace fowt::panel {

/// G - 1/r - 1/r' - 1/r2 at x of a point source at xi (both in -h <= z <= 0), and its gradient
/// with respect to x. nu > 0, depth > 0; k0 = propagating_wavenumber(nu, depth).
WavePoint finite_depth_wave_part(double nu, double depth, double k0, const Vec3& x, const Vec3& xi);

/// The whole G = 1/r + 1/r' + 1/r2 + finite_depth_wave_part (a point check of the function).
WavePoint finite_depth_green(double nu, double depth, const Vec3& x, const Vec3& xi);

/// The same by John's series only (any R > 0; slow to converge for R << h): the check of the
/// integral form where both hold.
WavePoint finite_depth_green_series(double nu, double depth, const Vec3& x, const Vec3& xi);

class FiniteDepthGreenFunction final : public GreenFunction {
 public:
  /// nu = omega^2 / g [1/m] > 0, depth [m] > 0 (finite; the body above z = -depth).
  FiniteDepthGreenFunction(double nu, double depth, double far_ratio = 5.0);
  Influence influence(const PanelGeometry& source, const Vec3& x, bool self) const override;
  bool real_valued() const override { return false; }
  std::string name() const override;
  double wavenumber() const { return k0_; }  ///< k0, the propagating wavenumber
  double free_surface_nu() const override { return nu_; }

 private:
  double nu_, h_, k0_, far_ratio_;
  std::vector<double> roots_;  ///< the evanescent wavenumbers John's series needs (R >= h / 2)
  RankineGreenFunction rankine_;
};

}  // namespace fowt::panel
