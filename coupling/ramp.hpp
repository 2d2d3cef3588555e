#pragma once
/// \file Start-up ramp on the environmental excitation (waves, current), in [0, 1].

namespace fowt::coupling {

enum class RampKind { none, exponential, half_cosine };

/// exponential: R(t) = 1 - exp(-a t^2), a = ln(1000) / T^2 (R(T) = 0.999);
/// half_cosine: R(t) = (1 - cos(pi t / T)) / 2 for t < T, then 1.
struct Ramp {
  RampKind kind = RampKind::none;
  double duration_s = 0.0;
  double value(double t_s) const;
  bool operator==(const Ramp&) const = default;
};

}  // namespace fowt::coupling
