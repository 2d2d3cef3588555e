#pragma once
/// \file Characteristic extremes of a load from the maxima of several seeds (IEC 61400-1 ed. 3,
/// 7.6.2: the mean of the seeds' extremes, or a fitted distribution): the sample mean, and a Gumbel
/// (type I largest) distribution F(x) = exp(-exp(-(x - mu)/beta)) fitted by the method of moments:
///   beta = s sqrt(6) / pi,  mu = mean - gamma beta  (gamma = 0.5772156649, Euler's constant),
/// s the sample standard deviation (n - 1); its quantile x_p = mu - beta ln(-ln p).
/// (E.g. Coles, "An Introduction to Statistical Modeling of Extreme Values", Springer 2001, 3.1;
/// the moments: mean = mu + gamma beta, variance = pi^2 beta^2 / 6.)
#include <span>

namespace fowt::post {

struct GumbelFit {
  double mu = 0.0;    ///< location [unit]
  double beta = 0.0;  ///< scale [unit], >= 0
  /// The value not exceeded with probability p in (0, 1).
  double quantile(double p) const;
};

/// The method-of-moments Gumbel fit of `maxima`. Throws InputError with fewer than two values or a
/// non-finite one.
GumbelFit gumbel_moments(std::span<const double> maxima);

}  // namespace fowt::post
