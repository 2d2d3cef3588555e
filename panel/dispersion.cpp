#include "panel/dispersion.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"

namespace fowt::panel {
namespace {

void require(double nu, double depth) {
  if (!(nu > 0.0) || !std::isfinite(nu) || !(depth > 0.0) || !std::isfinite(depth))
    throw InputError("dispersion relation: nu = omega^2 / g = " + std::to_string(nu) + " 1/m, depth " + std::to_string(depth) +
                     " m; expected both finite and > 0");
}

/// The root of f on [lo, hi] (f(lo) < 0 < f(hi), f increasing): Newton from x, bisection whenever
/// a step leaves the bracket.
template <class F>
double safeguarded_newton(F f, double lo, double hi, double x) {
  for (int it = 0; it < 200; ++it) {
    double d = 0.0;
    const double v = f(x, d);
    if (v == 0.0) return x;
    if (v < 0.0) lo = x;
    else hi = x;
    double next = x - v / d;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * std::abs(x) || hi - lo <= 1e-15 * std::abs(x)) return next;
    x = next;
  }
  return x;
}

}  // namespace

double propagating_wavenumber(double nu, double depth) {
  require(nu, depth);
  const double y = nu * depth;
  // x tanh x = y; x in [sqrt(y), y + 1] (x tanh x <= x^2 and >= x - 1); a good start
  // x = y / sqrt(tanh y) (exact in both limits).
  const double lo = std::min(std::sqrt(y), y), hi = std::max(std::sqrt(y), y) + 1.0;
  const double x = safeguarded_newton(
      [y](double x, double& d) {
        const double t = std::tanh(x);
        d = t + x * (1.0 - t * t);
        return x * t - y;
      },
      0.5 * lo, hi, y / std::sqrt(std::tanh(y)));
  return x / depth;
}

double evanescent_wavenumber(double nu, double depth, int n) {
  require(nu, depth);
  if (n < 1) throw InputError("dispersion relation: evanescent root n = " + std::to_string(n) + "; expected n >= 1");
  const double y = nu * depth, np = n * kPi;
  // x = n pi - e, (n pi - e) tan e = y, e in (0, pi/2): increasing in e.
  const double e = safeguarded_newton(
      [y, np](double e, double& d) {
        const double t = std::tan(e);
        d = -t + (np - e) * (1.0 + t * t);
        return (np - e) * t - y;
      },
      0.0, 0.5 * kPi, std::min(std::atan(y / np), 0.5 * kPi * (1.0 - 1e-12)));
  return (np - e) / depth;
}

double group_velocity(double k, double depth, double gravity) {
  const double kh = k * depth;
  const double omega = std::sqrt(gravity * k * (std::isfinite(depth) ? std::tanh(kh) : 1.0));
  const double f = std::isfinite(depth) && kh < 350.0 ? 2.0 * kh / std::sinh(2.0 * kh) : 0.0;
  return omega / (2.0 * k) * (1.0 + f);
}

}  // namespace fowt::panel
