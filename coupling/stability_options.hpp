#pragma once
/// \file What `fowtsim stability` computes for a case (the case file's `stability` section).
#include <vector>

#include "core/types.hpp"

namespace fowt::coupling {

struct StabilityOptions {
  /// Heel axes, horizontal, at these angles from global x (0: heeling about x, i.e. rolling) [rad].
  std::vector<double> axes_rad = {0.0, 0.5 * kPi};
  double heel_max_rad = 60.0 * kDegToRad;   ///< curves from -max to +max
  double heel_step_rad = 1.0 * kDegToRad;
  /// Wind speeds of the heeling-moment curves: classification practice (IMO MODU Code 2009,
  /// 3.2.2 and 3.4.2) uses 100 knots intact and 50 knots damaged [m/s].
  double wind_intact_ms = 51.44;
  double wind_damaged_ms = 25.72;
  /// Area under the righting moment curve over that under the heeling moment curve, to the second
  /// intercept or the downflooding angle, whichever is less (MODU Code 3.2.2: 1.3 for column-
  /// stabilised units).
  double area_ratio_required = 1.3;
  bool operator==(const StabilityOptions&) const = default;
};

}  // namespace fowt::coupling
