#include "coupling/elastic_blades.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/error.hpp"

namespace fowt::coupling {

namespace {

// Linear interpolation of a node quantity at the distance s from the root: the model's nodes (at
// r_j) and the tip (at L), the root (0) at `root`.
double at_span(const structure::BladeModalModel& m, double s, double root, const std::function<double(int)>& f) {
  const int n = m.n_nodes();
  double r0 = 0.0, f0 = root;
  for (int j = 0; j <= n; ++j) {
    const double r1 = j < n ? m.node_radius_m(j) : m.length_m(), f1 = f(j);
    if (s <= r1 || j == n) {
      if (r1 <= r0) return f1;
      const double w = std::clamp((s - r0) / (r1 - r0), 0.0, 1.0);
      return f0 + w * (f1 - f0);
    }
    r0 = r1;
    f0 = f1;
  }
  return f0;
}

}  // namespace

ElasticBlades::ElasticBlades(const ElasticBladesDefinition& def, const aero::RotorDefinition& rotor, double gravity_ms2)
    : model_(structure::BladeModalModel::create(def.modal)),
      n_blades_(rotor.n_blades),
      precone_rad_(rotor.precone_rad),
      g_(gravity_ms2) {
  if (n_blades_ > 3) throw InputError("rotor.blades: elastic blades for at most 3 blades");
  const auto& nodes = rotor.blade.nodes;
  const double L_aero = nodes.back().span_m;  // the BEM blade's span, root to tip
  if (std::abs(L_aero - model_.length_m()) > 0.01 * model_.length_m())
    throw InputError("rotor.blades: the elastic blade (" + def.modal.source + ") is " + std::to_string(model_.length_m()) +
                     " m long (tip radius - hub radius), the aerodynamic blade " + std::to_string(L_aero) +
                     " m; expected the same within 1 %");
  const int n = model_.n_nodes();
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = a, br = a;
    for (int j = 0; j <= n; ++j) {
      const double r = j < n ? model_.node_radius_m(j) : model_.length_m();
      const Eigen::Vector2d u(model_.shape_x(i, j), model_.shape_y(i, j));
      const double m = model_.node_mass_kg(j);
      a += m * u;
      b += m * (model_.hub_radius_m() + r) * u;
      br += m * r * u;
    }
    A_[static_cast<std::size_t>(i)] = a;
    B_[static_cast<std::size_t>(i)] = b;
    Br_[static_cast<std::size_t>(i)] = br;
  }
  n_aero_ = static_cast<int>(nodes.size());
  shape_a_.resize(nodes.size());
  slope_a_.resize(nodes.size());
  weight_a_.assign(nodes.size(), 0.0);
  for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {  // RotorAero's trapezoidal weights
    const double h = nodes[j + 1].span_m - nodes[j].span_m;
    weight_a_[j] += 0.5 * h;
    weight_a_[j + 1] += 0.5 * h;
  }
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const double s = nodes[j].span_m;
    for (int i = 0; i < 3; ++i) {
      shape_a_[j][static_cast<std::size_t>(i)] = {at_span(model_, s, 0.0, [&](int k) { return model_.shape_x(i, k); }),
                                                  at_span(model_, s, 0.0, [&](int k) { return model_.shape_y(i, k); })};
      slope_a_[j][static_cast<std::size_t>(i)] = {at_span(model_, s, 0.0, [&](int k) { return model_.slope_x(i, k); }),
                                                  at_span(model_, s, 0.0, [&](int k) { return model_.slope_y(i, k); })};
    }
  }
}

aero::BladeDeflection ElasticBlades::make_deflection() const {
  aero::BladeDeflection d;
  d.n_blades = n_blades_;
  d.n_nodes = n_aero_;
  d.nodes.assign(static_cast<std::size_t>(n_blades_ * n_aero_), aero::BladeNodeDeflection{});
  return d;
}

ElasticBladeTerms ElasticBlades::make_terms() const {
  ElasticBladeTerms t;
  const int n = n_dofs();
  t.M_bb = MatX::Zero(n, n);  // constant: every blade's M, once
  for (int k = 0; k < n_blades_; ++k) t.M_bb.block<3, 3>(3 * k, 3 * k) = model_.mass();
  t.S.setZero(3, n);
  t.H.setZero(3, n);
  t.F_b = VecX::Zero(n);
  return t;
}

// The blade frame of rotor_aero.cpp (blade_frame, at the blade's azimuth and the precone) and the
// pitched structural axes.
ElasticBlades::Frame ElasticBlades::frame(const aero::RotorKinematics& kin, int k) const {
  const Mat3& S = kin.shaft_orientation;
  const Vec3 xs = S.col(0), ys = S.col(1), zs = S.col(2);
  const double psi = kin.azimuth_rad + 2.0 * kPi * k / n_blades_;
  const Vec3 e_r = std::cos(psi) * zs - std::sin(psi) * ys;
  const double cb = std::cos(precone_rad_), sb = std::sin(precone_rad_);
  Frame f;
  f.e_s = cb * e_r + sb * xs;
  f.e_n = cb * xs - sb * e_r;
  f.e_t = xs.cross(e_r);
  const double p = kin.pitch_rad[static_cast<std::size_t>(k)], c = std::cos(p), s = std::sin(p);
  f.x_b = c * f.e_n + s * f.e_t;
  f.y_b = s * f.e_n - c * f.e_t;
  return f;
}

void ElasticBlades::deflect(const aero::RotorKinematics& kin, const Eigen::Ref<const VecX>& q,
                            const Eigen::Ref<const VecX>& v, aero::BladeDeflection& d) const {
  for (int k = 0; k < n_blades_; ++k) {
    const double p = kin.pitch_rad[static_cast<std::size_t>(k)], c = std::cos(p), s = std::sin(p);
    const Vec3 qk = q.segment<3>(3 * k), vk = v.segment<3>(3 * k);
    for (int j = 0; j < n_aero_; ++j) {
      double X = 0.0, Y = 0.0, Xd = 0.0, Yd = 0.0, dX = 0.0, dY = 0.0;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector2d& u = shape_a_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
        const Eigen::Vector2d& du = slope_a_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
        X += qk(i) * u.x();
        Y += qk(i) * u.y();
        Xd += vk(i) * u.x();
        Yd += vk(i) * u.y();
        dX += qk(i) * du.x();
        dY += qk(i) * du.y();
      }
      aero::BladeNodeDeflection& o = d.node(k, j);
      o.d_n_m = c * X + s * Y;
      o.d_t_m = s * X - c * Y;
      o.v_n_ms = c * Xd + s * Yd;
      o.v_t_ms = s * Xd - c * Yd;
      o.slope_n = c * dX + s * dY;
    }
  }
}

Mat3 ElasticBlades::stiffness(const aero::RotorKinematics& kin, int k) const {
  const Frame f = frame(kin, k);
  const Vec3 g(0.0, 0.0, -g_);
  return model_.stiffness_at(kin.rotor_speed_rads, kin.pitch_rad[static_cast<std::size_t>(k)]) +
         model_.axial_stiffness(g.dot(f.e_s));
}

void ElasticBlades::evaluate(const aero::RotorKinematics& kin, const aero::RotorAeroOutput& aero,
                             const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& v, ElasticBladeTerms& t,
                             ElasticBladeSnapshot& snap) const {
  const Vec3 xs = kin.shaft_orientation.col(0);
  const double W = kin.rotor_speed_rads, sb = std::sin(precone_rad_);
  const Vec3 Wv = W * xs, g(0.0, 0.0, -g_);
  const int n = model_.n_nodes();
  t.on_hub = Wrench{};
  snap.n_blades = n_blades_;
  for (int k = 0; k < n_blades_; ++k) {
    const std::size_t K = static_cast<std::size_t>(k);
    const Frame f = frame(kin, k);
    const double p = kin.pitch_rad[K], c = std::cos(p), s = std::sin(p);
    const Vec3 qk = q.segment<3>(3 * k), vk = v.segment<3>(3 * k);
    const int o = 3 * k;
    // Generalised aerodynamic force: the element loads on the shapes at the BEM's nodes.
    Vec3 Q = Vec3::Zero();
    for (int j = 0; j < n_aero_; ++j) {
      const aero::BladeNodeOutput& e = aero.node(k, j);
      const double w = weight_a_[static_cast<std::size_t>(j)];
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector2d& u = shape_a_[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
        Q(i) += w * (e.fn_Nm * (c * u.x() + s * u.y()) + e.ft_Nm * (s * u.x() - c * u.y()));
      }
    }
    Vec3 Sq = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      const std::size_t I = static_cast<std::size_t>(i);
      const Vec3 S = A_[I].x() * f.x_b + A_[I].y() * f.y_b;
      const Vec3 P = B_[I].x() * f.x_b + B_[I].y() * f.y_b;
      const Vec3 H = f.e_s.cross(P);
      const Vec3 G = -sb * P - f.e_s * xs.dot(P);
      t.S.col(o + i) = S;
      t.H.col(o + i) = H;
      Q(i) += g.dot(S) - W * W * sb * xs.dot(P);  // gravity; the centrifugal force of the coned blade
      t.on_hub.force_N -= 2.0 * Wv.cross(S) * vk(i) + Wv.cross(Wv.cross(S)) * qk(i);
      t.on_hub.moment_Nm -= Wv.cross(H) * vk(i) + W * G * vk(i) + W * W * xs.cross(G) * qk(i);
      Sq += S * qk(i);
    }
    t.on_hub.moment_Nm += Sq.cross(g);
    const Mat3 Keff = model_.stiffness_at(W, p) + model_.axial_stiffness(g.dot(f.e_s));
    t.F_b.segment<3>(o) = Q - model_.damping() * vk - Keff * qk;

    // Outputs: tip deflection in the coned frame, root moments by force summation.
    const std::array<double, 2> tip = model_.tip_deflection(qk);
    snap.q[K] = qk;
    snap.qdot[K] = vk;
    snap.oop_tip_m[K] = c * tip[0] + s * tip[1];
    snap.ip_tip_m[K] = c * tip[1] - s * tip[0];
    Vec3 m_root = Vec3::Zero();
    for (int j = 0; j <= n; ++j) {
      const double r = j < n ? model_.node_radius_m(j) : model_.length_m();
      double X = 0.0, Y = 0.0;
      for (int i = 0; i < 3; ++i) {
        X += qk(i) * model_.shape_x(i, j);
        Y += qk(i) * model_.shape_y(i, j);
      }
      const Vec3 arm = r * f.e_s + X * f.x_b + Y * f.y_b;              // from the root
      const Vec3 x = model_.hub_radius_m() * f.e_s + arm;               // from the apex
      const Vec3 a_cf = W * W * (x - x.dot(xs) * xs);                   // centrifugal acceleration
      m_root += arm.cross(model_.node_mass_kg(j) * (g + a_cf));
    }
    snap.root_myc_Nm[K] = aero.root_oop_moment_Nm[K] - m_root.dot(f.e_t);
    snap.root_mxc_Nm[K] = aero.root_ip_moment_Nm[K] + m_root.dot(f.e_n);
    for (int i = 0; i < 3; ++i) {
      const std::size_t I = static_cast<std::size_t>(i);
      const Vec3 mom = -f.e_s.cross(Br_[I].x() * f.x_b + Br_[I].y() * f.y_b);  // -sum m r e_s x u_i
      snap.myc_per_qdd[K](i) = -mom.dot(f.e_t);
      snap.mxc_per_qdd[K](i) = mom.dot(f.e_n);
    }
  }
}

}  // namespace fowt::coupling
