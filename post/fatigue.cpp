#include "post/fatigue.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace fowt::post {
namespace {

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(std::string("fatigue: ") + what + " must be a finite number > 0, got " + std::to_string(v));
}

/// sum_j w_j (T_life/T_j) moment_j: the lifetime's sum_i n_i S_i^m.
double lifetime_moment(std::span<const LifetimeShare> shares, double life_s) {
  require_positive(life_s, "the design life");
  if (shares.empty()) throw InputError("fatigue: no record to sum over the lifetime");
  double sum = 0.0;
  for (const LifetimeShare& s : shares) {
    require_positive(s.duration_s, "a record's duration");
    if (!(s.weight >= 0.0) || !std::isfinite(s.weight)) throw InputError("fatigue: a record's weight must be >= 0, got " + std::to_string(s.weight));
    sum += s.weight * (life_s / s.duration_s) * s.moment;
  }
  return sum;
}

}  // namespace

double range_moment(std::span<const Cycle> cycles, double m) {
  require_positive(m, "the Wöhler exponent m");
  double sum = 0.0;
  for (const Cycle& c : cycles) sum += c.count * std::pow(c.range, m);
  return sum;
}

double damage_equivalent_load(std::span<const Cycle> cycles, double m, double n_eq) {
  require_positive(n_eq, "the number of equivalent cycles");
  return std::pow(range_moment(cycles, m) / n_eq, 1.0 / m);
}

double miner_damage(std::span<const Cycle> cycles, const SnCurve& sn) {
  require_positive(sn.s_ref, "the S-N curve's reference range");
  require_positive(sn.n_ref, "the S-N curve's cycles at the reference range");
  // sum n_i / (n_ref (s_ref/S_i)^m) = sum n_i S_i^m / (n_ref s_ref^m)
  return range_moment(cycles, sn.m) / (sn.n_ref * std::pow(sn.s_ref, sn.m));
}

double lifetime_del(std::span<const LifetimeShare> shares, double m, double life_s, double n_eq_life) {
  require_positive(m, "the Wöhler exponent m");
  require_positive(n_eq_life, "the lifetime's number of equivalent cycles");
  return std::pow(lifetime_moment(shares, life_s) / n_eq_life, 1.0 / m);
}

double lifetime_damage(std::span<const LifetimeShare> shares, const SnCurve& sn, double life_s) {
  require_positive(sn.m, "the Wöhler exponent m");
  require_positive(sn.s_ref, "the S-N curve's reference range");
  require_positive(sn.n_ref, "the S-N curve's cycles at the reference range");
  return lifetime_moment(shares, life_s) / (sn.n_ref * std::pow(sn.s_ref, sn.m));
}

}  // namespace fowt::post
