#include "panel/finite_depth_green_function.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <math.h>  // POSIX j0, j1, y0, y1 (glibc)

#include "core/error.hpp"
#include "panel/panel_quadrature.hpp"
#include "panel/dispersion.hpp"
#include "panel/source_panel.hpp"

namespace fowt::panel {
namespace {

using C = std::complex<double>;

// Gauss-Legendre, 8 points on [-1, 1] (Abramowitz & Stegun 1964, Table 25.4).
constexpr std::array<double, 4> kGlX{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGlW{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

/// The integrand's pieces at k: f - f_inf = (k + nu) / Den * B and d/dz of it = (k + nu) k / Den * Bz,
/// Den = k (1 - E) - nu (1 + E), E = e^{-2kh} (the denominator over e^{kh} / 2), u = z + zeta,
/// v = z - zeta; the e^{ku} terms of f and f_inf combined (their difference, E (k + nu) / (k - nu)
/// times e^{ku}, computed without cancellation). `ek_nu`: E / (k - nu), given at the pole k0 by its
/// limit there.
struct Bracket {
  double b, bz;
};
Bracket bracket(double k, double nu, double h, double u, double v, double e_over) {
  const double a = std::exp(k * u) * (k + nu) * e_over;
  const double p = std::exp(-k * (u + 4.0 * h)), q = std::exp(k * (v - 2.0 * h)), s = std::exp(-k * (v + 2.0 * h));
  return {a + p + q + s, a - p + q - s};
}

struct Sum {
  double g = 0.0, gr = 0.0, gz = 0.0;  // the value and its R, z derivatives
};

/// PV int_0^inf (f - f_inf) J0(kR) dk and its R and z derivatives (see the header).
Sum difference_integral(double nu, double h, double k0, double R, double u, double v) {
  const double s = 2.0 * h - std::abs(v);  // the decay rate of the integrand
  const bool poles = nu * s <= 30.0;
  const double L = poles ? std::max(30.0 / s, 2.0 * k0) : 30.0 / s;
  const double w0 = std::min(2.0 / s, R > 0.0 ? 2.0 / R : 2.0 / s);
  // The residues of the integrands at k0 (f's: f_inf has none there) and at nu (-f_inf's).
  double rh = 0.0, rhz = 0.0, rn = 0.0, rnz = 0.0;
  if (poles) {
    const double E0 = std::exp(-2.0 * k0 * h);
    const double dden = (1.0 - E0) + 2.0 * h * E0 * (k0 + nu);
    const Bracket b = bracket(k0, nu, h, u, v, (1.0 + E0) / (2.0 * k0));
    rh = (k0 + nu) / dden * b.b;
    rhz = (k0 + nu) * k0 / dden * b.bz;
    rn = -2.0 * nu * std::exp(nu * u);
    rnz = nu * rn;
  }
  const double j0h = ::j0(k0 * R), j1h = ::j1(k0 * R), j0n = ::j0(nu * R), j1n = ::j1(nu * R);
  // Breakpoints: a uniform grid of width <= w0, the poles among them (merged when closer than
  // w0 / 200: the nodes then stay 0.007 w0 from both).
  std::vector<double> bp;
  const int nseg = std::max(1, static_cast<int>(std::ceil(L / w0)));
  const double w = L / nseg;
  std::vector<double> pk;
  if (poles) {
    if (std::abs(k0 - nu) < 0.005 * w) pk.push_back(0.5 * (k0 + nu));
    else pk.push_back(nu), pk.push_back(k0);
  }
  for (int i = 0; i <= nseg; ++i) {
    const double k = i * w;
    bool near = false;
    for (double p : pk) near = near || (std::abs(k - p) < 0.5 * w);
    if (!near || i == 0 || i == nseg) bp.push_back(k);
  }
  for (double p : pk) bp.push_back(p);
  std::sort(bp.begin(), bp.end());
  Sum out;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const double c = 0.5 * (bp[i + 1] + bp[i]), hw = 0.5 * (bp[i + 1] - bp[i]);
    if (!(hw > 0.0)) continue;
    for (int m = 0; m < 4; ++m)
      for (double sg : {-1.0, 1.0}) {
        const double k = c + sg * hw * kGlX[m], wt = kGlW[m] * hw;
        const double E = std::exp(-2.0 * k * h);
        const double den = k * (1.0 - E) - nu * (1.0 + E);
        const Bracket b = bracket(k, nu, h, u, v, E / (k - nu));
        const double f = (k + nu) / den * b.b, fz = (k + nu) * k / den * b.bz;
        const double J0 = ::j0(k * R), J1 = ::j1(k * R);
        double g = f * J0, gr = -f * k * J1, gz = fz * J0;
        if (poles) {
          const double dh = 1.0 / (k - k0), dn = 1.0 / (k - nu);
          g -= rh * j0h * dh + rn * j0n * dn;
          gr -= -rh * k0 * j1h * dh - rn * nu * j1n * dn;
          gz -= rhz * j0h * dh + rnz * j0n * dn;
        }
        out.g += wt * g, out.gr += wt * gr, out.gz += wt * gz;
      }
  }
  if (poles) {
    const double lh = std::log((L - k0) / k0), ln = std::log((L - nu) / nu);
    out.g += rh * j0h * lh + rn * j0n * ln;
    out.gr += -rh * k0 * j1h * lh - rn * nu * j1n * ln;
    out.gz += rhz * j0h * lh + rnz * j0n * ln;
  }
  return out;
}

/// cosh a cosh b / (sinh c cosh c) for 0 <= a, b <= c, without overflow.
double cosh_ratio(double a, double b, double c) {
  const double ec = std::exp(-2.0 * c);
  return std::exp(a + b - 2.0 * c) * (1.0 + std::exp(-2.0 * a)) * (1.0 + std::exp(-2.0 * b)) / ((1.0 - ec) * (1.0 + ec));
}

void check_points(double depth, const Vec3& x, const Vec3& xi) {
  const double tol = 1e-9 * depth;
  if (x.z() > tol || xi.z() > tol || x.z() < -depth - tol || xi.z() < -depth - tol)
    throw NumericalError("finite-depth Green function: a point outside the water (z = " + std::to_string(x.z()) + ", " +
                         std::to_string(xi.z()) + " m; expected -" + std::to_string(depth) + " <= z <= 0)");
}

/// 1/r, 1/r', 1/r2 and their gradients with respect to x.
void rankine_terms(double depth, const Vec3& x, const Vec3& xi, double& g, Vec3& grad) {
  g = 0.0;
  grad.setZero();
  for (const Vec3& s : {xi, Vec3(xi.x(), xi.y(), -xi.z()), Vec3(xi.x(), xi.y(), -2.0 * depth - xi.z())}) {
    const Vec3 d = x - s;
    const double r = d.norm();
    g += 1.0 / r;
    grad -= d / (r * r * r);
  }
}

WavePoint from_radial(C g, C gr, C gz, const Vec3& x, const Vec3& xi) {
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y(), R = std::hypot(dx, dy);
  const double ux = R > 0.0 ? dx / R : 0.0, uy = R > 0.0 ? dy / R : 0.0;
  return {g, Eigen::Vector3cd(gr * ux, gr * uy, gz)};
}

/// John's series with k0 and the evanescent roots given (those beyond `roots` computed here).
WavePoint john_series(double nu, double h, double k0, const std::vector<double>& roots, const Vec3& x, const Vec3& xi) {
  const double R = std::hypot(x.x() - xi.x(), x.y() - xi.y());
  if (!(R > 0.0)) throw NumericalError("finite-depth Green function: John's series at R = 0");
  const double a = k0 * (x.z() + h), b = k0 * (xi.z() + h), c = k0 * h;
  const double c0 = 2.0 * k0 * cosh_ratio(a, b, c) / (c / (std::sinh(c) * std::cosh(c)) + 1.0);
  const double c0z = c0 * k0 * std::tanh(a);
  const double X = k0 * R, y0v = ::y0(X), j0v = ::j0(X), y1v = ::y1(X), j1v = ::j1(X);
  C g = -kPi * c0 * C(y0v, j0v);
  C gr = kPi * c0 * k0 * C(y1v, j1v);
  C gz = -kPi * c0z * C(y0v, j0v);
  for (int n = 1; n < 100000; ++n) {
    const double kn = static_cast<std::size_t>(n) <= roots.size() ? roots[n - 1] : evanescent_wavenumber(nu, h, n);
    if (kn * R > 36.0) break;
    const double q = kn * kn + nu * nu, cn = 4.0 * q / (q * h - nu);
    const double ca = std::cos(kn * (x.z() + h)), cb = std::cos(kn * (xi.z() + h)), sa = std::sin(kn * (x.z() + h));
    const double K0 = std::cyl_bessel_k(0.0, kn * R), K1 = std::cyl_bessel_k(1.0, kn * R);
    g += cn * ca * cb * K0;
    gr += -cn * ca * cb * kn * K1;
    gz += -cn * kn * sa * cb * K0;
  }
  return from_radial(g, gr, gz, x, xi);
}

/// The evanescent roots John's series needs at R >= h / 2 (k_n h / 2 up to 36).
std::vector<double> series_roots(double nu, double h) {
  std::vector<double> r;
  for (int n = 1;; ++n) {
    r.push_back(evanescent_wavenumber(nu, h, n));
    if (r.back() * 0.5 * h > 36.0) return r;
  }
}

WavePoint wave_part_with(double nu, double h, double k0, const std::vector<double>& roots, const Vec3& x, const Vec3& xi) {
  const double R = std::hypot(x.x() - xi.x(), x.y() - xi.y());
  if (R >= 0.5 * h) {
    WavePoint p = john_series(nu, h, k0, roots, x, xi);
    double g;
    Vec3 grad;
    rankine_terms(h, x, xi, g, grad);
    p.g -= g;
    p.grad -= grad.cast<C>();
    return p;
  }
  const double u = x.z() + xi.z(), v = x.z() - xi.z();
  WavePoint p = wave_part(nu, x, xi);  // the infinite-depth wave part of the same nu
  const Sum d = difference_integral(nu, h, k0, R, u, v);
  // The imaginary part is -pi Res_k0[f] J0(k0 R) alone (the infinite-depth one's, of nu, replaced).
  const double E0 = std::exp(-2.0 * k0 * h);
  const double dden = (1.0 - E0) + 2.0 * h * E0 * (k0 + nu);
  const Bracket b = bracket(k0, nu, h, u, v, (1.0 + E0) / (2.0 * k0));
  const double rh = (k0 + nu) / dden * b.b, rhz = (k0 + nu) * k0 / dden * b.bz;
  const WavePoint dw = from_radial(C(d.g, 0.0), C(d.gr, 0.0), C(d.gz, 0.0), x, xi);
  const WavePoint im = from_radial(C(0.0, -kPi * rh * ::j0(k0 * R)), C(0.0, kPi * rh * k0 * ::j1(k0 * R)),
                                   C(0.0, -kPi * rhz * ::j0(k0 * R)), x, xi);
  p.g = p.g.real() + dw.g + im.g;
  p.grad = p.grad.real().cast<C>() + dw.grad + im.grad;
  return p;
}

}  // namespace

WavePoint finite_depth_green_series(double nu, double h, const Vec3& x, const Vec3& xi) {
  check_points(h, x, xi);
  return john_series(nu, h, propagating_wavenumber(nu, h), {}, x, xi);
}

WavePoint finite_depth_wave_part(double nu, double h, double k0, const Vec3& x, const Vec3& xi) {
  return wave_part_with(nu, h, k0, {}, x, xi);
}

WavePoint finite_depth_green(double nu, double h, const Vec3& x, const Vec3& xi) {
  check_points(h, x, xi);
  WavePoint p = finite_depth_wave_part(nu, h, propagating_wavenumber(nu, h), x, xi);
  double g;
  Vec3 grad;
  rankine_terms(h, x, xi, g, grad);
  p.g += g;
  p.grad += grad.cast<C>();
  return p;
}

FiniteDepthGreenFunction::FiniteDepthGreenFunction(double nu, double depth, double far_ratio)
    : nu_(nu), h_(depth), k0_(0.0), far_ratio_(far_ratio), rankine_(FreeSurface::zero_frequency, far_ratio) {
  if (!(nu > 0.0) || !std::isfinite(nu))
    throw InputError("finite-depth Green function: nu = omega^2 / g = " + std::to_string(nu) + "; expected a finite nu > 0");
  if (!(depth > 0.0) || !std::isfinite(depth))
    throw InputError("finite-depth Green function: depth " + std::to_string(depth) + " m; expected a finite depth > 0");
  k0_ = propagating_wavenumber(nu, depth);
  roots_ = series_roots(nu, depth);
}

std::string FiniteDepthGreenFunction::name() const {
  return "wave Green function, depth " + std::to_string(h_) + " m, nu = " + std::to_string(nu_) + " 1/m";
}

Influence FiniteDepthGreenFunction::influence(const PanelGeometry& g, const Vec3& x, bool self) const {
  double phi;
  Vec3 grad;
  rankine_.real_influence(g, x, self, phi, grad);  // 1/r + 1/r'
  // The bottom image 1/r2: the panel seen from x's image in z = -h.
  const Vec3 xb(x.x(), x.y(), -2.0 * h_ - x.z());
  const SourceIntegral b = source_integral(g, xb, false, far_ratio_);
  phi += b.phi;
  grad += Vec3(b.grad.x(), b.grad.y(), -b.grad.z());
  Influence f{phi, grad.cast<C>()};
  const Vec3 image(g.centroid.x(), g.centroid.y(), -g.centroid.z());
  if ((x - image).norm() > far_ratio_ * g.diameter) {
    const WavePoint w = wave_part_with(nu_, h_, k0_, roots_, x, g.centroid);
    f.phi += w.g * g.area;
    f.grad += w.grad * g.area;
    return f;
  }
  // 3 points on each triangle of the panel's fan (panel_quadrature.hpp), finer on the free surface.
  for (const auto& [q, wq] : panel_points(g, wave_subdivisions(g, x))) {
    const WavePoint w = wave_part_with(nu_, h_, k0_, roots_, x, q);
    f.phi += w.g * wq;
    f.grad += w.grad * wq;
  }
  return f;
}

}  // namespace fowt::panel
