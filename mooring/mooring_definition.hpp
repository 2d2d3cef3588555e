#pragma once
/// \file A mooring system as plain data: what a case file describes, with the kind as a variant.
/// The coupling builds the model from it (coupling/assembly.cpp), wiring the fluid it feels.
#include <variant>
#include <vector>

#include "core/types.hpp"
#include "mooring/lumped_mass_options.hpp"
#include "mooring/quasi_static_mooring.hpp"

namespace fowt::mooring {

/// Catenary lines solved for their static shape at each pose (MAP++-like).
struct QuasiStaticMooringDefinition {
  std::vector<MooringLine> lines;
  bool operator==(const QuasiStaticMooringDefinition&) const = default;
};

/// Lumped-mass lines with their own dynamics (MoorDyn-like); they start from the quasi-static shape.
struct LumpedMassMooringDefinition {
  std::vector<MooringLine> lines;
  LumpedMassOptions options;  ///< options.waves: the lines feel the incident waves too
  bool operator==(const LumpedMassMooringDefinition&) const = default;
};

/// A 6 x 6 stiffness and preload about the reference point (HydroDyn-style AddCLin / AddF0 for a mooring).
struct LinearMooringDefinition {
  Mat6 stiffness = Mat6::Zero();
  Vec6 preload = Vec6::Zero();
  bool operator==(const LinearMooringDefinition&) const = default;
};

/// No mooring (monostate), or one of the kinds.
using MooringDefinition =
    std::variant<std::monostate, QuasiStaticMooringDefinition, LumpedMassMooringDefinition, LinearMooringDefinition>;

inline bool has_mooring(const MooringDefinition& d) { return !std::holds_alternative<std::monostate>(d); }

}  // namespace fowt::mooring
