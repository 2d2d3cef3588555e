#pragma once
/// \file LumpedMassOptions: the numerical and model options shared by every lumped-mass line of a
/// model (discretisation, internal damping, bending, seabed, sub-step, static relaxation, waves).
#include <string>

#include "mooring/seabed_contact.hpp"

namespace fowt::mooring {

struct LumpedMassOptions {
  /// N [-], >= 1 (MoorDyn NumSegs): elements of a single-type line. A multi-segment line spreads
  /// N over its segments in proportion to their lengths (largest remainder, at least one each),
  /// unless `element_length_m` > 0 or the segment gives its own LineSegment::n_elements.
  int n_segments = 20;
  /// Target element length [m], >= 0: each segment gets max(1, round(L_j / this)) elements;
  /// 0 = use n_segments (default). A segment's own n_elements > 0 overrides both.
  double element_length_m = 0.0;
  /// MoorDyn's BA/-zeta: >= 0 is the internal axial damping BA [N s] of every element; < 0 sets BA
  /// per segment so that -value is the damping ratio of the highest axial mode of the discrete
  /// segment, BA_j = zeta l0_j sqrt(EA_j m_l,j) (MoorDyn docs, "Model Stability and Segment
  /// Damping"). Default -1 (OC4 MoorDyn deck).
  double internal_damping = -1.0;
  double bending_stiffness_Nm2 = 0.0;  ///< EI [N m^2], >= 0; 0 = no bending (default)
  SeabedContactParams seabed;          ///< kbot, cbot, friction regularisation
  double substep_safety = 0.9;         ///< fraction of the stability limit used as sub-step, (0, 1]
  double max_substep_s = 0.0;          ///< upper bound on the sub-step [s]; 0 = none
  /// Dynamic relaxation at construction: integrate with the fairlead held, with an added
  /// mass-proportional damping gamma M (implicit), for at most this long [s]; 0 = none (the line
  /// starts from the quasi-static shape at rest). Always in still water (no waves).
  double relaxation_time_s = 60.0;
  double relaxation_damping_1s = 1.0;  ///< gamma [1/s], > 0
  /// Relaxation stops early once, over one second of relaxation, the fastest node is slower than
  /// this [m/s] and the fairlead tension changed by less than 1e-6 of itself.
  double relaxation_speed_tol_ms = 1e-4;
  /// Wave kinematics on the nodes (drag on the velocity relative to waves + current, and the
  /// fluid-acceleration inertia rho V (1 + Can) a_n): the coupling supplies the WaveKinematics
  /// hook when this is set (LumpedMassMooring::wants_wave_kinematics). Default off.
  bool waves = false;

  /// Throws InputError naming `where` on a bad value (every problem at once).
  void validate(const std::string& where) const;
  bool operator==(const LumpedMassOptions&) const = default;
};

}  // namespace fowt::mooring
