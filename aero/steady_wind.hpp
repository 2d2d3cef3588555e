#pragma once
/// \file Steady wind with power-law shear, a mean direction and an upflow angle, optionally
/// modulated in time by a deterministic gust (aero/wind_gust.hpp). InflowWind WindType 1
/// (HWindSpeed, RefHt, PLExp, PropagationDir, VFlowAng) plus the IEC deterministic gusts.
#include "aero/wind_field.hpp"
#include "aero/wind_gust.hpp"
#include "core/types.hpp"

namespace fowt::aero {

/// Heights: h = z - surface_level_m, with z the global height (docs/conventions.md: z up, z = 0 on the
/// mean still-water level). surface_level_m = 0 measures every height from the SWL, as OpenFAST does
/// offshore (InflowWind's heights are above "ground", which offshore is the MSL).
struct SteadyWindParams {
  double speed_ms = 0.0;             ///< U_ref, horizontal speed at the reference height [m/s], >= 0
  double reference_height_m = 90.0;  ///< h_ref above the surface [m], > 0 (InflowWind RefHt)
  /// Power-law exponent alpha in [0, 1] (InflowWind PLExp): 0 uniform; 0.2 IEC 61400-1 ed.3
  /// 6.3.1.2 (normal wind profile, onshore); 0.14 for offshore extreme/normal models (IEC 61400-3).
  double shear_exponent = 0.0;
  /// beta [rad]: the direction the wind blows towards, counter-clockwise from +x about +z, like
  /// waves and current (docs/conventions.md). InflowWind's PropagationDir is positive clockwise (towards
  /// -y): beta = -PropagationDir.
  double direction_rad = 0.0;
  /// theta [rad]: upflow (InflowWind VFlowAng, same sign): positive tilts the flow upwards (+z).
  double upflow_rad = 0.0;
  double surface_level_m = 0.0;  ///< global z of the surface heights are measured from [m]

  /// Throws InputError naming `where` unless the values are finite and in range.
  void validate(const char* where = "wind") const;
  bool operator==(const SteadyWindParams&) const = default;
};

/// V(x, t) = S(h, t) * [cos(theta) cos(beta'), cos(theta) sin(beta'), sin(theta)] for h > 0, with
/// S = (U_ref + dU_ref(t)) (h / h_ref)^alpha + dU_uni(t) and beta' = beta + dtheta(t) (the gust);
/// V = 0 at and below the surface (h <= 0: no NaN from the power law, and nothing blows under water;
/// InflowWind also returns zero there). The shear uses the true height, not a height in a frame tilted
/// by the upflow. Independent of x and y.
class SteadyWind final : public WindField {
 public:
  /// Validates both (throws InputError).
  explicit SteadyWind(const SteadyWindParams& p, const WindGust& gust = {});
  Vec3 velocity(double t_s, const Vec3& x_m) const override;
  /// U_ref, the mean speed at the reference height without the gust [m/s].
  double reference_speed() const override { return p_.speed_ms; }

  const SteadyWindParams& params() const { return p_; }
  const WindGust& gust() const { return gust_; }
  /// The horizontal speed profile without the gust, U_ref (h / h_ref)^alpha (0 for h <= 0) [m/s].
  double profile_speed(double height_m) const;

 private:
  SteadyWindParams p_;
  WindGust gust_;
  Vec3 unit_;  ///< flow direction for beta, theta (no gust)
};

}  // namespace fowt::aero
