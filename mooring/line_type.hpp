#pragma once
/// \file LineType: the cross-section properties of a mooring line (one per line dictionary entry).
#include <cmath>
#include <string>

#include "core/types.hpp"
#include "mooring/mooring_model.hpp"

namespace fowt::mooring {

/// Properties of a homogeneous mooring line (MAP++ "LINE DICTIONARY", MoorDyn "LINE TYPES").
/// The hydrodynamic coefficients are unused by the quasi-static model; they are kept here for the
/// dynamic (lumped-mass) lines.
struct LineType {
  std::string name;                  ///< dictionary name, used in messages
  double diameter_m = 0.0;           ///< volume-equivalent diameter d [m] (buoyancy uses pi d^2/4)
  double mass_per_length_kgm = 0.0;  ///< mass per unstretched length, in air [kg/m]
  double ea_N = 0.0;                 ///< axial stiffness EA [N]
  double cd_normal = 0.0;            ///< transverse drag coefficient [-] (dynamic lines)
  double cd_axial = 0.0;             ///< axial drag coefficient [-] (dynamic lines)
  double ca_normal = 0.0;            ///< transverse added-mass coefficient [-] (dynamic lines)
  double ca_axial = 0.0;             ///< axial added-mass coefficient [-] (dynamic lines)

  /// Apparent (submerged) weight per unstretched length w = (m - rho pi d^2 / 4) g [N/m].
  double wet_weight_per_length(const MooringEnvironment& env) const {
    return (mass_per_length_kgm - env.water_density_kgm3 * kPi * diameter_m * diameter_m / 4.0) *
           env.gravity_ms2;
  }
  bool operator==(const LineType&) const = default;
};

/// Throws InputError naming `where` (e.g. "mooring.line_types[0]") unless diameter, mass per
/// length and EA are finite and positive and the coefficients are finite and non-negative.
void validate(const LineType& type, const std::string& where);

}  // namespace fowt::mooring
