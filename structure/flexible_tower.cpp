#include "structure/flexible_tower.hpp"
#include "core/rotation.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace fowt::structure {

namespace {

// Centripetal/gyroscopic terms of a rigid 6x6 mass about a point with angular rate w:
// [m w x (w x c); w x (I w)], c and I from the 6x6 blocks (M(3:6,0:3) = m [c]x).
Vec6 rigid_bias(const Mat6& M, const Vec3& w) {
  const Mat3 mcx = M.block<3, 3>(3, 0);
  const Vec3 mc(mcx(2, 1), mcx(0, 2), mcx(1, 0));
  Vec6 b;
  b << w.cross(w.cross(mc)), w.cross(M.block<3, 3>(3, 3) * w);
  return b;
}

}  // namespace

FlexibleTower FlexibleTower::create(const FlexibleTowerInput& in) {
  ErrorList errs;
  const std::string& src = in.beam.source;
  if (in.n_fore_aft < 0 || in.n_side_side < 0)
    errs.add(src + ": the numbers of fore-aft and side-side modes must be >= 0");
  const std::size_t n_req = static_cast<std::size_t>(std::max(0, in.n_fore_aft) + std::max(0, in.n_side_side));
  if (in.damping_ratio.size() != 1 && in.damping_ratio.size() != n_req)
    errs.add(src + ": damping_ratio: give one value or one per retained mode (" + std::to_string(n_req) + ")");
  for (double z : in.damping_ratio)
    errs.check(z >= 0.0 && z < 1.0, src, "damping_ratio", z, "a fraction of critical in [0, 1)");
  errs.throw_if_any();

  FlexibleTower t;
  t.beam_ = BeamModel::create(in.beam);
  t.base_ = in.base_m;
  const BeamModel& b = t.beam_;
  const int n_free = b.n_dof() - 6;
  const int n_search = std::min(n_free, static_cast<int>(6 * n_req) + 12);
  const ModalResult r = b.modes_fixed_base(n_search, true);

  std::vector<int> fa, ss;
  for (int i = 0; i < r.freq_hz.size(); ++i) {
    const ModeKind k = b.classify(r.shapes.col(i));
    if (k == ModeKind::bending_x && static_cast<int>(fa.size()) < in.n_fore_aft) fa.push_back(i);
    if (k == ModeKind::bending_y && static_cast<int>(ss.size()) < in.n_side_side) ss.push_back(i);
  }
  if (static_cast<int>(fa.size()) < in.n_fore_aft || static_cast<int>(ss.size()) < in.n_side_side)
    throw InputError(src + ": the beam mesh has only " + std::to_string(fa.size()) + " fore-aft and " +
                     std::to_string(ss.size()) + " side-side bending modes among its lowest " +
                     std::to_string(n_search) + "; refine the mesh (n_elements) or keep fewer modes");

  std::vector<std::pair<int, ModeKind>> keep;
  for (int i : fa) keep.emplace_back(i, ModeKind::bending_x);
  for (int i : ss) keep.emplace_back(i, ModeKind::bending_y);
  const int n = static_cast<int>(keep.size());
  t.Phi_ = MatX::Zero(b.n_dof(), n);
  t.m_.resize(n);
  t.k_.resize(n);
  t.c_.resize(n);
  const MatX& M = b.mass();
  for (int j = 0; j < n; ++j) {
    // Not a structured binding: clang 14 (the fuzz build, docs/fuzzing.md) cannot capture one in the lambda below.
    const auto i = keep[static_cast<std::size_t>(j)].first;
    const auto kind = keep[static_cast<std::size_t>(j)].second;
    const int comp = kind == ModeKind::bending_x ? 0 : 1;
    VecX phi = r.shapes.col(i);
    const double top = phi(b.top_dof(comp));
    if (std::abs(top) < 1e-12)
      throw NumericalError(src + ": a bending mode with no tower-top translation cannot be scaled to it");
    phi /= top;  // unit tower-top deflection: eta_j is that deflection [m]
    t.Phi_.col(j) = phi;
    const double w = r.omega_rads(i);
    const double zeta = in.damping_ratio.size() == 1 ? in.damping_ratio[0] : in.damping_ratio[static_cast<std::size_t>(j)];
    t.m_(j) = phi.dot(M * phi);
    t.k_(j) = t.m_(j) * w * w;
    t.c_(j) = 2.0 * zeta * w * t.m_(j);
    const int count = 1 + static_cast<int>(std::count_if(keep.begin(), keep.begin() + j,
                                                         [&](const auto& p) { return p.second == kind; }));
    t.modes_.push_back({(comp == 0 ? "FA" : "SS") + std::to_string(count), kind, r.freq_hz(i), zeta, t.m_(j)});
  }
  t.B_ = t.Phi_.bottomRows(n_free).transpose() * b.inertial_coupling();
  t.Mrig_ = b.rigid_mass_about_base();
  // The tip body's 6x6 about the top node (BeamModel::mass documents the same form).
  const TipBody& tip = b.tip();
  const Mat3 cx = skew(tip.cog_m);
  t.Mtip_.setZero();
  t.Mtip_.block<3, 3>(0, 0) = tip.mass_kg * Mat3::Identity();
  t.Mtip_.block<3, 3>(0, 3) = -tip.mass_kg * cx;
  t.Mtip_.block<3, 3>(3, 0) = tip.mass_kg * cx;
  t.Mtip_.block<3, 3>(3, 3) = tip.inertia_cog_kgm2 - tip.mass_kg * cx * cx;
  return t;
}

std::vector<RigidMass> FlexibleTower::rigid_masses() const {
  // Everything above the base as one rigid body: from its 6x6 about the base node,
  // m = M11, m [c]x = M21, I_base = M22 = I_cog - m [c]x [c]x.
  const double m = Mrig_(0, 0);
  const Mat3 mcx = Mrig_.block<3, 3>(3, 0);
  const Vec3 c = Vec3(mcx(2, 1), mcx(0, 2), mcx(1, 0)) / m;
  const Mat3 I_cog = Mrig_.block<3, 3>(3, 3) + m * skew(c) * skew(c);
  return {RigidMass{"tower and RNA", m, base_ + c, 0.5 * (I_cog + I_cog.transpose())}};
}

Vec6 FlexibleTower::node_deflection(int i, const VecX& eta) const { return Phi_.middleRows<6>(6 * i) * eta; }

Vec3 FlexibleTower::node_offset_m(int i) const {
  return Vec3(0.0, 0.0, beam_.node_z_m()[static_cast<std::size_t>(i)] - beam_.node_z_m().front());
}

VecX FlexibleTower::generalised_force(int i, const Wrench& w) const {
  Vec6 f;
  f << w.force_N, w.moment_Nm;
  return Phi_.middleRows<6>(6 * i).transpose() * f;
}

Wrench FlexibleTower::base_loads(const Vec3& g_b, const Vec6& a_b, const Vec3& w_b, const VecX& eta_dd,
                                 const VecX& eta, const Wrench& ext) const {
  Vec6 g6;
  g6 << g_b, Vec3::Zero();
  Vec6 w = Mrig_ * (g6 - a_b) - rigid_bias(Mrig_, w_b) - B_.transpose() * eta_dd;
  w.tail<3>() += deflection_first_moment(eta).cross(g_b);  // weight moment of the deflection (P-Delta)
  return Wrench{w.head<3>(), w.tail<3>()} + ext;
}

Wrench FlexibleTower::top_loads(const Vec3& g_b, const Vec6& a_b, const Vec3& w_b, const VecX& eta_dd,
                                const Wrench& ext) const {
  const Vec3 r = node_offset_m(top_node());
  const Vec6 d = node_deflection(top_node(), eta_dd);
  Vec6 a_top;
  a_top << a_b.head<3>() + a_b.tail<3>().cross(r) + w_b.cross(w_b.cross(r)) + d.head<3>(), a_b.tail<3>() + d.tail<3>();
  Vec6 g6;
  g6 << g_b, Vec3::Zero();
  const Vec6 w = Mtip_ * (g6 - a_top) - rigid_bias(Mtip_, w_b);
  return Wrench{w.head<3>(), w.tail<3>()} + ext;
}

}  // namespace fowt::structure
