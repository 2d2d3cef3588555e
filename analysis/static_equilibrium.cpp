#include "analysis/static_equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/LU>

#include "core/error.hpp"
#include "core/rotation.hpp"

namespace fowt::analysis {

namespace {

// The free DOFs the equilibrium solves for: free platform DOFs and the tower modes (not the rotor).
std::vector<int> equilibrium_dofs(const FloatingPlatform& p) {
  std::vector<int> idx;
  for (int i = 0; i < 6 + p.n_tower(); ++i)
    if (p.dof_free(i)) idx.push_back(i);
  return idx;
}

// Forces at rest, averaged over three azimuths a third of a blade passage apart (the rotor loads
// are 3P-periodic with tilt and shear).
VecX rest_forces(FloatingPlatform& p, const VecX& q, const VecX& v, MatX& M) {
  VecX F, Fsum = VecX::Zero(p.n_vel());
  const int n_az = p.rotor() ? 3 : 1;
  VecX qa = q;
  for (int k = 0; k < n_az; ++k) {
    if (p.rotor()) qa(p.rotor_pos_index()) = q(p.rotor_pos_index()) + 2.0 * kPi / (3.0 * n_az) * k;
    p.evaluate(0.0, qa, v, M, F);
    Fsum += F / n_az;
  }
  return Fsum;
}

// |F_j| with moments in N m / 100 m.
double scaled(const VecX& F, int j) { return std::abs(F(j)) / (j >= 3 && j < 6 ? 100.0 : 1.0); }

double scaled_norm(const VecX& F, const std::vector<int>& idx) {
  double x = 0.0;
  for (int j : idx) x = std::max(x, scaled(F, j));
  return x;
}

// The platform's pose in words, for messages.
std::string pose_text(const VecX& q, const VecX& v) {
  const RigidMotion pm = FloatingPlatform::unpack(q, v);
  const Vec3 e = euler_from_rotation(pm.orientation) * (180.0 / kPi);
  char pose[160];
  std::snprintf(pose, sizeof pose, "surge %.3f m, sway %.3f m, heave %.3f m, roll %.3f, pitch %.3f, yaw %.3f deg",
                pm.position_m.x(), pm.position_m.y(), pm.position_m.z(), e.x(), e.y(), e.z());
  return pose;
}

// The angle [rad] of the rotation between the platform orientations of q and q0.
double turn_between(const VecX& q, const VecX& q0, const VecX& v) {
  const Mat3 R = FloatingPlatform::unpack(q, v).orientation, R0 = FloatingPlatform::unpack(q0, v).orientation;
  return vector_from_rotation(R * R0.transpose()).norm();
}

struct NewtonOutcome {
  bool converged = false;
  double initial_residual = 0.0;  ///< scaled, at the start pose
  std::string why;                ///< when not converged
};

// Newton iterations K dq = F on the free DOFs from r.q at the platform's present load fraction.
NewtonOutcome newton(FloatingPlatform& p, const std::vector<int>& idx, const VecX& v0, int max_iterations,
                     EquilibriumResult& r) {
  const int m = static_cast<int>(idx.size());
  MatX M, C, K;
  VecX dq_full = VecX::Zero(p.n_vel()), q_try;
  VecX F = rest_forces(p, r.q, v0, M);
  double res = scaled_norm(F, idx);
  const double res0 = res;
  // Converged at 1 N (and 100 N m): far below any load that moves a platform or a tower; or when the
  // Newton step itself is below 1 mm in translation, 1e-4 rad (0.006 deg) in rotation and 0.1 mm of
  // tower modal amplitude: the loads of an operating rotor (iterated BEM, averaged over three
  // azimuths) carry a small noise, tens of N on a 10 MW rotor, that no position can cancel and that
  // the line search cannot follow (on a soft surge or yaw mooring it means a fraction of a mm).
  auto step_small = [&](const VecX& d) {
    for (int i = 0; i < m; ++i) {
      const int j = idx[static_cast<std::size_t>(i)];
      if (std::abs(d(i)) >= (j < 3 ? 1e-3 : 1e-4)) return false;
    }
    return true;
  };
  int it = 0;
  for (; it < max_iterations && res > 1.0; ++it) {
    p.tangent(0.0, r.q, v0, C, K);
    MatX Kr(m, m);
    VecX Fr(m);
    for (int i = 0; i < m; ++i) {
      Fr(i) = F(idx[static_cast<std::size_t>(i)]);
      for (int j = 0; j < m; ++j) Kr(i, j) = K(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
    }
    const VecX d = Kr.partialPivLu().solve(Fr);
    if (!d.allFinite())
      throw NumericalError("static equilibrium: singular stiffness (a free DOF without restoring: give it a mooring "
                           "or freeze it)");
    if (step_small(d)) {
      dq_full.setZero();
      for (int i = 0; i < m; ++i) dq_full(idx[static_cast<std::size_t>(i)]) = d(i);
      p.increment_pos(q_try, r.q, dq_full);
      r.q = q_try;
      r.residual = scaled_norm(rest_forces(p, r.q, v0, M), idx);
      r.iterations += it + 1;
      return {true, res0, {}};
    }
    // Backtracking: the first of the steps 1, 1/2, 1/4, ... that cuts the residual by a tenth; else
    // the one that reduced it most (Newton overshooting a kink of the loads, e.g. a pontoon on the
    // waterline, would otherwise swing from side to side); else the smallest. A trial pose where a
    // load cannot be evaluated (a mooring line stretched past its limit or its fairlead below the
    // anchor, after a long step on a soft stiffness) is a rejected step, halved like the others.
    double step = 1.0;
    bool accepted = false;
    VecX q_best, F_best;
    double res_best = res;
    std::string last_failure;
    for (int h = 0; h < 12 && !accepted; ++h, step *= 0.5) {
      dq_full.setZero();
      for (int i = 0; i < m; ++i) dq_full(idx[static_cast<std::size_t>(i)]) = step * d(i);
      p.increment_pos(q_try, r.q, dq_full);
      VecX F_try;
      try {
        F_try = rest_forces(p, q_try, v0, M);
      } catch (const NumericalError& e) {
        last_failure = e.what();
        continue;
      }
      const double res_try = scaled_norm(F_try, idx);
      if (res_try < 0.9 * res) {
        r.q = q_try;
        F = F_try;
        res = res_try;
        accepted = true;
      } else if (res_try < res_best || (h == 11 && q_best.size() == 0)) {
        q_best = q_try;
        F_best = F_try;
        res_best = res_try;
      }
    }
    if (!accepted) {
      if (q_best.size() == 0) {  // every trial pose failed to evaluate
        r.iterations += it + 1;
        r.residual = res;
        return {false, res0, "could not step from " + pose_text(r.q, v0) + ": every shorter step (down to 1/2048 of " +
                                 "Newton's) leaves a load that cannot be evaluated: " + last_failure};
      }
      r.q = q_best;
      F = F_best;
      res = res_best;
    }
  }
  r.iterations += it;
  r.residual = res;
  if (res <= 1.0) return {true, res0, {}};
  // Where it is stuck: the DOF with the largest residual, and the pose.
  static const char* kNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  int worst = idx[0];
  for (int j : idx)
    if (scaled(F, j) > scaled(F, worst)) worst = j;
  const std::string dof = worst < 6 ? kNames[worst] : "tower mode " + std::to_string(worst - 5);
  return {false, res0, "did not converge in " + std::to_string(max_iterations) + " iterations (residual " +
                     std::to_string(res) + " N, largest in " + dof + (worst >= 3 && worst < 6 ? " [N m / 100 m]" : "") +
                     ", at " + pose_text(r.q, v0) + ")"};
}

// Load continuation: at most this rotation of the platform per load increment, and the smallest
// increment tried before giving up.
constexpr double kMaxTurnPerIncrement_rad = 3.0 * kPi / 180.0;
constexpr double kMinLoadIncrement = 1.0 / 32.0;
// An intermediate increment is a stepping stone: a few iterations that cut its residual a
// hundredfold put the next one on the branch (the full loads are then solved to convergence).
constexpr int kIncrementIterations = 8;
constexpr double kIncrementReduction = 1e-2;
// The full loads from a stepping stone: converged, in at most this many iterations.
constexpr int kLastIncrementIterations = 25;

}  // namespace

EquilibriumResult static_equilibrium(FloatingPlatform& p, const VecX& q0, const VecX& v0, int max_iterations) {
  const std::vector<int> idx = equilibrium_dofs(p);
  EquilibriumResult r;
  r.q = q0;
  if (idx.empty()) return r;
  p.set_still_water(true);
  struct Restore {  // the platform leaves in its running state whatever happens
    FloatingPlatform& p;
    ~Restore() {
      p.set_static_load_fraction(1.0);
      p.set_still_water(false);
    }
  } restore{p};

  // Are there mean environmental loads (rotor, windage, current) at all? Without, one Newton solve.
  MatX M;
  p.set_static_load_fraction(0.0);
  const VecX F0 = rest_forces(p, q0, v0, M);
  p.set_static_load_fraction(1.0);
  const VecX F1 = rest_forces(p, q0, v0, M);
  if (scaled_norm(F1 - F0, idx) <= 1.0) {
    const NewtonOutcome o = newton(p, idx, v0, max_iterations, r);
    if (!o.converged) throw NumericalError("static equilibrium " + o.why);
    return r;
  }

  // Load continuation: the equilibrium without the environmental loads first, then the loads added
  // in increments, each solve starting from the last one, an increment halved when its solve does
  // not come near the branch (kIncrementReduction; the full load: converged) or turns the platform
  // by more than 3 deg. It follows the loaded equilibrium from the
  // unloaded one: a full-load Newton step from the unloaded pose can land on another root of the
  // hydrostatics (a hull with little freeboard, pitched by the thrust past a column top, swings to
  // an upwind pose with that column under water), and where the loads have no equilibrium (the
  // thrust pitches a column top to the waterline and the waterplane collapses) it says how much of
  // them the platform carries.
  p.set_static_load_fraction(0.0);
  NewtonOutcome o = newton(p, idx, v0, max_iterations, r);
  if (!o.converged) throw NumericalError("static equilibrium without the wind, rotor and current loads " + o.why);
  double done = 0.0, increment = 1.0;
  while (done < 1.0) {
    const double target = std::min(1.0, done + increment);
    const bool last = target >= 1.0;
    EquilibriumResult trial = r;
    p.set_static_load_fraction(target);
    o = newton(p, idx, v0, std::min(max_iterations, last ? kLastIncrementIterations : kIncrementIterations), trial);
    const double turn = turn_between(trial.q, r.q, v0);
    const bool near = o.converged || (!last && trial.residual <= kIncrementReduction * o.initial_residual);
    if (near && turn <= kMaxTurnPerIncrement_rad) {
      r = trial;
      done = target;
      increment = std::min(1.0, 2.0 * increment);
      continue;
    }
    r.iterations = trial.iterations;
    increment *= 0.5;
    if (increment < kMinLoadIncrement) {
      char pct[64];
      std::snprintf(pct, sizeof pct, "%.0f %%", 100.0 * done);
      throw NumericalError(
          "static equilibrium: not found under the full mean wind, rotor and current loads; from the unloaded pose, "
          "the last found carries " +
          std::string(pct) + " of them, at " + pose_text(r.q, v0) + "; beyond it the solve " +
          (near ? "turns the platform by " + std::to_string(turn * 180.0 / kPi) + " deg (another root)"
                       : o.why));
    }
  }
  return r;
}

}  // namespace fowt::analysis
