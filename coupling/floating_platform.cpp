#include "coupling/floating_platform.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/rotation.hpp"

namespace fowt::coupling {

FloatingPlatform::FloatingPlatform(structure::RigidBody body, std::shared_ptr<const hydro::Hull> hull,
                                   hydro::WaveField waves, std::shared_ptr<const hydro::WaveKinematicsCache> cache,
                                   hydro::CurrentProfile current, std::unique_ptr<mooring::MooringModel> mooring,
                                   AdditionalLoads extra, Ramp ramp, std::array<bool, 6> free_dofs)
    : body_(std::move(body)),
      hull_(std::move(hull)),
      waves_(std::move(waves)),
      cache_(std::move(cache)),
      current_(current),
      mooring_(std::move(mooring)),
      extra_(extra),
      ramp_(ramp),
      free_(free_dofs) {
  if (hull_) snap_.hull = hull_->make_output();
}

VecX FloatingPlatform::pack_position(const Vec3& x_m, const Mat3& R) {
  VecX q(7);
  const Eigen::Quaterniond quat(R);
  q << x_m, quat.w(), quat.x(), quat.y(), quat.z();
  return q;
}

void FloatingPlatform::attach_tower(std::shared_ptr<const TowerCoupling> tower) {
  tower_ = std::move(tower);
  const int n = n_tower();
  snap_.tower.eta = VecX::Zero(n);
  snap_.tower.eta_dot = VecX::Zero(n);
}

void FloatingPlatform::attach_rotor(std::shared_ptr<RotorCoupling> rotor) {
  if (!tower_) throw Error("a rotor needs a tower to stand on (give a tower section, possibly with no modes)");
  rotor_ = std::move(rotor);
  snap_.rotor.aero = rotor_->rotor().make_output();
}

void FloatingPlatform::attach_flooding(std::shared_ptr<FloodingCoupling> flooding) {
  flooding_ = std::move(flooding);
  outside_ = [this](double x, double y, double t) { return outside_level(x, y, t); };
}

double FloatingPlatform::outside_level(double x_m, double y_m, double t_s) const {
  const double level = hull_ ? hull_->environment().mean_level_m : 0.0;
  if (still_water_ || waves_.still()) return level;
  return level + ramp_.value(t_s) * waves_.elevation(t_s, x_m, y_m);
}

void FloatingPlatform::attach_windage(std::shared_ptr<const aero::Windage> windage,
                                      std::shared_ptr<const aero::WindField> wind, double waterline_z_m) {
  windage_ = std::move(windage);
  windage_wind_ = std::move(wind);
  windage_waterline_z_m_ = waterline_z_m;
}

namespace {
Eigen::Quaterniond quat_of(const VecX& q) { return Eigen::Quaterniond(q(3), q(4), q(5), q(6)).normalized(); }
}  // namespace

RigidMotion FloatingPlatform::unpack(const VecX& q, const VecX& v) {
  RigidMotion m;
  m.position_m = q.head<3>();
  m.orientation = quat_of(q).toRotationMatrix();
  m.velocity_ms = v.head<3>();
  m.omega_rads = v.segment<3>(3);
  return m;
}

void FloatingPlatform::increment_pos(VecX& q1, const VecX& q0, const VecX& dq) const {
  const int n = n_tower() + n_rotor();  // additive coordinates after the pose
  q1.resize(7 + n);
  q1.tail(n) = q0.tail(n) + dq.tail(n);
  q1.head<3>() = q0.head<3>() + dq.head<3>();
  // Rotation increments are global-frame rotation vectors: R1 = exp([dtheta]) R0.
  const Vec3 dth = dq.segment<3>(3);
  const double ang = dth.norm();
  const Eigen::Quaterniond dqt =
      ang > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(ang, dth / ang)) : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond r1 = (dqt * quat_of(q0)).normalized();
  q1(3) = r1.w();
  q1(4) = r1.x();
  q1(5) = r1.y();
  q1(6) = r1.z();
}

VecX FloatingPlatform::difference_pos(const VecX& q1, const VecX& q0) const {
  const int n = n_tower() + n_rotor();
  VecX d(6 + n);
  d.tail(n) = q1.tail(n) - q0.tail(n);
  d.head<3>() = q1.head<3>() - q0.head<3>();
  const Mat3 dR = quat_of(q1).toRotationMatrix() * quat_of(q0).toRotationMatrix().transpose();
  d.segment<3>(3) = vector_from_rotation(dR);
  return d;
}

void FloatingPlatform::position_rate(const VecX& q, const VecX& v, VecX& qdot) const {
  const int n = n_tower() + n_rotor();
  qdot.resize(7 + n);
  qdot.tail(n) = v.tail(n);
  qdot.head<3>() = v.head<3>();
  // Global angular velocity: dq/dt = 1/2 [0, w] (x) q.
  const Eigen::Quaterniond w(0.0, v(3), v(4), v(5));
  const Eigen::Quaterniond qq(q(3), q(4), q(5), q(6));
  const Eigen::Quaterniond d = w * qq;
  qdot(3) = 0.5 * d.w();
  qdot(4) = 0.5 * d.x();
  qdot(5) = 0.5 * d.y();
  qdot(6) = 0.5 * d.z();
}

void FloatingPlatform::normalise_pos(VecX& q) const {
  const Eigen::Quaterniond r = quat_of(q);
  q(3) = r.w();
  q(4) = r.x();
  q(5) = r.y();
  q(6) = r.z();
}

void FloatingPlatform::evaluate(double t_s, const VecX& q, const VecX& v, MatX& M, VecX& F) {
  PlatformSnapshot& s = snap_;
  s.t_s = t_s;
  s.ramp = still_water_ ? 0.0 : ramp_.value(t_s);
  s.body = unpack(q, v);
  const Mat3& R = s.body.orientation;

  const int nt = n_tower();
  const int nv = n_vel();
  Vec6 f = Vec6::Zero();
  M.setZero(nv, nv);
  M.topLeftCorner<6, 6>() = body_.mass_matrix(R);
  s.gravity = body_.gravity(R);
  f += to_vector(s.gravity) + to_vector(body_.inertial_bias(R, s.body.omega_rads));
  if (hull_) {
    // Calm (static equilibrium, linearisation): no waves, the full current.
    const hydro::WaveInput win = still_water_ ? hydro::WaveInput{} : hydro::WaveInput{&waves_, cache_.get()};
    const double lf = static_load_fraction();
    hull_->evaluate(t_s, s.body, win, current_, still_water_ ? std::sqrt(lf) : s.ramp, s.hull);
    f += to_vector(s.hull.total);
    M.topLeftCorner<6, 6>() += s.hull.added_mass;
  }
  if (mooring_) {
    s.mooring = mooring_->loads(t_s, s.body);
    f += to_vector(s.mooring);
  }
  if (drift_ && !still_water_) {  // second order in the wave amplitude: the ramp squared
    const Vec6 d = s.ramp * s.ramp * drift_->loads(t_s);
    s.drift = wrench_from_vector(d);
    f += d;
  }
  if (flooding_) {
    Mat6 Mw = Mat6::Zero();
    flooding_->add_loads(s.body, Mw, f, s.flooding);
    M.topLeftCorner<6, 6>() += Mw;
  }
  Vec6 dx;
  dx << s.body.position_m - x0_, vector_from_rotation(R * R0_.transpose());
  const Vec6 vv = v.head<6>();
  const Vec6 extra = extra_.preload - extra_.stiffness * dx - extra_.damping * vv -
                     extra_.quadratic_damping * vv.cwiseAbs().cwiseProduct(vv);
  s.additional = wrench_from_vector(extra);
  f += extra;
  // --- Windage: wind drag on the above-water hull and topsides (issue #10). Not ramped, as the
  // rotor's loads are not; applied in still water too (the static equilibrium feels the mean wind).
  if (windage_) {
    s.windage = windage_->loads(t_s, s.body, windage_wind_.get(), windage_waterline_z_m_);
    if (static_load_fraction() != 1.0) s.windage = static_load_fraction() * s.windage;
    f += to_vector(s.windage);
  }
  // --- end windage
  F.setZero(nv);
  F.head<6>() = f;
  if (tower_) {
    tower_->add_mass(R, M, 6);
    tower_->add_forces(s.body, q.segment(7, nt), v.segment(6, nt), F, 6, s.tower);
  }
  if (rotor_) {
    const int ip = rotor_pos_index(), iv = rotor_vel_index();
    rotor_->add_mass(R, *tower_, M, 6, iv);
    const double lf = static_load_fraction();
    VecX F_without_rotor;
    if (lf != 1.0) F_without_rotor = F;
    rotor_->add_forces(t_s, s.body, *tower_, q.segment(7, nt), v.segment(6, nt), q(ip), v(iv), F, 6, iv, s.rotor);
    if (lf != 1.0) F = F_without_rotor + lf * (F - F_without_rotor);
  }
}

void FloatingPlatform::begin_run(double t0_s, const VecX& q, const VecX& v) {
  ended_ = false;
  if (flooding_) flooding_->start(t0_s, unpack(q, v), outside_);
}

void FloatingPlatform::accept_step(double t_s, const VecX& q, const VecX& v) {
  if (mooring_) mooring_->accept(t_s, unpack(q, v));
  if (flooding_) ended_ = flooding_->accept(t_s, unpack(q, v), outside_, snap_.flooding) || ended_;
  // The rotor's unsteady aerodynamic states, from the step's last evaluation (at t_s; its state is
  // that of the last Newton iterate, within the Newton tolerance of (q, v)).
  if (rotor_) rotor_->accept(snap_.rotor);
}

LinearContribution FloatingPlatform::linearise(const RigidMotion& pose) {
  LinearContribution lc = body_.linearise(pose.orientation);
  if (hull_) lc += hull_->linearise(pose);
  if (mooring_) lc += mooring_->linearise(pose);
  if (flooding_) {
    Mat6 Mw = Mat6::Zero();
    Vec6 fw = Vec6::Zero();
    FloodingSnapshot fs;
    flooding_->add_loads(pose, Mw, fw, fs);
    lc.mass += Mw;
    flooding_->add_stiffness(pose, lc.stiffness);
  }
  lc.stiffness += extra_.stiffness;
  lc.damping += extra_.damping;
  return lc;
}

void FloatingPlatform::tangent(double t_s, const VecX& q, const VecX& v, MatX& C, MatX& K) {
  (void)t_s;
  const RigidMotion pose = unpack(q, v);
  LinearContribution lc = body_.linearise(pose.orientation);
  if (hull_) {
    const LinearContribution h = hull_->linearise(pose);
    lc.stiffness += h.stiffness;
    lc.damping += h.damping;
  }
  if (mooring_) lc.stiffness += mooring_->linearise(pose).stiffness;
  if (flooding_) flooding_->add_stiffness(pose, lc.stiffness);
  lc.stiffness += extra_.stiffness;
  lc.damping += extra_.damping;
  // Quadratic damping linearised at the current velocity: d(Bq |v| v)/dv = 2 Bq |v|.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) lc.damping(i, j) += 2.0 * extra_.quadratic_damping(i, j) * std::abs(v(j));
  const int nt = n_tower();
  C.setZero(n_vel(), n_vel());
  K.setZero(n_vel(), n_vel());
  C.topLeftCorner<6, 6>() = lc.damping;
  K.topLeftCorner<6, 6>() = lc.stiffness;
  if (tower_) tower_->add_tangent(pose.orientation, q.segment(7, nt), C, K, 6);
  // The shaft brake is stiff (regularised Coulomb friction): its damping goes into the Jacobian.
  if (rotor_) C(rotor_vel_index(), rotor_vel_index()) += rotor_->brake_damping(v(rotor_vel_index()));
  // The rotor's aerodynamic derivatives are left out of the Newton Jacobian (they are soft beside
  // the inertia on these DOFs; Newton converges without them); the linear analysis takes them from
  // RotorAero::linearise.
}

}  // namespace fowt::coupling
