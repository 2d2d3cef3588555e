#pragma once
/// \file The potential-flow hull as a load module (HydroDyn's PotMod 1 with its WAMIT data,
/// hydro/potential_flow_definition.hpp), beside the strip hull, whose members it covers keep their
/// viscous drag only. On the platform, global frame, about the reference point:
///   F = F_hs + F_exc(t) ramp + F_rad,     and A(inf) on the mass side, where
///   F_hs  = rho g V0 e_z - K_hst dx        (linear hydrostatics: the `.hst` matrix and the
///           displaced volume's buoyancy at the mean position),
///   F_exc the first-order wave excitation (hydro/wave_excitation.hpp), at the mean position,
///   F_rad the radiation memory, -int_0^T K(tau) v(t - tau) d tau (convolution) or -C x (state space).
/// dx = (reference point's displacement from the origin, rotation vector of the orientation): the
/// rotation vector reduces to the small angles HydroDyn uses and stays defined at large angles.
/// What rotates with the body: nothing. The coefficients hold for the body at its mean position
/// (the panel code's), so the loads are linear in dx, v and the wave, as in HydroDyn: the large
/// rotations' nonlinearity is the rigid body's (gravity, inertia) and the strips' drag, not the
/// potential flow's.
///
/// In still water (the static equilibrium and `fowtsim linear`) the module gives F_hs only, and
/// its frequency dependence (radiation at each frequency, the excitation coefficients) enters the
/// frequency-domain model through frequency_radiation / frequency_excitation.
#include <memory>
#include <type_traits>
#include <variant>

#include "coupling/load_module.hpp"
#include "hydro/potential_flow_definition.hpp"
#include "hydro/radiation_memory.hpp"
#include "hydro/sea_environment.hpp"
#include "hydro/wave_excitation.hpp"

namespace fowt::coupling {

class PotentialFlowModule final : public LoadModule {
 public:
  /// `excitation` may be null (still water or `excitation: none`). `dt_s` is the run's time step
  /// (the convolution's step unless the definition sets one).
  PotentialFlowModule(std::shared_ptr<const hydro::PotentialFlowDefinition> def, const hydro::SeaEnvironment& env,
                      std::shared_ptr<const hydro::WaveExcitation> excitation, double dt_s);

  LoadStage stage() const override { return LoadStage::hydrodynamics; }
  std::string name() const override { return "potential_flow"; }
  void evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) override;
  void add_tangent(const LoadState& s, MatX& C, MatX& K) const override;
  void add_linearisation(const RigidMotion& pose, LinearContribution& lc) override;
  void begin_run(const LoadState& s) override;
  void accept_step(const LoadState& s, PlatformSnapshot& out) override;
  /// The radiation memory (convolution history or state-space states) and its time point.
  void checkpoint(StateArchive& a, PlatformSnapshot& out) override;
  void add_channels(std::vector<Channel>& c) const override;
  void add_default_channels(std::vector<std::string>& names) const override;
  void add_frequency_radiation(double omega_rads, Mat6& added_mass, Mat6& damping) const override;
  void add_frequency_excitation(double omega_rads, double heading_rad, Vec6c& f) const override;

  const hydro::PotentialFlowDefinition& definition() const { return *def_; }

 private:
  Vec6 hydrostatic(const RigidMotion& body) const;
  static Vec6 velocity(const RigidMotion& body);
  /// f(the radiation model) unless there is none.
  template <class F>
  void with_radiation(F&& f) {
    std::visit([&](auto& r) { if constexpr (!std::is_same_v<std::decay_t<decltype(r)>, std::monostate>) f(r); },
               radiation_);
  }
  template <class F>
  void with_radiation(F&& f) const {
    std::visit([&](const auto& r) { if constexpr (!std::is_same_v<std::decay_t<decltype(r)>, std::monostate>) f(r); },
               radiation_);
  }

  std::shared_ptr<const hydro::PotentialFlowDefinition> def_;
  std::shared_ptr<const hydro::WaveExcitation> excitation_;
  double rho_g_ = 0.0;
  double dt_ = 0.0;
  double next_point_s_ = 0.0;  ///< the next time point the radiation memory commits
  std::variant<std::monostate, hydro::RadiationConvolution, hydro::RadiationStateSpace> radiation_;
  /// The parts of the last evaluation (channels B1WvsF*, B1HdSF*, B1RdtF*).
  Vec6 f_exc_ = Vec6::Zero(), f_hs_ = Vec6::Zero(), f_rad_ = Vec6::Zero();
};

}  // namespace fowt::coupling
