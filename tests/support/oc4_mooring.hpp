#pragma once
// Test support: the OC4 DeepCwind mooring (data/oc4semi/
// NRELOffshrBsline5MW_OC4DeepCwindSemi_MAP.dat: line 1 anchor (418.8, 725.383, -200), fairlead
// (20.434, 35.393, -14), repeated at 120 and 240 deg; line type D 0.0766 m, 113.35 kg/m in air,
// EA 7.536e8 N, seabed friction CB 1.0; unstretched length 835.35 m; 200 m of water).
#include <cmath>
#include <vector>

#include "core/types.hpp"
#include "mooring/quasi_static_mooring.hpp"

namespace fowt::test {

inline mooring::MooringEnvironment oc4_env() { return {1025.0, 9.80665, 200.0}; }

inline mooring::LineType oc4_chain() {
  mooring::LineType t;
  t.name = "chain";
  t.diameter_m = 0.0766;
  t.mass_per_length_kgm = 113.35;
  t.ea_N = 7.536e8;
  return t;
}

/// The three lines at 60, 180 and 300 deg (MAP deck order), optionally with other anchor radius
/// or length.
inline std::vector<mooring::MooringLine> oc4_lines(double anchor_radius_m = 837.6, double length_m = 835.35) {
  std::vector<mooring::MooringLine> lines;
  for (int i = 0; i < 3; ++i) {
    const double a = (60.0 + 120.0 * i) * kDegToRad;
    mooring::MooringLine ln;
    ln.anchor_m = Vec3(anchor_radius_m * std::cos(a), anchor_radius_m * std::sin(a), -200.0);
    ln.fairlead_body_m = Vec3(40.868 * std::cos(a), 40.868 * std::sin(a), -14.0);
    ln.unstretched_length_m = length_m;
    ln.type = oc4_chain();
    ln.seabed_friction = 1.0;
    lines.push_back(ln);
  }
  return lines;
}

}  // namespace fowt::test
