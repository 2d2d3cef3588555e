#pragma once
/// \file A potential-flow hull as data (`platform.hull.potential_flow`, docs/case_format.md): the
/// panel code's coefficients and how the time domain uses them, as HydroDyn's PotMod 1 (its
/// keys in brackets). Members of the strip hull that the potential flow covers keep their
/// viscous drag only (MemberDefinition::potential_flow, HydroDyn's PropPot).
#include <optional>

#include "hydro/potential_flow_coefficients.hpp"

namespace fowt::hydro {

/// The radiation memory beyond the infinite-frequency added mass [RdtnMod].
enum class RadiationModel {
  convolution,  ///< retardation kernel from B(w), convolved with the velocity history (RdtnMod 1)
  state_space,  ///< the `.ss` fit (RdtnMod 2)
  none,         ///< A(inf) only (RdtnMod 0)
};

/// The first-order wave excitation [ExctnMod].
enum class ExcitationModel {
  coefficients,  ///< WAMIT `.3` for every wave component (ExctnMod 1)
  state_space,   ///< the `.ssexctn` fit driven by the elevation at the reference point (ExctnMod 2)
  none,          ///< no first-order excitation (ExctnMod 0)
};

struct PotentialFlowDefinition {
  RadiationCoefficients radiation;    ///< `.1`: A(inf) always; B(w) for the kernel and `fowtsim linear`
  HydrostaticCoefficients hydrostatics;  ///< `.hst`
  std::optional<ExcitationCoefficients> excitation;     ///< `.3`
  std::optional<StateSpaceRadiation> radiation_ss;      ///< `.ss`
  std::optional<StateSpaceExcitation> excitation_ss;    ///< `.ssexctn`
  double displaced_volume_m3 = 0.0;  ///< at the mean position [PtfmVol0]
  RadiationModel radiation_model = RadiationModel::convolution;
  double memory_s = 60.0;  ///< kernel length [RdtnTMax]; its step is the run's [RdtnDT = DT]
  ExcitationModel excitation_model = ExcitationModel::coefficients;
  bool operator==(const PotentialFlowDefinition&) const = default;
};

}  // namespace fowt::hydro
