#include "mooring/quasi_static_mooring.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/rotation.hpp"

namespace fowt::mooring {

QuasiStaticMooring::QuasiStaticMooring(std::vector<MooringLine> lines, const MooringEnvironment& env,
                                       const RigidMotion& initial_pose, const CatenaryOptions& options)
    : lines_(std::move(lines)) {
  ErrorList errors;
  catenaries_.resize(lines_.size());
  multi_.resize(lines_.size());
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    MooringLine& ln = lines_[i];
    if (ln.name.empty()) ln.name = "mooring.lines[" + std::to_string(i) + "]";
    try {
      if (!(ln.anchor_m.allFinite() && ln.fairlead_body_m.allFinite()))
        throw InputError(ln.name + ": anchor and fairlead positions must be finite");
      if (ln.anchor_m.z() < -env.depth_m - 1e-3) {
        std::ostringstream os;
        os << ln.name << ".anchor_m: z = " << ln.anchor_m.z() << " m is below the seabed (z = "
           << -env.depth_m << " m); expected z >= -depth";
        throw InputError(os.str());
      }
      if (ln.failure.break_time_s != ln.failure.break_time_s || !(ln.failure.breaking_strength_N > 0.0))
        throw InputError(ln.name + ": break_time must be a number and breaking_strength > 0 N");
      const bool contact = std::abs(ln.anchor_m.z() + env.depth_m) <= 1e-3;
      if (ln.segments.size() == 1 && ln.connections.empty()) {  // one segment: the Catenary path
        ln.type = ln.segments[0].type;
        ln.unstretched_length_m = ln.segments[0].length_m;
        ln.segments.clear();
      }
      if (ln.segments.empty()) {
        validate(ln.type, ln.name + ".type");
        CatenaryProperties p;
        p.length_m = ln.unstretched_length_m;
        p.weight_per_length_Nm = ln.type.wet_weight_per_length(env);
        p.ea_N = ln.type.ea_N;
        p.seabed_friction = ln.seabed_friction;
        p.seabed_contact = contact;
        catenaries_[i].emplace(ln.name, p, options);
      } else {
        ErrorList seg_errors;
        MultiSegmentProperties mp;
        mp.seabed_friction = ln.seabed_friction;
        mp.seabed_contact = contact;
        double total = 0.0;
        for (std::size_t j = 0; j < ln.segments.size(); ++j) {
          const LineSegment& sg = ln.segments[j];
          try {
            validate(sg.type, ln.name + ".segments[" + std::to_string(j) + "].type");
          } catch (const InputError& e) {
            seg_errors.add(e.what());
          }
          mp.segments.push_back({sg.length_m, sg.type.wet_weight_per_length(env), sg.type.ea_N});
          total += sg.length_m;
        }
        for (std::size_t k = 0; k < ln.connections.size(); ++k) {
          const ConnectionNode& c = ln.connections[k];
          if (!(std::isfinite(c.mass_kg) && c.mass_kg >= 0.0 && std::isfinite(c.volume_m3) && c.volume_m3 >= 0.0))
            seg_errors.add(ln.name + ".connections[" + std::to_string(k) + "]: mass and volume must be finite and >= 0");
          mp.node_weight_N.push_back(c.net_weight_N(env));
        }
        seg_errors.throw_if_any();
        ln.unstretched_length_m = total;
        multi_[i].emplace(ln.name, mp, options);
      }
    } catch (const InputError& e) {
      errors.add(e.what());
    }
  }
  errors.throw_if_any();
  state_.resize(lines_.size());
  tensions_.resize(lines_.size());
  broken_.assign(lines_.size(), false);
  break_time_.assign(lines_.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const LineGeometry g = geometry(i, initial_pose, Vec3::UnitX());
    try {
      LineState& st = state_[i];
      st.solution = multi_[i] ? multi_[i]->solve(g.l_m, g.h_m) : catenaries_[i]->solve(g.l_m, g.h_m);
      st.l_m = g.l_m;
      st.h_m = g.h_m;
      st.e = g.e;
      tensions_[i] = {st.solution.fairlead_tension_N, st.solution.anchor_tension_N};
    } catch (const InputError& e) {
      errors.add(e.what());
    }
  }
  errors.throw_if_any();
}

QuasiStaticMooring::LineGeometry QuasiStaticMooring::geometry(std::size_t i, const RigidMotion& body,
                                                              const Vec3& e_previous) const {
  const MooringLine& ln = lines_[i];
  LineGeometry g;
  g.r_m = body.orientation * ln.fairlead_body_m;
  const Vec3 p = body.position_m + g.r_m;
  const Vec3 d(ln.anchor_m.x() - p.x(), ln.anchor_m.y() - p.y(), 0.0);
  g.l_m = d.norm();
  g.h_m = p.z() - ln.anchor_m.z();
  // A fairlead right above its anchor has no line plane; keep the last one (H -> 0 there anyway).
  g.e = g.l_m > 1e-9 * ln.unstretched_length_m ? Vec3(d / g.l_m) : e_previous;
  return g;
}

CatenarySolution QuasiStaticMooring::solve_from(std::size_t i, const LineGeometry& g,
                                                const LineState& from) const {
  // Predictor: one Newton step with the previous solution's Jacobian.
  const CatenarySolution& s = from.solution;
  const Eigen::Vector2d dlh(g.l_m - from.l_m, g.h_m - from.h_m);
  const Eigen::Vector2d hv = Eigen::Vector2d(s.horizontal_N, s.vertical_N) + s.dHV_dlh * dlh;
  double H0 = hv.x(), V0 = hv.y();
  if (!(H0 > 0.1 * s.horizontal_N && V0 > 0.1 * s.vertical_N)) {  // prediction too far: plain warm start
    H0 = s.horizontal_N;
    V0 = s.vertical_N;
  }
  if (multi_[i]) return multi_[i]->solve(g.l_m, g.h_m, H0, V0);
  return catenaries_[i]->solve(g.l_m, g.h_m, H0, V0);
}

QuasiStaticMooring::LineGeometry QuasiStaticMooring::update_line(std::size_t i, const RigidMotion& body, double t_s,
                                                                  const char* when) {
  LineState& st = state_[i];
  const LineGeometry g = geometry(i, body, st.e);
  try {
    st.solution = solve_from(i, g, st);
  } catch (const Error& e) {
    std::ostringstream os;
    os << "mooring at t = " << t_s << " s" << when << ": " << e.what();
    throw NumericalError(os.str());
  }
  st.l_m = g.l_m;
  st.h_m = g.h_m;
  st.e = g.e;
  return g;
}

Wrench QuasiStaticMooring::loads(double t_s, const RigidMotion& body) {
  Wrench total;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (broken_[i] || broken_by_time(lines_[i].failure, t_s)) {  // a broken line exerts nothing
      tensions_[i] = {0.0, 0.0};
      continue;
    }
    const LineGeometry g = update_line(i, body, t_s, "");
    const CatenarySolution& s = state_[i].solution;
    tensions_[i] = {s.fairlead_tension_N, s.anchor_tension_N};
    const Vec3 F = s.horizontal_N * g.e - s.vertical_N * Vec3::UnitZ();
    total.force_N += F;
    total.moment_Nm += g.r_m.cross(F);
  }
  return total;
}

LinearContribution QuasiStaticMooring::linearise(const RigidMotion& body) {
  LinearContribution lin;
  const Vec3 z = Vec3::UnitZ();
  Mat3 Ph = Mat3::Identity();
  Ph(2, 2) = 0.0;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (broken_[i]) continue;
    const LineGeometry g = geometry(i, body, state_[i].e);
    CatenarySolution s;
    try {
      s = solve_from(i, g, state_[i]);
    } catch (const Error& e) {
      throw NumericalError(std::string("mooring linearisation: ") + e.what());
    }
    const double H = s.horizontal_N, V = s.vertical_N;
    const double Hl = s.dHV_dlh(0, 0), Hh = s.dHV_dlh(0, 1);
    const double Vl = s.dHV_dlh(1, 0), Vh = s.dHV_dlh(1, 1);
    const Vec3& e = g.e;
    // dF/dP: the span l decreases by e.dP, the height increases by z.dP, and e turns by
    // -(P_h - e e^T) dP / l.
    const double transverse = g.l_m > 0.0 ? H / g.l_m : 0.0;
    const Mat3 G = -Hl * e * e.transpose() - transverse * (Ph - e * e.transpose()) +
                   Hh * e * z.transpose() + Vl * z * e.transpose() - Vh * z * z.transpose();
    const Vec3 F = H * e - V * z;
    const Mat3 rx = skew(g.r_m);
    // dP = dx - rx dtheta, dr = -rx dtheta; dM = rx dF + dr x F = rx dF + [F]x rx dtheta.
    lin.stiffness.block<3, 3>(0, 0) -= G;
    lin.stiffness.block<3, 3>(0, 3) -= -G * rx;
    lin.stiffness.block<3, 3>(3, 0) -= rx * G;
    lin.stiffness.block<3, 3>(3, 3) -= -rx * G * rx + skew(F) * rx;
  }
  return lin;
}

const Catenary& QuasiStaticMooring::catenary(std::size_t i) const {
  if (!catenaries_[i]) throw InputError(lines_[i].name + " is a multi-segment line: use multi_segment(i)");
  return *catenaries_[i];
}

void QuasiStaticMooring::accept(double t_s, const RigidMotion& body) {
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (broken_[i]) continue;
    const LineFailureSpec& f = lines_[i].failure;
    if (broken_by_time(f, t_s)) {
      broken_[i] = true;
      break_time_[i] = f.break_time_s;
      events_.push_back({i, f.break_time_s, state_[i].solution.fairlead_tension_N, LineEvent::Cause::time});
      tensions_[i] = {0.0, 0.0};
      continue;
    }
    if (!std::isfinite(f.breaking_strength_N)) continue;
    update_line(i, body, t_s, " (accepted step)");
    const double T = state_[i].solution.fairlead_tension_N;
    if (T > f.breaking_strength_N) {
      broken_[i] = true;
      break_time_[i] = t_s;
      events_.push_back({i, t_s, T, LineEvent::Cause::tension});
      tensions_[i] = {0.0, 0.0};
    } else {
      tensions_[i] = {T, state_[i].solution.anchor_tension_N};
    }
  }
}

std::vector<Vec3> QuasiStaticMooring::line_shape(std::size_t i, int n_per_segment) const {
  const std::size_t n_seg = multi_[i] ? multi_[i]->properties().segments.size() : 1;
  return line_shape(i, std::vector<int>(n_seg, n_per_segment));
}

std::vector<Vec3> QuasiStaticMooring::line_shape(std::size_t i, const std::vector<int>& n_per_segment) const {
  const LineState& st = state_[i];
  if (!multi_[i] && n_per_segment.size() != 1)
    throw InputError(lines_[i].name + ": line_shape of a single catenary takes one point count");
  std::vector<Eigen::Vector2d> p2 = multi_[i] ? multi_[i]->shape(st.solution, n_per_segment)
                                              : catenaries_[i]->shape(st.solution, n_per_segment[0] + 1);
  std::vector<Vec3> out;
  out.reserve(p2.size());
  const Vec3& a = lines_[i].anchor_m;
  for (const auto& p : p2) out.push_back(a - p.x() * st.e + p.y() * Vec3::UnitZ());
  return out;
}

void QuasiStaticMooring::checkpoint(StateArchive& a) {
  a.expect_size(lines_.size(), "mooring lines");
  a.io(broken_);
  a.io(break_time_);
  a.io(events_);  // plain data per event
  for (LineState& s : state_) {
    mooring::checkpoint(a, s.solution);
    a.io(s.l_m);
    a.io(s.h_m);
    a.io(s.e);
  }
  a.io(tensions_);
}

}  // namespace fowt::mooring
