#include "panel/wave_green_function.hpp"

#include <array>
#include <cmath>

#include <math.h>  // POSIX j0, j1, y0, y1 (glibc)

#include "core/error.hpp"
#include "panel/panel_quadrature.hpp"
#include "panel/struve.hpp"

namespace fowt::panel {
namespace {

constexpr double kFarField = 20.0;

// Gauss-Legendre, 8 points on [-1, 1] (Abramowitz & Stegun 1964, Table 25.4).
constexpr std::array<double, 4> kGlX{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGlW{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

/// The integrals I = int_0^Y e^{t-Y} / sqrt(X^2 + t^2) dt and J = int_0^U e^{X sinh u - Y} sech^2 u du
/// (t = X sinh u, U = asinh(Y / X)), for which dI/dX = -J / X.
void near_integrals(double X, double Y, double& I, double& J) {
  I = J = 0.0;
  const double U = std::asinh(Y / X);
  double hi = U;
  while (hi > 0.0) {
    const double du = std::min(1.0, 1.5 / (X * std::cosh(hi)));
    const double lo = std::max(0.0, hi - du);
    const double c = 0.5 * (hi + lo), h = 0.5 * (hi - lo);
    for (int k = 0; k < 4; ++k)
      for (double s : {-1.0, 1.0}) {
        const double u = c + s * h * kGlX[k];
        const double e = std::exp(X * std::sinh(u) - Y) * kGlW[k] * h;
        const double ch = std::cosh(u);
        I += e;
        J += e / (ch * ch);
      }
    hi = lo;
  }
}

WaveTerm far_field(double X, double Y) {
  const double rho = std::hypot(X, Y), c = Y / rho;
  // sum_m m! P_m(c) / rho^(m+1) and its X derivative, -X sum_m m! P'_{m+1}(c) / rho^(m+3)
  // (d/dX [P_m(c) / rho^(m+1)] = -X (c P_m' + (m+1) P_m) / rho^(m+3), c P_m' + (m+1) P_m = P'_{m+1}).
  double pm = 1.0, pm1 = c;    // P_m, P_{m+1}
  double dpm = 0.0, dpm1 = 1.0;  // P'_m, P'_{m+1}
  double bound = 1.0 / rho;     // m! / rho^(m+1), which bounds term m (|P_m| <= 1)
  double s = 0.0, sx = 0.0;
  for (int m = 0; m < 200; ++m) {
    s += bound * pm;
    sx += bound * dpm1 / (rho * rho);
    const double next = bound * (m + 1) / rho;
    if (next >= bound || next < 1e-17 * std::abs(s)) break;  // the asymptotic terms start growing, or are negligible
    bound = next;
    const double pm2 = ((2 * m + 3) * c * pm1 - (m + 1) * pm) / (m + 2);
    const double dpm2 = dpm + (2 * m + 3) * pm1;  // P'_{m+2} = P'_m + (2m + 3) P_{m+1}
    pm = pm1, pm1 = pm2, dpm = dpm1, dpm1 = dpm2;
  }
  // The wave-like term -pi e^{-Y} Y0(X) (Y > 19 where X < 1: below 1e-8 of F, left out there,
  // where Y0's logarithm does not belong to F, finite on the axis).
  const double ey = std::exp(-Y);
  const double y0 = X >= 1.0 ? ::y0(X) : 0.0, y1 = X >= 1.0 ? ::y1(X) : 0.0;
  WaveTerm w;
  w.f = -kPi * ey * y0 - s;
  w.fx = kPi * ey * y1 + X * sx;  // d/dX [-pi e^{-Y} Y0(X)] = pi e^{-Y} Y1(X)
  w.fy = -1.0 / rho - w.f;
  return w;
}

}  // namespace

WaveTerm wave_term(double X, double Y) {
  if (!(X >= 0.0 && Y >= 0.0) || (X == 0.0 && Y == 0.0))
    throw NumericalError("wave Green function: F(X, Y) at X = " + std::to_string(X) + ", Y = " + std::to_string(Y) +
                         " (expected X, Y >= 0, not both 0)");
  const double rho = std::hypot(X, Y);
  if (rho >= kFarField) return far_field(X, Y);
  WaveTerm w;
  const double ey = std::exp(-Y);
  if (Y > 0.0 && X < 1e-9 * std::max(1.0, Y)) {
    // On the axis: F(0, Y) = PV int e^{-tY} / (t - 1) dt = -e^{-Y} Ei(Y); dF/dX = 0 by symmetry.
    w.f = -ey * std::expint(Y);
    w.fx = 0.0;
  } else {
    double I = 0.0, J = 0.0;
    if (Y > 0.0) near_integrals(X, Y, I, J);
    const double h0 = struve_h0(X), h1 = struve_h1(X), y0 = ::y0(X), y1 = ::y1(X);
    w.f = -0.5 * kPi * ey * (h0 + y0) - I;
    // d/dX: H0' = 2/pi - H1, Y0' = -Y1, dI/dX = -J / X.
    w.fx = -ey + 0.5 * kPi * ey * (h1 + y1) + J / X;
  }
  w.fy = -1.0 / rho - w.f;
  return w;
}

WavePoint wave_part(double K, const Vec3& x, const Vec3& xi) {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double R = std::hypot(dx, dy);
  const double X = K * R, Y = std::max(0.0, -K * (x.z() + xi.z()));
  const WaveTerm w = wave_term(X, Y);
  const double ey = std::exp(-Y), j0 = ::j0(X), j1 = ::j1(X);
  using C = std::complex<double>;
  WavePoint p;
  p.g = 2.0 * K * C(w.f, -kPi * ey * j0);
  const C dX = 2.0 * K * C(w.fx, kPi * ey * j1), dY = 2.0 * K * C(w.fy, kPi * ey * j0);
  const double ux = R > 0.0 ? dx / R : 0.0, uy = R > 0.0 ? dy / R : 0.0;
  p.grad = Eigen::Vector3cd(dX * K * ux, dX * K * uy, -K * dY);
  return p;
}

WaveGreenFunction::WaveGreenFunction(double wavenumber, double far_ratio)
    : k_(wavenumber), far_ratio_(far_ratio), rankine_(FreeSurface::zero_frequency, far_ratio) {
  if (!(wavenumber > 0.0) || !std::isfinite(wavenumber))
    throw InputError("wave Green function: wavenumber K = " + std::to_string(wavenumber) + "; expected a finite K > 0");
}

std::string WaveGreenFunction::name() const { return "wave Green function, infinite depth, K = " + std::to_string(k_) + " 1/m"; }

Influence WaveGreenFunction::influence(const PanelGeometry& g, const Vec3& x, bool self) const {
  double phi;
  Vec3 grad;
  rankine_.real_influence(g, x, self, phi, grad);
  Influence f{phi, grad.cast<std::complex<double>>()};
  const Vec3 image(g.centroid.x(), g.centroid.y(), -g.centroid.z());
  if ((x - image).norm() > far_ratio_ * g.diameter) {
    const WavePoint w = wave_part(k_, x, g.centroid);
    f.phi += w.g * g.area;
    f.grad += w.grad * g.area;
    return f;
  }
  // 3 points on each triangle of the panel's fan (panel_quadrature.hpp), finer on the free surface.
  for (const auto& [q, wq] : panel_points(g, wave_subdivisions(g, x))) {
    const WavePoint w = wave_part(k_, x, q);
    f.phi += w.g * wq;
    f.grad += w.grad * wq;
  }
  return f;
}

}  // namespace fowt::panel
