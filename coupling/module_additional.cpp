#include "coupling/module_additional.hpp"

#include <cmath>

#include "core/rotation.hpp"
#include "coupling/floating_platform.hpp"

namespace fowt::coupling {

void AdditionalLoadsModule::evaluate(const LoadState& s, MatX& M, VecX& F, PlatformSnapshot& out) {
  (void)M;
  // Displacement from the undisplaced pose (origin, upright).
  Vec6 dx;
  dx << s.body.position_m - x0_, vector_from_rotation(s.body.orientation * R0_.transpose());
  const Vec6 vv = s.v.head<6>();
  const Vec6 extra = loads_.preload - loads_.stiffness * dx - loads_.damping * vv -
                     loads_.quadratic_damping * vv.cwiseAbs().cwiseProduct(vv);
  out.additional = wrench_from_vector(extra);
  F.head<6>() += extra;
}

void AdditionalLoadsModule::add_tangent(const LoadState& s, MatX& C, MatX& K) const {
  K.topLeftCorner<6, 6>() += loads_.stiffness;
  C.topLeftCorner<6, 6>() += loads_.damping;
  // Quadratic damping linearised at the current velocity: d(Bq |v| v)/dv = 2 Bq |v|.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) C(i, j) += 2.0 * loads_.quadratic_damping(i, j) * std::abs(s.v(j));
}

void AdditionalLoadsModule::add_linearisation(const RigidMotion& pose, LinearContribution& lc) {
  (void)pose;
  lc.stiffness += loads_.stiffness;
  lc.damping += loads_.damping;
}

}  // namespace fowt::coupling
