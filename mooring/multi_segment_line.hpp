#pragma once
/// \file MultiSegmentLine: a quasi-static mooring line made of elastic catenary segments in series
/// (chain, polyester, fibre rope...), with connection nodes between segments that may carry a
/// clump weight or a buoy, seabed contact with Coulomb friction, and an anchor that may be above
/// the seabed (MAP++ "multi-segmented lines"; MoorPy's subsystem without the connection solve).
///
/// Line plane and unknowns as in catenary.hpp: origin at the anchor, x horizontal towards the
/// fairlead, z up; the fairlead at (l, h), h > 0; (H, V) the horizontal and vertical components of
/// the tension at the fairlead [N].
///
/// Method (shooting from the fairlead down). Segments are numbered from the anchor (0) to the
/// fairlead (n-1); node k joins segment k (below) and k+1 (above), k = 0..n-2, and carries the net
/// vertical load W_k = (m_k - rho vol_k) g [N] (> 0 a clump weight, < 0 a buoy). With no current the
/// horizontal tension H is the same in every suspended segment. Walking down from the fairlead with
/// the vertical tension at the upper end of segment j, V_j (V_{n-1} = V, V_{j-1} = V_j - w_j L_j - W_{j-1}):
///  - a fully suspended segment adds the span of the elastic catenary (Irvine 1981; catenary.hpp):
///      dx_j = H/w_j [asinh(V_j/H) - asinh((V_j - w_j L_j)/H)] + H L_j / EA_j
///      dz_j = H/w_j [sqrt(1 + (V_j/H)^2) - sqrt(1 + ((V_j - w_j L_j)/H)^2)] + (V_j L_j - w_j L_j^2/2) / EA_j
///  - with seabed contact (anchor on the seabed), the first segment whose vertical tension reaches
///    zero (V_j < w_j L_j) touches down after its suspended length V_j / w_j; if the tension under a
///    clump weight would be negative, the clump rests on the seabed at the touchdown point. All that
///    lies below is on the seabed: straight, with the horizontal tension falling from H at the
///    touchdown point by Cb w_i per unit length (Coulomb friction, as in MAP++), never below 0;
///    its span is its length plus its stretch (1/EA_i) \int T ds.
/// The fairlead (l, h) = sum of the spans; Newton on (H, V) with the analytic Jacobian (the sum of
/// the segments' Jacobians, chained through the grounded lengths), damped and backtracked as in
/// Catenary::solve. With one segment and no node this is the same physics as Catenary (tested to
/// 1e-6); QuasiStaticMooring uses Catenary itself for such lines.
///
/// Limitations: every segment must have a positive apparent weight (buoyancy only through buoy
/// nodes); a buoy node lying in the grounded part is treated as resting on the seabed (its uplift
/// ignored); clump weights on the seabed add no friction; no check that a line with a suspended
/// anchor stays above the seabed.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mooring/catenary.hpp"
#include "mooring/line_type.hpp"

namespace fowt::mooring {

/// Input description of one segment of a line (anchor first in MooringLine::segments).
struct LineSegment {
  LineType type;             ///< cross-section properties (diameter, mass per length, EA)
  double length_m = 0.0;     ///< unstretched length [m], > 0
  /// Lumped-mass elements over this segment (dynamic lines only; lumped_mass_options.hpp);
  /// 0 = from the model's options (default). Ignored by the quasi-static model.
  int n_elements = 0;
  bool operator==(const LineSegment&) const = default;
};

/// A connection node between two segments, carrying a clump weight (mass) and/or a buoy (volume).
/// Net downward load (mass_kg - rho volume_m3) g [N].
struct ConnectionNode {
  double mass_kg = 0.0;    ///< point mass [kg], >= 0
  double volume_m3 = 0.0;  ///< displaced volume [m^3], >= 0
  double net_weight_N(const MooringEnvironment& env) const {
    return (mass_kg - env.water_density_kgm3 * volume_m3) * env.gravity_ms2;
  }
  bool operator==(const ConnectionNode&) const = default;
};

/// One segment as the solver sees it.
struct SegmentProperties {
  double length_m = 0.0;              ///< unstretched length L_j [m], > 0
  double weight_per_length_Nm = 0.0;  ///< apparent weight in water w_j [N/m], > 0
  double ea_N = 0.0;                  ///< axial stiffness EA_j [N], > 0
  bool operator==(const SegmentProperties&) const = default;
};

/// Properties of a multi-segment line.
struct MultiSegmentProperties {
  std::vector<SegmentProperties> segments;  ///< anchor first
  /// Net vertical load of the n-1 nodes between segments [N]: entry k is the node joining
  /// segments k and k+1 (anchor first); > 0 downward (clump weight), < 0 upward (buoy).
  /// Empty = all zero; otherwise exactly n-1 entries.
  std::vector<double> node_weight_N;
  double seabed_friction = 0.0;  ///< Cb [-], >= 0
  bool seabed_contact = true;    ///< anchor on the seabed: the line may lie on it
  bool operator==(const MultiSegmentProperties&) const = default;
};

/// Solution of one multi-segment line. The fields shared with a single catenary are in `line`
/// (H, V, anchor tension, grounded length, touchdown distance, d(H,V)/d(l,h)).
struct MultiSegmentSolution {
  CatenarySolution line;
  /// Vertical tension at the upper end of each segment (anchor first) [N]; segments on the
  /// seabed report 0.
  std::vector<double> segment_top_vertical_N;
  bool operator==(const MultiSegmentSolution&) const = default;
};

class MultiSegmentLine {
 public:
  /// Validates; throws InputError naming `name` ("mooring.lines[2].segments[1].length_m: ...").
  MultiSegmentLine(std::string name, MultiSegmentProperties props, const CatenaryOptions& options = {});

  /// Forward equations: the fairlead position (l, h) [m] for fairlead tension (H, V) [N], H > 0.
  Eigen::Vector2d span(double H_N, double V_N) const;
  /// d(l, h)/d(H, V) [m/N].
  Eigen::Matrix2d span_jacobian(double H_N, double V_N) const;

  /// Solves for (H, V) (InputError if the fairlead cannot be reached or no solution exists, with
  /// the line's name; NumericalError if a warm-started solve fails). (H0, V0) is a warm start;
  /// non-positive or non-finite values fall back to the built-in start (an equivalent single
  /// catenary with the total length, mean weight and series compliance).
  CatenarySolution solve(double l_m, double h_m) const;
  CatenarySolution solve(double l_m, double h_m, double H0_N, double V0_N) const;
  /// Same, with the per-segment vertical tensions.
  MultiSegmentSolution solve_detailed(double l_m, double h_m, double H0_N = 0.0, double V0_N = 0.0) const;

  /// Node positions (x from the anchor towards the fairlead, z above the anchor) [m]: the anchor,
  /// then `n_per_segment` >= 1 equally spaced points along each segment (its upper end last), so
  /// the last point is the fairlead.
  std::vector<Eigen::Vector2d> shape(const CatenarySolution& solution, int n_per_segment) const;
  /// Same with its own number of points n_per_segment[j] >= 1 on segment j (one entry per segment).
  std::vector<Eigen::Vector2d> shape(const CatenarySolution& solution, const std::vector<int>& n_per_segment) const;

  /// Total unstretched length [m]; axial compliance sum L_j / EA_j [m/N].
  double total_length_m() const { return total_length_; }
  double series_compliance_mN() const { return compliance_; }
  const std::string& name() const { return name_; }
  const MultiSegmentProperties& properties() const { return p_; }

 private:
  /// Forward walk; fills (l, h), optionally the Jacobian, the anchor tension (H_a, V_a), the
  /// grounded length and the index of the touchdown segment (-1: none).
  struct Walk {
    Eigen::Vector2d lh = Eigen::Vector2d::Zero();
    Eigen::Matrix2d jac = Eigen::Matrix2d::Zero();
    double anchor_H = 0.0, anchor_V = 0.0;
    double grounded_length = 0.0;
    double grounded_span = 0.0;  ///< horizontal span of the grounded part (stretched) [m]
    bool operator==(const Walk&) const = default;
  };
  void walk(double H, double V, Walk& out, std::vector<double>* v_top) const;
  /// solve_detailed's steps. The slack limit with seabed contact: true (and `out` filled) if the
  /// line hangs straight down from the fairlead with H = 0, the rest of it on the seabed.
  /// `w_scale` [N]: the force scale (line_weight in the .cpp).
  bool solve_hanging(double l_m, double h_m, double w_scale, MultiSegmentSolution& out) const;
  /// Newton from (H, V) [N] towards the fairlead at `target` [m], damped and backtracked, H (and V
  /// with seabed contact) kept >= H_min [N]; returns the final residual norm [m], `it` the
  /// iterations taken. Converged when below `tol` [m].
  double newton(const Eigen::Vector2d& target, double tol, double H_min, double& H, double& V, int& it) const;
  /// The solution at the converged (H, V): the tensions, grounded length and d(H,V)/d(l,h).
  void fill_solution(double H, double V, int it, MultiSegmentSolution& out) const;
  double node_weight(std::size_t k) const { return k < p_.node_weight_N.size() ? p_.node_weight_N[k] : 0.0; }

  std::string name_;
  MultiSegmentProperties p_;
  CatenaryOptions opt_;
  double total_length_ = 0.0;
  double compliance_ = 0.0;
};

}  // namespace fowt::mooring
