#pragma once
/// \file QuasiStaticMooring: N elastic catenary lines between fixed anchors and body fairleads,
/// solved in static equilibrium at each call (MAP++-like; no line inertia or drag).
///
/// Each line lies in the vertical plane through its anchor A and fairlead P (global frame):
///   d_h = (A - P) projected on the horizontal, l = |d_h|, e = d_h / l (unit, fairlead -> anchor),
///   h = P_z - A_z.
/// The catenary gives H, V at the fairlead; the line's force on the body, applied at P, is
///   F = H e - V z_hat   (pulls the fairlead towards the anchor and down)
/// and the moment about the body reference point is r x F with r = R r_body (global).
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "mooring/catenary.hpp"
#include "mooring/line_failure.hpp"
#include "mooring/line_type.hpp"
#include "mooring/multi_segment_line.hpp"
#include "mooring/mooring_model.hpp"

namespace fowt::mooring {

/// Input description of one line.
struct MooringLine {
  std::string name;              ///< key path for messages; empty -> "mooring.lines[i]"
  Vec3 anchor_m = Vec3::Zero();  ///< anchor position, global frame [m]
  Vec3 fairlead_body_m = Vec3::Zero();  ///< fairlead, body frame, relative to the reference point [m]
  double unstretched_length_m = 0.0;    ///< L [m]
  LineType type;
  double seabed_friction = 0.0;  ///< Cb [-]
  /// Multi-segment line (multi_segment_line.hpp): segments in series, anchor first. Empty: the
  /// line is `type` over `unstretched_length_m` (one Catenary, the original path). With one
  /// segment and no connection the Catenary path is used too.
  std::vector<LineSegment> segments;
  /// Connection nodes between consecutive segments: none, or exactly segments.size() - 1.
  std::vector<ConnectionNode> connections;
  /// When the line breaks (line_failure.hpp); default never.
  LineFailureSpec failure;
  bool operator==(const MooringLine&) const = default;
};

class QuasiStaticMooring final : public MooringModel {
 public:
  /// Validates every line and solves them at `initial_pose` (InputError naming the line if one
  /// cannot reach its anchor). A line whose anchor is within 1 mm of the seabed (z = -depth) may
  /// lie on the seabed; others hang freely.
  QuasiStaticMooring(std::vector<MooringLine> lines, const MooringEnvironment& env,
                     const RigidMotion& initial_pose = {}, const CatenaryOptions& options = {});

  /// Wrench of all lines about the body reference point (global frame). Each line is solved by
  /// Newton from the previous call's solution, advanced by its d(H,V)/d(l,h): 1-2 iterations for a
  /// time step's motion; no heap allocation. Throws NumericalError (naming the line and time) if a
  /// line cannot be solved at this pose.
  Wrench loads(double t_s, const RigidMotion& body) override;

  /// Analytic 6x6 stiffness K = -d(F, M)/d(x, theta) about `body` (theta: small rotation vector
  /// about global axes applied as R -> exp([theta]x) R), no mass or damping. Does not change the
  /// state seen by `loads` / `tensions`. Per line, with G = dF/dP (3x3), rx = [r]x, Fx = [F]x:
  ///   G = -H_l e e^T - (H/l)(P_h - e e^T) + H_h e z^T + V_l z e^T - V_h z z^T
  ///   K = -[[G, -G rx], [rx G, -rx G rx + Fx rx]]
  /// where H_l = dH/dl etc. from the catenary and P_h = diag(1, 1, 0).
  LinearContribution linearise(const RigidMotion& body) override;

  /// Commits line failures at an accepted state: a line breaks if t >= its break_time_s, or if
  /// its fairlead tension at `body` exceeds its breaking strength (line_failure.hpp).
  void accept(double t_s, const RigidMotion& body) override;
  const std::vector<LineEvent>& events() const override { return events_; }
  /// Failures, and each line's last solution (the next solve's start) and tensions.
  void checkpoint(StateArchive& a) override;
  /// Whether line i has broken (committed by `accept`), and when [s] (NaN if not broken).
  bool broken(std::size_t i) const { return broken_[i]; }
  double break_time(std::size_t i) const { return break_time_[i]; }

  std::size_t n_lines() const override { return lines_.size(); }
  const std::vector<LineTension>& tensions() const override { return tensions_; }
  std::string name() const override { return "quasi-static catenary mooring"; }

  const std::vector<MooringLine>& lines() const { return lines_; }
  /// The catenary solution of line i at the last `loads` call (or the initial pose).
  const CatenarySolution& line_solution(std::size_t i) const { return state_[i].solution; }
  /// The catenary of line i (for shapes and diagnostics). Throws InputError for a multi-segment
  /// line (see `multi_segment`).
  const Catenary& catenary(std::size_t i) const;
  /// The multi-segment model of line i, or nullptr if it is a single catenary.
  const MultiSegmentLine* multi_segment(std::size_t i) const { return multi_[i] ? &*multi_[i] : nullptr; }
  /// Shape of line i at the last `loads` call, global frame [m], anchor first, ending at the
  /// fairlead; about `n_per_segment` points per segment (n_per_segment + 1 for a single catenary).
  std::vector<Vec3> line_shape(std::size_t i, int n_per_segment) const;
  /// Same with n_per_segment[j] >= 1 points on segment j (a single catenary: one entry, giving
  /// n_per_segment[0] + 1 points), e.g. the nodes of a lumped-mass line.
  std::vector<Vec3> line_shape(std::size_t i, const std::vector<int>& n_per_segment) const;

 private:
  /// Geometry of one line at a pose.
  struct LineGeometry {
    Vec3 r_m;       ///< fairlead relative to the reference point, global [m]
    Vec3 e;         ///< unit horizontal direction fairlead -> anchor
    double l_m;     ///< horizontal span [m]
    double h_m;     ///< fairlead height above the anchor [m]
    bool operator==(const LineGeometry&) const = default;
  };
  struct LineState {
    CatenarySolution solution;
    double l_m = 0.0, h_m = 0.0;  ///< where `solution` was found
    Vec3 e = Vec3::UnitX();       ///< last horizontal direction (used if l -> 0)
    bool operator==(const LineState&) const = default;
  };
  LineGeometry geometry(std::size_t i, const RigidMotion& body, const Vec3& e_previous) const;
  CatenarySolution solve_from(std::size_t i, const LineGeometry& g, const LineState& from) const;
  /// Solves line i at the body pose from its last solution and keeps it (NumericalError says when).
  LineGeometry update_line(std::size_t i, const RigidMotion& body, double t_s, const char* when);

  std::vector<MooringLine> lines_;
  std::vector<std::optional<Catenary>> catenaries_;      ///< single-segment lines
  std::vector<std::optional<MultiSegmentLine>> multi_;   ///< multi-segment lines
  std::vector<bool> broken_;
  std::vector<double> break_time_;
  std::vector<LineEvent> events_;
  std::vector<LineState> state_;
  std::vector<LineTension> tensions_;
};

}  // namespace fowt::mooring
