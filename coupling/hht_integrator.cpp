#include "coupling/hht_integrator.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include "core/error.hpp"

namespace fowt::coupling {

void HhtOptions::validate() const {
  ErrorList e;
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0))
    e.add("simulation.integrator.alpha: must be in [-1/3, 0], got " + std::to_string(alpha));
  if (!(newton_tol > 0.0 && newton_tol < 1.0))
    e.add("simulation.integrator.newton_tol: must be in (0, 1), got " + std::to_string(newton_tol));
  if (max_newton_iters < 1)
    e.add("simulation.integrator.max_newton_iters: must be >= 1, got " + std::to_string(max_newton_iters));
  if (!(dt_min_s > 0.0)) e.add("simulation.integrator.dt_min: must be > 0");
  if (tangent_refresh < 1) e.add("simulation.integrator.tangent_refresh: must be >= 1");
  e.throw_if_any();
}

HhtIntegrator::HhtIntegrator(SecondOrderSystem& sys, HhtOptions opt) : sys_(sys), opt_(opt) {
  opt_.validate();
  const int n = sys_.n_vel();
  M_.setZero(n, n);
  C_.setZero(n, n);
  K_.setZero(n, n);
  J_.setZero(n, n);
  F_.setZero(n);
  F_n_.setZero(n);
  R_.setZero(n);
  da_.setZero(n);
  dq_.setZero(n);
  v1_.setZero(n);
  a1_.setZero(n);
  q1_.setZero(sys_.n_pos());
}

namespace {
// Replace rows/columns of frozen DOFs so that their increment is zero.
void constrain(const SecondOrderSystem& sys, MatX& J, VecX& R) {
  for (int i = 0; i < sys.n_vel(); ++i) {
    if (sys.dof_free(i)) continue;
    J.row(i).setZero();
    J.col(i).setZero();
    J(i, i) = 1.0;
    R(i) = 0.0;
  }
}
}  // namespace

void HhtIntegrator::initialise(DynamicState& s) {
  have_prev_ = false;
  sys_.evaluate(s.t_s, s.q, s.v, M_, F_n_);
  ++stats_.force_evaluations;
  J_ = M_;
  R_ = F_n_;
  constrain(sys_, J_, R_);
  lu_.compute(J_);
  s.a = lu_.solve(R_);
}

void HhtIntegrator::refresh_tangent(double t, const VecX& q, const VecX& v) {
  sys_.tangent(t, q, v, C_, K_);
  ++stats_.tangent_evaluations;
  steps_since_tangent_ = 0;
}

bool HhtIntegrator::try_step(DynamicState& s, double h, std::string& why) {
  const double a = opt_.alpha, g = gamma(), b = beta();
  const double t1 = s.t_s + h;
  if (steps_since_tangent_ >= opt_.tangent_refresh) refresh_tangent(s.t_s, s.q, s.v);
  // Predictor: linear extrapolation of the acceleration when the previous step had the same size
  // (saves about one Newton iteration a step on smooth responses), else constant acceleration.
  if (have_prev_ && std::abs(h - h_prev_) <= 1e-12 * h) a1_ = 2.0 * s.a - a_prev_;
  else a1_ = s.a;
  bool have_lu = false;
  double last_ratio = 0.0;
  int worst_dof = -1;
  for (int it = 0; it < opt_.max_newton_iters; ++it) {
    dq_ = h * s.v + h * h * ((0.5 - b) * s.a + b * a1_);
    sys_.increment_pos(q1_, s.q, dq_);
    v1_ = s.v + h * ((1.0 - g) * s.a + g * a1_);
    sys_.evaluate(t1, q1_, v1_, M_, F_);
    ++stats_.force_evaluations;
    ++stats_.newton_iterations;
    R_ = (1.0 + a) * F_ - a * F_n_ - M_ * a1_;
    for (int i = 0; i < R_.size(); ++i)
      if (!std::isfinite(R_(i))) {
        why = "non-finite force in DOF " + std::to_string(i);
        return false;
      }
    if (!have_lu) {
      J_ = M_ + (1.0 + a) * (g * h * C_ + b * h * h * K_);
      constrain(sys_, J_, R_);
      lu_.compute(J_);
      have_lu = true;
    }
    for (int i = 0; i < R_.size(); ++i)
      if (!sys_.dof_free(i)) R_(i) = 0.0;
    da_ = lu_.solve(R_);
    a1_ += da_;
    // Converged when every increment is small against the acceleration (or its scale).
    double ratio = 0.0;
    for (int i = 0; i < da_.size(); ++i) {
      const double r = std::abs(da_(i)) / (std::abs(a1_(i)) + sys_.acceleration_scale(i));
      if (r > ratio) {
        ratio = r;
        worst_dof = i;
      }
    }
    if (ratio <= opt_.newton_tol) {
      // Accept: positions and velocities follow the converged acceleration; the forces of the last
      // iterate stand for F_{n+1} (they differ by O(tolerance), which saves one evaluation a step).
      dq_ = h * s.v + h * h * ((0.5 - b) * s.a + b * a1_);
      sys_.increment_pos(q1_, s.q, dq_);
      v1_ = s.v + h * ((1.0 - g) * s.a + g * a1_);
      a_prev_ = s.a;
      h_prev_ = h;
      have_prev_ = true;
      s.t_s = t1;
      s.q = q1_;
      s.v = v1_;
      s.a = a1_;
      F_n_ = F_;
      ++steps_since_tangent_;
      if (it >= 4) steps_since_tangent_ = opt_.tangent_refresh;  // slow: refresh next step
      return true;
    }
    if (it > 1 && ratio > last_ratio) {  // diverging: refresh the Jacobian at the iterate
      refresh_tangent(t1, q1_, v1_);
      have_lu = false;
    }
    last_ratio = ratio;
  }
  std::ostringstream os;
  os << "Newton did not converge in " << opt_.max_newton_iters << " iterations (last relative increment "
     << last_ratio << " in DOF " << worst_dof << ", tolerance " << opt_.newton_tol << ")";
  why = os.str();
  return false;
}

void HhtIntegrator::step(DynamicState& s, double h) {
  std::string why;
  // The forces at the start of the step must belong to the current state; a rejected attempt
  // leaves s untouched, so F_n_ stays valid.
  if (try_step(s, h, why)) {
    ++stats_.steps;
    return;
  }
  ++stats_.rejected;
  steps_since_tangent_ = opt_.tangent_refresh;
  if (h * 0.5 < opt_.dt_min_s) {
    std::ostringstream os;
    os << "HHT step failed at t = " << s.t_s << " s with step " << h << " s (below dt_min = " << opt_.dt_min_s
       << " s after halving): " << why;
    throw NumericalError(os.str());
  }
  step(s, 0.5 * h);
  step(s, 0.5 * h);
}

void HhtIntegrator::checkpoint(StateArchive& a) {
  a.section("hht");
  a.expect_size(static_cast<std::size_t>(sys_.n_vel()), "degrees of freedom");
  a.io(stats_);
  a.io(F_n_);
  a.io(C_);
  a.io(K_);
  a.io(steps_since_tangent_);
  a.io(a_prev_);
  a.io(h_prev_);
  a.io(have_prev_);
}

}  // namespace fowt::coupling
