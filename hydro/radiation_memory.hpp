#pragma once
/// \file The radiation-memory force of a potential-flow hull in the time domain, for an integrator
/// whose steps are accepted one by one: F_memory(t) = -int_0^T K(tau) v(t - tau) dtau, the part of
/// Cummins' radiation force beyond -A(inf) dv/dt (hydro/radiation_kernel.hpp), v the platform's six
/// velocities about the reference point. Two ways, as HydroDyn's RdtnMod 1 and 2:
///   RadiationConvolution  the convolution of the tabulated kernel (trapezoid rule, the history at
///                         the accepted steps in a ring buffer of fixed size);
///   RadiationStateSpace   a state-space fit dx/dt = A x + B v, F = -C x, stepped by the trapezoid
///                         rule (Tustin).
/// Both are implicit in the velocity of the step being solved: force(v_now) at the time point
/// after the last accepted one is  F_hist - D v_now,  D = damping_now() (K(0) dt/2 for the
/// convolution, C Bd for the fit: the part of -dF/dv for a Newton tangent), F_hist fixed by the
/// history. accept(v) commits that time point with the converged v. The history before the first
/// accepted point is at rest (zero velocity, zero state). The first force() call is at the first
/// time point, t0: call accept(v(t0)) then each accepted step's end velocity, in order.
/// The integrator's step must equal the kernel's (InputError otherwise; HydroDyn too requires
/// RdtnDT = the glue code's step). Both are values (copyable) with fixed memory.
#include <cstddef>

#include "core/state_archive.hpp"
#include "core/types.hpp"
#include "hydro/potential_flow_coefficients.hpp"
#include "hydro/radiation_kernel.hpp"

namespace fowt::hydro {

class RadiationConvolution {
 public:
  /// `integrator_step_s` must equal kernel.step_s within 1e-9 relative.
  RadiationConvolution(const RetardationKernel& kernel, double integrator_step_s);

  double step_s() const { return step_s_; }
  std::size_t intervals() const { return n_; }
  /// F = -dt [K_0 v_now / 2 + sum_{i=1}^{N-1} K_i v_{n-i} + K_N v_{n-N} / 2], v_{n-i} the velocity
  /// accepted i steps before the point being solved. O(36): the history part is summed in accept().
  Vec6 force(const Vec6& v_now) const { return history_force_ - damping_now_ * v_now; }
  /// K(0) dt / 2 = -dF/dv_now.
  const Mat6& damping_now() const { return damping_now_; }
  /// Commits the point being solved with velocity v; O(N 36) (one 6 x 6N matrix-vector product).
  void accept(const Vec6& v);
  /// Back to a history at rest.
  void reset();
  /// Saves or restores the velocity history (checkpoints).
  void checkpoint(StateArchive& a);

  /// Velocities the ring buffer holds: N, fixed at construction (the buffer has 2N slots so that
  /// the last N are always contiguous).
  std::size_t history_capacity() const { return n_; }
  std::size_t history_bytes() const { return static_cast<std::size_t>(history_.size()) * sizeof(double); }
  std::size_t accepted_steps() const { return accepted_; }

 private:
  double step_s_ = 0.0;
  std::size_t n_ = 0;         ///< kernel intervals N
  MatX weighted_;             ///< 6 x 6N: block j = w_j dt K_{N-j} (w = 1/2 for lag N, else 1)
  VecX history_;              ///< 2N velocities; slots [pos, pos + N) are the last N, oldest first
  std::size_t pos_ = 0;       ///< the oldest of the last N
  std::size_t accepted_ = 0;
  Mat6 damping_now_ = Mat6::Zero();
  Vec6 history_force_ = Vec6::Zero();
};

class RadiationStateSpace {
 public:
  /// Discretises the fit once for the step: with M = I - A dt/2,
  ///   x_{n+1} = Ad x_n + Bd (v_n + v_{n+1}),  Ad = M^{-1} (I + A dt/2),  Bd = M^{-1} B dt/2.
  RadiationStateSpace(const StateSpaceRadiation& ss, double step_s);

  double step_s() const { return step_s_; }
  std::size_t states() const { return static_cast<std::size_t>(x_.size()); }
  /// F = -C x_{n+1} with x_{n+1} from the last accepted x_n, v_n and v_now.
  Vec6 force(const Vec6& v_now) const { return history_force_ - damping_now_ * v_now; }
  /// C Bd = -dF/dv_now (-> K(0) dt/2 as dt -> 0).
  const Mat6& damping_now() const { return damping_now_; }
  /// Commits the point being solved with velocity v (advances x).
  void accept(const Vec6& v);
  void reset();
  /// Saves or restores the states (checkpoints).
  void checkpoint(StateArchive& a);
  const VecX& state() const { return x_; }

 private:
  double step_s_ = 0.0;
  MatX ad_;   ///< n x n
  MatX bd_;   ///< n x 6
  MatX c_ad_; ///< 6 x n: C Ad
  Mat6 damping_now_ = Mat6::Zero();
  VecX x_;
  Vec6 v_last_ = Vec6::Zero();
  Vec6 history_force_ = Vec6::Zero();
};

}  // namespace fowt::hydro
