// The Gumbel fit of a load-case table's seed maxima by the method of moments, against the closed form
// (beta = s sqrt(6)/pi, mu = mean - 0.5772 beta; Coles 2001, 3.1) evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "post/extreme_value.hpp"

using namespace fowt::post;

TEST(ExtremeValue, GumbelMomentsOfAKnownSample) {
  // 1, 2, 3, 4, 5: mean 3, s = sqrt(10/4) = 1.58113883; beta = 1.58113883 x 2.44948974 / 3.14159265
  // = 1.23280889; mu = 3 - 0.57721566 x 1.23280889 = 2.28840340.
  const std::vector<double> x{1, 2, 3, 4, 5};
  const GumbelFit g = gumbel_moments(x);
  EXPECT_NEAR(g.beta, 1.23280889, 1e-8);
  EXPECT_NEAR(g.mu, 2.28840340, 1e-8);
  // Its 0.9 quantile mu - beta ln(-ln 0.9) = 2.28840340 + 1.23280889 x 2.25036733 = 5.06267624.
  EXPECT_NEAR(g.quantile(0.9), 5.06267624, 1e-8);
  // The median of a Gumbel is mu - beta ln(ln 2) = mu + 0.36651292 beta.
  EXPECT_NEAR(g.quantile(0.5), g.mu + 0.36651292 * g.beta, 1e-8);
}

TEST(ExtremeValue, MomentsOfTheFitAreThoseOfTheSample) {
  // A Gumbel's mean is mu + gamma beta and its variance pi^2 beta^2 / 6: the fit gives them back.
  const std::vector<double> x{12.5, 14.1, 13.2, 15.8, 12.9, 13.7};
  double mean = 0.0, ss = 0.0;
  for (double v : x) mean += v / 6.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  const GumbelFit g = gumbel_moments(x);
  EXPECT_NEAR(g.mu + 0.5772156649015329 * g.beta, mean, 1e-12);  // Euler's gamma to 16 digits
  EXPECT_NEAR(M_PI * M_PI * g.beta * g.beta / 6.0, ss / 5.0, 1e-12);
}

TEST(ExtremeValue, RefusesTooFewOrNonFiniteMaxima) {
  EXPECT_THROW(gumbel_moments(std::vector<double>{1.0}), fowt::InputError);
  EXPECT_THROW(gumbel_moments(std::vector<double>{1.0, NAN}), fowt::InputError);
  EXPECT_THROW(GumbelFit{}.quantile(1.0), fowt::InputError);
}
