#include "coupling/module_potential_flow.hpp"

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "coupling/floating_platform.hpp"
#include "hydro/radiation_interpolation.hpp"
#include "hydro/radiation_kernel.hpp"

namespace fowt::coupling {

namespace {

void add_vec6(std::vector<Channel>& c, const std::string& prefix, const Vec6* v) {
  const char* names[6] = {"Fxi", "Fyi", "Fzi", "Mxi", "Myi", "Mzi"};
  for (int k = 0; k < 6; ++k)
    c.push_back({{prefix + names[k], k < 3 ? "N" : "N-m"}, [v, k](const PlatformSnapshot&, const VecX&) { return (*v)(k); }});
}

}  // namespace

PotentialFlowModule::PotentialFlowModule(std::shared_ptr<const hydro::PotentialFlowDefinition> def,
                                         const hydro::SeaEnvironment& env,
                                         std::shared_ptr<const hydro::WaveExcitation> excitation, double dt_s)
    : def_(std::move(def)), excitation_(std::move(excitation)), rho_g_(env.density_kgm3 * env.gravity_ms2), dt_(dt_s) {
  if (!(dt_s > 0.0)) throw Error("PotentialFlowModule: the time step must be > 0");
  switch (def_->radiation_model) {
    case hydro::RadiationModel::convolution:  // the kernel at the run's step (HydroDyn's RdtnDT = DT)
      radiation_ = hydro::RadiationConvolution(hydro::retardation_kernel(def_->radiation, dt_s, def_->memory_s), dt_s);
      break;
    case hydro::RadiationModel::state_space:
      if (!def_->radiation_ss) throw InputError("platform.hull.radiation: method state_space needs the .ss file");
      radiation_ = hydro::RadiationStateSpace(*def_->radiation_ss, dt_s);
      break;
    case hydro::RadiationModel::none:
      break;
  }
}

Vec6 PotentialFlowModule::velocity(const RigidMotion& body) {
  Vec6 v;
  v << body.velocity_ms, body.omega_rads;
  return v;
}

Vec6 PotentialFlowModule::hydrostatic(const RigidMotion& body) const {
  Vec6 dx;
  dx << body.position_m, vector_from_rotation(body.orientation);
  Vec6 f = -def_->hydrostatics.stiffness * dx;
  f(2) += rho_g_ * def_->displaced_volume_m3;
  return f;
}

void PotentialFlowModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  M.topLeftCorner<6, 6>() += def_->radiation.added_mass_infinite;
  f_hs_ = hydrostatic(s.body);
  f_exc_.setZero();
  f_rad_.setZero();
  if (!s.still_water) {
    if (excitation_) f_exc_ = s.ramp * excitation_->loads(s.t_s);
    const Vec6 v = velocity(s.body);
    with_radiation([&](auto& r) { f_rad_ = r.force(v); });
  }
  const Vec6 f = f_hs_ + f_exc_ + f_rad_;
  F.head<6>() += f;
  // HydroF*i is the total of the hydrodynamic loads: the strips' and the potential flow's.
  out.hull.total.force_N += f.head<3>();
  out.hull.total.moment_Nm += f.tail<3>();
}

void PotentialFlowModule::add_tangent(const LoadState& s, MatX& C, MatX& K) const {
  K.topLeftCorner<6, 6>() += def_->hydrostatics.stiffness;
  // The radiation force's part in the step's own velocity (not in still water: the linear model's
  // radiation damping is B(w), added per frequency).
  if (s.still_water) return;
  with_radiation([&](const auto& r) { C.topLeftCorner<6, 6>() += r.damping_now(); });
}

void PotentialFlowModule::add_linearisation(const RigidMotion& pose, LinearContribution& lc) {
  (void)pose;
  lc.mass += def_->radiation.added_mass_infinite;
  lc.stiffness += def_->hydrostatics.stiffness;
}

void PotentialFlowModule::begin_run(const LoadState& s) {
  // The history at rest before the start, then the initial point (radiation_memory.hpp).
  with_radiation([&](auto& r) {
    r.reset();
    r.accept(velocity(s.body));
  });
  next_point_s_ = s.t_s + dt_;
}

void PotentialFlowModule::accept_step(const LoadState& s, PlatformSnapshot& out) {
  (void)out;
  // The memory advances on the run's time grid: a step the integrator split (HHT's halving on a
  // failed Newton solve) commits at the grid point it reaches; its sub-steps use the history as
  // it was (an error of one sub-step's lag, rare and small).
  while (s.t_s >= next_point_s_ - 1e-6 * dt_) {
    with_radiation([&](auto& r) { r.accept(velocity(s.body)); });
    next_point_s_ += dt_;
  }
}

void PotentialFlowModule::add_channels(std::vector<Channel>& c) const {
  // HydroDyn's names for the potential-flow body's parts (B1: the one body).
  add_vec6(c, "B1Wvs", &f_exc_);
  add_vec6(c, "B1HdS", &f_hs_);
  add_vec6(c, "B1Rdt", &f_rad_);
}

void PotentialFlowModule::add_default_channels(std::vector<std::string>& names) const {
  (void)names;  // HydroF*i (the total) is in the default set already
}

void PotentialFlowModule::add_frequency_radiation(double omega, Mat6& added_mass, Mat6& damping) const {
  // The radiation the time domain applies: the panel code's A(w), B(w) behind the convolution,
  // the fit's own response behind the state space, none without memory.
  const Mat6& a_inf = def_->radiation.added_mass_infinite;
  switch (def_->radiation_model) {
    case hydro::RadiationModel::convolution: {
      const hydro::RadiationAt r = hydro::radiation_at(def_->radiation, omega);
      added_mass += r.added_mass - a_inf;
      damping += r.damping;
      break;
    }
    case hydro::RadiationModel::state_space: {
      // Khat(w) = B(w) + i w (A(w) - A(inf)) (hydro/radiation_kernel.hpp), one solve for both.
      const hydro::Mat6c k = hydro::state_space_response(*def_->radiation_ss, omega);
      added_mass += k.imag() / omega;
      damping += k.real();
      break;
    }
    case hydro::RadiationModel::none:
      break;
  }
}

void PotentialFlowModule::add_frequency_excitation(double omega, double heading, Vec6c& f) const {
  switch (def_->excitation_model) {
    case hydro::ExcitationModel::coefficients:
      if (def_->excitation) f += hydro::excitation_coefficient(*def_->excitation, omega, heading);
      break;
    case hydro::ExcitationModel::state_space:
      if (def_->excitation_ss) f += hydro::state_space_excitation_coefficient(*def_->excitation_ss, omega);
      break;
    case hydro::ExcitationModel::none:
      break;
  }
}

void PotentialFlowModule::checkpoint(StateArchive& a, PlatformSnapshot& out) {
  (void)out;
  a.io(next_point_s_);
  with_radiation([&](auto& r) { r.checkpoint(a); });
  a.io(f_exc_);
  a.io(f_hs_);
  a.io(f_rad_);
}

}  // namespace fowt::coupling
