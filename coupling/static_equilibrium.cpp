#include "coupling/static_equilibrium.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/LU>

#include "core/error.hpp"
#include "core/rotation.hpp"

namespace fowt::coupling {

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

}  // namespace

EquilibriumResult static_equilibrium(FloatingPlatform& p, const VecX& q0, const VecX& v0, int max_iterations) {
  p.set_still_water(true);
  const std::vector<int> idx = equilibrium_dofs(p);
  const int m = static_cast<int>(idx.size());
  EquilibriumResult r;
  r.q = q0;
  if (m == 0) {
    p.set_still_water(false);
    return r;
  }
  MatX M, C, K;
  VecX dq_full = VecX::Zero(p.n_vel()), q_try;
  // |F_j| with moments in N m / 100 m, and the largest of it over the free DOFs.
  auto scaled = [](const VecX& F, int j) { return std::abs(F(j)) / (j >= 3 && j < 6 ? 100.0 : 1.0); };
  auto norm = [&](const VecX& F) {
    double x = 0.0;
    for (int i = 0; i < m; ++i) x = std::max(x, scaled(F, idx[static_cast<std::size_t>(i)]));
    return x;
  };
  VecX F = rest_forces(p, r.q, v0, M);
  double res = norm(F);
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
  bool step_converged = false;
  for (r.iterations = 0; r.iterations < max_iterations && res > 1.0 && !step_converged; ++r.iterations) {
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
      F = rest_forces(p, r.q, v0, M);
      res = norm(F);
      step_converged = true;
      break;
    }
    // Backtracking: the first of the steps 1, 1/2, 1/4, ... that cuts the residual by a tenth; else
    // the one that reduced it most (Newton overshooting a kink of the loads, e.g. a pontoon on the
    // waterline, would otherwise swing from side to side); else the smallest.
    double step = 1.0;
    bool accepted = false;
    VecX q_best, F_best;
    double res_best = res;
    for (int h = 0; h < 12 && !accepted; ++h, step *= 0.5) {
      dq_full.setZero();
      for (int i = 0; i < m; ++i) dq_full(idx[static_cast<std::size_t>(i)]) = step * d(i);
      p.increment_pos(q_try, r.q, dq_full);
      const VecX F_try = rest_forces(p, q_try, v0, M);
      const double res_try = norm(F_try);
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
      r.q = q_best;
      F = F_best;
      res = res_best;
    }
  }
  p.set_still_water(false);
  r.residual = res;
  if (res > 1.0 && !step_converged) {
    // Where it is stuck: the DOF with the largest residual, and the pose.
    static const char* kNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    int worst = idx[0];
    for (int j : idx)
      if (scaled(F, j) > scaled(F, worst)) worst = j;
    const std::string dof = worst < 6 ? kNames[worst] : "tower mode " + std::to_string(worst - 5);
    const RigidMotion pm = FloatingPlatform::unpack(r.q, v0);
    const Vec3 e = euler_from_rotation(pm.orientation) * (180.0 / kPi);
    char pose[160];
    std::snprintf(pose, sizeof pose, "surge %.3f m, sway %.3f m, heave %.3f m, roll %.3f, pitch %.3f, yaw %.3f deg",
                  pm.position_m.x(), pm.position_m.y(), pm.position_m.z(), e.x(), e.y(), e.z());
    throw NumericalError("static equilibrium did not converge in " + std::to_string(max_iterations) +
                         " iterations (residual " + std::to_string(res) + " N, largest in " + dof +
                         (worst >= 3 && worst < 6 ? " [N m / 100 m]" : "") + ", at " + pose + ")");
  }
  return r;
}

}  // namespace fowt::coupling
