#include "hydro/radiation_memory.hpp"

#include <cmath>
#include <string>

#include <Eigen/LU>

#include "core/error.hpp"

namespace fowt::hydro {

RadiationConvolution::RadiationConvolution(const RetardationKernel& kernel, double integrator_step_s)
    : step_s_(kernel.step_s), n_(kernel.intervals()) {
  if (n_ == 0 || !(kernel.step_s > 0.0)) throw InputError("radiation convolution: empty kernel");
  if (!(std::abs(integrator_step_s - kernel.step_s) <= 1e-9 * kernel.step_s))
    throw InputError("radiation convolution: the time step " + std::to_string(integrator_step_s) +
                     " s differs from the kernel's " + std::to_string(kernel.step_s) +
                     " s; the memory is summed at the kernel's samples, so they must be equal");
  // Trapezoid weights dt (dt/2 at both ends); the tau = 0 end is damping_now_. Block j of
  // weighted_ multiplies slot pos + j, the velocity N - j steps back.
  const double dt = kernel.step_s;
  weighted_.resize(6, static_cast<Eigen::Index>(6 * n_));
  for (std::size_t j = 0; j < n_; ++j) {
    const std::size_t lag = n_ - j;
    const double w = lag == n_ ? 0.5 * dt : dt;
    weighted_.middleCols(static_cast<Eigen::Index>(6 * j), 6) = w * kernel.k[lag];
  }
  damping_now_ = 0.5 * dt * kernel.k[0];
  history_ = VecX::Zero(static_cast<Eigen::Index>(12 * n_));
}

void RadiationConvolution::accept(const Vec6& v) {
  // The slot of the oldest velocity takes the newest, in both copies; then the window moves on.
  const auto slot = static_cast<Eigen::Index>(6 * pos_);
  const auto mirror = static_cast<Eigen::Index>(6 * (pos_ + n_));
  history_.segment<6>(slot) = v;
  history_.segment<6>(mirror) = v;
  pos_ = pos_ + 1 == n_ ? 0 : pos_ + 1;
  ++accepted_;
  const auto window = history_.segment(static_cast<Eigen::Index>(6 * pos_), static_cast<Eigen::Index>(6 * n_));
  history_force_.noalias() = -(weighted_ * window);
}

void RadiationConvolution::reset() {
  history_.setZero();
  pos_ = 0;
  accepted_ = 0;
  history_force_.setZero();
}

RadiationStateSpace::RadiationStateSpace(const StateSpaceRadiation& ss, double step_s) : step_s_(step_s) {
  check_state_space(ss);
  if (!std::isfinite(step_s) || step_s <= 0.0)
    throw InputError("state-space radiation: step = " + std::to_string(step_s) + " s; expected > 0");
  const auto n = ss.a.rows();
  const MatX half = 0.5 * step_s * ss.a;
  const MatX id = MatX::Identity(n, n);
  const Eigen::PartialPivLU<MatX> m(id - half);
  ad_ = m.solve(id + half);
  bd_ = m.solve(0.5 * step_s * ss.b);
  c_ad_ = ss.c * ad_;
  damping_now_ = ss.c * bd_;
  x_ = VecX::Zero(n);
}

void RadiationStateSpace::accept(const Vec6& v) {
  x_ = ad_ * x_ + bd_ * (v_last_ + v);
  v_last_ = v;
  history_force_.noalias() = -(c_ad_ * x_);
  history_force_.noalias() -= damping_now_ * v_last_;
}

void RadiationStateSpace::reset() {
  x_.setZero();
  v_last_.setZero();
  history_force_.setZero();
}

void RadiationConvolution::checkpoint(StateArchive& a) {
  a.expect_size(static_cast<std::size_t>(history_.size()), "radiation memory");
  a.io(history_);
  a.io(pos_);
  a.io(accepted_);
  a.io(history_force_);
}

void RadiationStateSpace::checkpoint(StateArchive& a) {
  a.expect_size(static_cast<std::size_t>(x_.size()), "radiation states");
  a.io(x_);
  a.io(v_last_);
  a.io(history_force_);
}

}  // namespace fowt::hydro
