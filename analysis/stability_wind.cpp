/// \file Wind heeling moment for the stability analysis, from the platform's windage.
///
/// The wind is uniform (speed V at every height; the MODU height coefficients C_h of the windage
/// give the profile, MODU Code 3.2.2), horizontal, across the heel axis a, blowing towards a x z.
/// The lever is measured to the centre of lateral resistance, taken as the centroid of the
/// underwater hull's area projected on the plane normal to the wind at that attitude (strips of at
/// most 1 m, each face's silhouette spread over its vertical extent and cut at the water level).
#include "analysis/stability_wind.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "aero/steady_wind.hpp"
#include "aero/windage.hpp"
#include "hydro/compartment.hpp"

namespace fowt::analysis {
namespace {

/// Centre of lateral resistance (global) of the members below `level` at `pose`, wind direction w:
/// each strip's silhouette normal to w (a cylinder's D ds |t x w|; a box strip's faces ds H |e1.w|
/// and ds W |e2.w|), spread evenly over its vertical extent and cut at the water level.
Vec3 lateral_resistance_centre(const hydro::HullDefinition& hull, const RigidMotion& pose, const Vec3& w, double level) {
  double area = 0.0;
  Vec3 moment = Vec3::Zero();
  auto add = [&](double a, const Vec3& c, double h) {
    if (!(a > 0.0)) return;
    if (h < 1e-9) {
      if (c.z() < level) {
        area += a;
        moment += a * c;
      }
      return;
    }
    const double f = std::clamp((level - (c.z() - h)) / (2.0 * h), 0.0, 1.0);
    if (f <= 0.0) return;
    const double zs = 0.5 * (c.z() - h + std::min(level, c.z() + h));
    area += a * f;
    moment += a * f * Vec3(c.x(), c.y(), zs);
  };
  for (const auto& m : hull.members) {
    if (m.flooded) continue;
    const hydro::MemberGeometry g = hydro::body_geometry(m.shape, m.end_a_m, m.end_b_m, m.diameter_m, m.width_m,
                                                         m.height_m, m.spin_rad);
    const Vec3 t = pose.orientation * g.t, e1 = pose.orientation * g.e1, e2 = pose.orientation * g.e2;
    const int n = std::max(1, static_cast<int>(std::ceil(g.length_m)));
    const double ds = g.length_m / n, ht = 0.5 * ds * std::abs(t.z());
    for (int i = 0; i < n; ++i) {
      const Vec3 c = pose.position_m + pose.orientation * (g.a_m + (i + 0.5) * ds * g.t);
      if (m.shape == hydro::MemberShape::circular) {
        add(m.diameter_m * ds * t.cross(w).norm(), c, ht + 0.5 * m.diameter_m * std::sqrt(std::max(0.0, 1.0 - t.z() * t.z())));
      } else {
        add(ds * m.height_m * std::abs(e1.dot(w)), c, ht + 0.5 * m.height_m * std::abs(e2.z()));
        add(ds * m.width_m * std::abs(e2.dot(w)), c, ht + 0.5 * m.width_m * std::abs(e1.z()));
      }
    }
  }
  return area > 0.0 ? Vec3(moment / area) : pose.position_m;
}

}  // namespace

bool has_wind_heeling(const SystemDefinition& sys) { return sys.windage.has_value() && !sys.windage->items.empty(); }

HeelingMoment wind_heeling_moment(const SystemDefinition& sys, const FloatingPlatform& p, double speed_ms) {
  if (!has_wind_heeling(sys)) return {};
  auto windage = std::make_shared<const aero::Windage>(*sys.windage);
  const double level = p.hull().environment().mean_level_m;
  const hydro::HullDefinition* hull = &p.hull().definition();
  return [windage, hull, level, speed_ms](const RigidMotion& pose, const Vec3& a) {
    const Vec3 w = a.cross(Vec3::UnitZ()).normalized();
    aero::SteadyWindParams wp;
    wp.speed_ms = speed_ms;
    wp.reference_height_m = 10.0;
    wp.shear_exponent = 0.0;
    wp.direction_rad = std::atan2(w.y(), w.x());
    wp.surface_level_m = level;
    const aero::SteadyWind wind(wp);
    const Wrench f = windage->loads(0.0, pose, &wind, level);
    const Vec3 clr = lateral_resistance_centre(*hull, pose, w, level);
    const Vec3 m_clr = f.moment_Nm + (pose.position_m - clr).cross(f.force_N);
    return m_clr.dot(a);
  };
}

}  // namespace fowt::analysis
