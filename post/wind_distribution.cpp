#include "post/wind_distribution.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace fowt::post {

double rayleigh_cdf(double v, double v_ave) {
  if (!(v_ave > 0.0) || !std::isfinite(v_ave)) throw InputError("Rayleigh wind distribution: V_ave must be > 0");
  if (!(v > 0.0)) return 0.0;
  const double x = v / (2.0 * v_ave);
  return -std::expm1(-3.14159265358979323846 * x * x);
}

double rayleigh_bin_probability(double v1, double v2, double v_ave) {
  if (!(v1 <= v2)) throw InputError("Rayleigh wind distribution: a bin's lower edge is above its upper edge");
  return rayleigh_cdf(v2, v_ave) - rayleigh_cdf(v1, v_ave);
}

std::vector<double> bin_edges(const std::vector<double>& speeds, double first, double last) {
  std::vector<double> e{first};
  for (std::size_t i = 1; i < speeds.size(); ++i) e.push_back(0.5 * (speeds[i - 1] + speeds[i]));
  e.push_back(last);
  return e;
}

}  // namespace fowt::post
