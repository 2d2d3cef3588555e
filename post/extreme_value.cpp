#include "post/extreme_value.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace fowt::post {

namespace {
constexpr double kEulerGamma = 0.57721566490153286;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double GumbelFit::quantile(double p) const {
  if (!(p > 0.0 && p < 1.0)) throw InputError("Gumbel quantile: p must be in (0, 1), got " + std::to_string(p));
  return mu - beta * std::log(-std::log(p));
}

GumbelFit gumbel_moments(std::span<const double> maxima) {
  const std::size_t n = maxima.size();
  if (n < 2) throw InputError("Gumbel fit: needs at least two maxima, got " + std::to_string(n));
  double mean = 0.0;
  for (double x : maxima) {
    if (!std::isfinite(x)) throw InputError("Gumbel fit: a maximum is not finite");
    mean += x;
  }
  mean /= static_cast<double>(n);
  double ss = 0.0;
  for (double x : maxima) ss += (x - mean) * (x - mean);
  const double s = std::sqrt(ss / static_cast<double>(n - 1));
  GumbelFit g;
  g.beta = s * std::sqrt(6.0) / kPi;
  g.mu = mean - kEulerGamma * g.beta;
  return g;
}

}  // namespace fowt::post
