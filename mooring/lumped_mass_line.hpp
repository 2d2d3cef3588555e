#pragma once
/// \file LumpedMassLine: one dynamic mooring line as N segments between N+1 lumped-mass nodes
/// (MoorDyn's formulation: Hall & Goupee 2015, Ocean Eng. 104:590-603; MoorDyn v2 `Line.cpp`),
/// with its own sub-stepped integration (explicit in the elastic forces) so that an implicit
/// platform integrator can call it several times per step at trial states (tight coupling, as
/// MoorDyn under OpenFAST).
///
/// Nodes (global frame, z up): node 0 is the anchor (fixed), node N the fairlead (prescribed by the
/// body motion; after `break_line()` a free node). Element j joins nodes j and j+1.
/// Multi-segment lines (MooringLine::segments, anchor first, the same input as the quasi-static
/// MultiSegmentLine): each segment has its own line type and is split into its own number of
/// equal elements (LumpedMassOptions::n_segments / element_length_m, LineSegment::n_elements);
/// every per-element quantity below (l0, EA, BA, d, m_l, Cd, Ca) is that element's segment's, and
/// a connection node between segments adds its clump mass / buoy volume (lumped_mass_properties.hpp).
/// A single-type line is one segment of N elements, l0 = L/N.
///   stretched length l_j = |r_{j+1} - r_j|, unit u_j = (r_{j+1} - r_j)/l_j
///   tension  T_j  = EA (l_j - l0)/l0 for l_j > l0, else 0              (no compression)
///   damping  Td_j = BA ldot_j / l0,  ldot_j = u_j.(v_{j+1} - v_j)      (BA/-zeta, below)
///   force (T_j + Td_j) u_j on node j and -(T_j + Td_j) u_j on node j+1.
/// Node i carries half of each adjacent segment: length l_i = (l0_{i-1} + l0_i)/2 (unstretched),
/// mass m_i = m_l l_i, volume V_i = pi d^2/4 l_i (always submerged), tangent
/// q_i = normalised(u_{i-1} + u_i) (an end node: its segment's u), and the loads
///   weight + buoyancy  W_i = -(m_i - rho V_i) g z_hat
///   drag, on vr = U(r_i, t) + u_w(r_i, t) - v_i (current + waves) split into vq = (vr.q) q and
///     vn = vr - vq, with the stretched share ls_i = (l_{i-1} + l_i)/2:
///       D_i = 1/2 rho Cdn d ls_i |vn| vn + 1/2 rho Cdt pi d ls_i |vq| vq   (MoorDyn's areas)
///     (with mixed elements each half-element contributes its own coefficients and stretched length)
///   added mass  M_i = m_i I + rho V_i [Can (I - q q^T) + Cat q q^T]
///   waves (optional, LumpedMassOptions::waves and set_wave_kinematics): Froude-Krylov + added-mass
///     inertia normal to the line, F_a = rho V_i (1 + Can) a_n, a_n = a_w - (a_w.q) q (the axial
///     component is left out: on a continuous line it acts on the cross-sections, not the node);
///     u_w and a_w from the WaveKinematics hook evaluated once per platform step at the node's
///     committed position at the step's end time, linearly interpolated in time over the sub-steps
///   seabed contact with area d l_i (seabed_contact.hpp; friction mu = MooringLine::seabed_friction)
///   bending (EI > 0): a rotational spring at each interior node, U_i = (EI / l_i) (1 - u_{i-1}.u_i)
///     (MoorDyn v2's curvature-based bending in energy form; off by default).
///
/// Time integration (one scheme for commit, trial loads and relaxation): semi-implicit
/// (symplectic) Euler per sub-step h, with the internal damping taken implicitly,
///   (M + h C) (v+ - v) = h F(r, v, t),   r+ = r + h v+,
/// C the axial damping matrix (element e adds c_e u_e u_e^T between its two nodes, u_e frozen over
/// the sub-step): a block-tridiagonal 3x3 system with rank-one couplings, solved in one sweep
/// along the line (no allocation; lumped_mass_substep.cpp). The node-local seabed spring-damper is implicit too (adds
/// h (cbot + h kbot) A z z^T to the node's block, so it does not limit h); friction is explicit with
/// its damping capped (seabed_contact.hpp). With the damping implicit, the scheme is stable for
/// omega_max h < 2 whatever the damping ratio (the explicit scheme needed omega h < 2 (sqrt(1 +
/// zeta^2) - zeta): 2.4 times smaller at MoorDyn's BA/-zeta = -1). With the Gershgorin bound over the
/// free nodes (m_t,i = m_i + rho V_i Cat the smallest node mass, k_j = EA_j/l0_j per element; mixed
/// elements: lumped_mass_properties.hpp)
///   a = max_i [2 (k_{i-1} + k_i) + 16 EI / l0^3] / m_t,i  >= omega_max^2,
///   h_max = substep_safety * 2 / sqrt(a)                   (capped by max_substep_s if > 0),
/// the axial wave-speed CFL condition of the discrete chain, h < l0 / sqrt(EA/m_l). An advance
/// over dt takes n = ceil(dt/h_max) equal sub-steps; during it the fairlead moves linearly from the
/// committed fairlead position to the given one, at the constant velocity of that chord.
/// For the OC4 line (N = 20) h_max = 14.7 ms: 4 sub-steps of 12.5 ms per 0.05 s step.
///
/// Force on the body (global, applied at the fairlead): the line end's force plus the fairlead
/// node's own weight and drag less its inertia, F = -(T + Td)_{N-1} u_{N-1} + W_N + D_N - M_N a_f
/// (a_f the fairlead acceleration of the body motion); its magnitude is the fairlead tension. The
/// anchor tension is |(T + Td)_0 u_0 + D_0 + W_0| (W_0 left out when node 1 rests on the seabed).
/// With waves F also carries the fairlead node's wave inertia F_a,N (and the anchor's F_a,0).
#include <limits>
#include <string>
#include <vector>

#include "core/rigid_motion.hpp"
#include "core/state_archive.hpp"
#include "core/types.hpp"
#include "core/wrench.hpp"
#include "mooring/fluid_kinematics.hpp"
#include "mooring/lumped_mass_options.hpp"
#include "mooring/lumped_mass_properties.hpp"
#include "mooring/mooring_model.hpp"
#include "mooring/quasi_static_mooring.hpp"
#include "mooring/seabed_contact.hpp"

namespace fowt::mooring {

namespace detail {
struct Sym3;  ///< symmetric 3x3 node block of the sub-step's implicit system (lumped_mass_line.cpp)
}

/// The dynamic state of one line: node positions and velocities at a time.
struct LumpedMassState {
  double time_s = 0.0;
  std::vector<Vec3> position_m;   ///< nodes 0 (anchor) .. N (fairlead), global [m]
  std::vector<Vec3> velocity_ms;  ///< same nodes [m/s]
  bool broken = false;            ///< fairlead released: node N is free
};

/// One dynamic line. Owns a committed state and a preallocated scratch state for trial loads; no
/// heap allocation in `loads` or `commit` (beyond what the fluid hooks do).
class LumpedMassLine {
 public:
  /// Validates the line and options (InputError naming the line), places the nodes on the
  /// frictionless quasi-static shape through anchor and fairlead at `initial_pose` (the elastic
  /// catenary, or for a multi-segment line the MultiSegmentLine solution, with clumps and buoys;
  /// each segment's nodes at equally spaced unstretched arc lengths; Cb = 0 because the
  /// regularised friction holds no static force), or on the straight chord if a segment is not
  /// heavier than water, then relaxes it (options.relaxation_time_s). The committed time is `t0_s`.
  LumpedMassLine(const MooringLine& line, const MooringEnvironment& env, const LumpedMassOptions& options,
                 const RigidMotion& initial_pose = {}, FluidVelocity fluid = {}, double t0_s = 0.0);

  /// Supplies (or, empty, removes) the wave kinematics hook; evaluates it at the committed nodes
  /// and time. Has an effect whatever LumpedMassOptions::waves says (that flag tells the coupling).
  void set_wave_kinematics(WaveKinematics waves);
  bool has_wave_kinematics() const { return static_cast<bool>(waves_); }

  /// Advances the committed state from its time to t_s >= time_s() with the fairlead moving
  /// linearly to its position in `body`. Reuses the last `loads` result when it was computed at
  /// the same t_s and fairlead position (bit-identical to re-integrating). Updates tension().
  /// Throws Error if t_s is before the committed time, NumericalError if the state is not finite.
  void commit(double t_s, const RigidMotion& body);

  /// Wrench on the body about its reference point (global) at the trial state (t_s, body):
  /// a scratch copy of the committed state is advanced to t_s as in `commit`; the committed state
  /// is unchanged. t_s == time_s() gives the committed line with its fairlead node moved to the
  /// trial position. Zero after a break. Updates tension().
  Wrench loads(double t_s, const RigidMotion& body);

  /// Releases the fairlead: from now on no load on the body, and node N moves freely (zero end
  /// force). Irreversible. Records the committed time as broken_at_s().
  void break_line();
  bool broken() const { return committed_.broken; }
  double broken_at_s() const { return broken_at_s_; }  ///< NaN while intact

  /// Tensions at the last `loads` / `commit` (or construction) [N]; fairlead 0 when broken.
  const LineTension& tension() const { return tension_; }
  /// Fairlead force on the body at the last `loads` / `commit`, global [N].
  const Vec3& fairlead_force_N() const { return fairlead_force_; }

  /// The committed state (node positions and velocities, nodes 0..N).
  const LumpedMassState& state() const { return committed_; }
  const std::vector<Vec3>& node_positions() const { return committed_.position_m; }
  /// The state of the last trial `loads` (valid until the next call).
  const LumpedMassState& trial_state() const { return trial_; }
  /// Replaces the committed state (restart, tests). Sizes must be N+1; the fairlead node of an
  /// intact line is taken as given. Throws InputError on a size mismatch.
  void set_state(const LumpedMassState& state);
  /// Saves or restores everything the line carries between steps: the committed and trial
  /// states, the wave samples at both ends of the step, the last loads and the counters.
  void checkpoint(StateArchive& a);

  double time_s() const { return committed_.time_s; }
  int n_segments() const { return p_.n; }              ///< number of elements N
  double substep_s() const { return p_.substep_s; }    ///< the largest sub-step h_max [s]
  double node_mass_kg(int i) const { return p_.mass_kg[static_cast<std::size_t>(i)]; }  ///< m_i, no added mass
  double segment_stiffness_Nm(int e = 0) const { return p_.k_Nm[static_cast<std::size_t>(e)]; }  ///< EA / l0 of element e [N/m]
  double segment_damping_Nsm(int e = 0) const { return p_.c_Nsm[static_cast<std::size_t>(e)]; }  ///< BA / l0 [N s/m]
  /// The derived per-element / per-node constants (elements per segment, connection node indices).
  const LumpedMassProperties& properties() const { return p_; }
  /// Tension T_j + Td_j of element j in the committed state [N].
  double segment_tension_N(int j) const;
  /// Work counters (diagnostics, bench): integrations of `loads` trials, and commits that took
  /// over the last trial vs commits that had to integrate.
  struct Counters {
    long trials = 0, commits_reused = 0, commits_integrated = 0, substeps = 0;
  };
  const Counters& counters() const { return counters_; }
  /// Relaxation actually run at construction [s] (<= options.relaxation_time_s).
  double relaxation_time_used_s() const { return relaxed_s_; }
  /// The line as given, except that a one-segment line is stored as type + length and a
  /// multi-segment line's unstretched_length_m is the sum of its segments.
  const MooringLine& description() const { return line_; }
  const std::string& name() const { return line_.name; }

  /// Runs `duration_s` of damped relaxation (fairlead held at the committed position, committed
  /// time unchanged, no waves) and zeroes the velocities. Returns the relaxation time used [s].
  double relax(double duration_s);

 private:
  /// Advances `s` to t1 with the fairlead chord ending at `fairlead1` (ignored when broken).
  /// gamma > 0: added implicit damping gamma m_i per node (relaxation, still water).
  void advance(LumpedMassState& s, double t1, const Vec3& fairlead1, double gamma_1s);
  /// One sub-step of length h at time t (forces at the start of the step); `wf` the fraction of
  /// the platform step at t for the wave interpolation (unused without waves).
  template <bool kRelax>
  void substep(LumpedMassState& s, double t, double h, double gamma_1s, double wf);
  /// Computes the fairlead force on the body and the tensions from `s`; `wave1` selects the wave
  /// kinematics at the end of the step (trial) rather than at the committed time.
  void end_forces(const LumpedMassState& s, const Vec3& fairlead_acc_ms2, bool wave1 = false);
  /// Node i's explicit force over one sub-step: F (elements, weight, bending) plus drag, waves,
  /// seabed and friction (added here); fills D with the node's mass with added mass, plus the
  /// implicit seabed term h (cbot + h kbot) z z^T and the relaxation damping h gamma m_i I.
  template <bool kRelax>
  Vec3 node_force(LumpedMassState& s, std::size_t i, Vec3 F, const Vec3& q, double cn, double ct, double t, double h,
                  double gamma_1s, double wf, detail::Sym3& D) const;
  /// Drag on the relative velocity vr at a node with tangent q: cn |vn| vn + ct |vq| vq.
  static Vec3 node_drag(const Vec3& vr, const Vec3& q, double cn, double ct);
  /// Wave velocity / inertia force of node i at fraction f of the step (waves only).
  void wave_at(std::size_t i, double f, const Vec3& q, Vec3& u, Vec3& fa) const;
  /// Evaluates the wave hook at time t at the committed node positions into (u, a).
  void sample_waves(double t_s, std::vector<Vec3>& u, std::vector<Vec3>& a) const;
  void check_finite_state(const LumpedMassState& s) const;

  MooringLine line_;
  std::vector<LineSegment> segments_;  ///< the line as segments (one for a single-type line)
  MooringEnvironment env_;
  LumpedMassOptions opt_;
  FluidVelocity fluid_;
  WaveKinematics waves_;
  LumpedMassProperties p_;
  double z_bed_ = 0.0;    ///< seabed level [m]
  double mu_ = 0.0;       ///< seabed friction coefficient [-]
  bool drag_ = false;     ///< any drag coefficient > 0
  // State and preallocated work.
  LumpedMassState committed_;
  LumpedMassState trial_;
  bool trial_valid_ = false;
  double trial_t_ = 0.0;
  Vec3 trial_fairlead_ = Vec3::Zero();
  std::vector<Vec3> seg_f_;    ///< (T + Td) u per element [N]
  std::vector<Vec3> seg_u_;    ///< unit direction per element
  std::vector<double> seg_l_;  ///< stretched length per element [m]
  std::vector<Vec3> bend_f_;   ///< bending force per node [N]
  std::vector<Vec3> node_q_;   ///< tangent per node
  std::vector<double> node_cn_, node_ct_;  ///< drag factors per node [kg/m]
  std::vector<Vec3> sweep_y_, sweep_w_;    ///< block-tridiagonal sweep (substep)
  std::vector<double> sweep_s_;
  // Waves: kinematics at the committed time (0) and at the end of the step being advanced (1).
  std::vector<Vec3> wave_u0_, wave_a0_, wave_u1_, wave_a1_;
  double wave_t1_ = std::numeric_limits<double>::quiet_NaN();  ///< time of wave_*1_ (NaN: none)
  Vec3 fairlead_force_ = Vec3::Zero();
  Counters counters_;
  LineTension tension_;
  double broken_at_s_ = std::numeric_limits<double>::quiet_NaN();
  double relaxed_s_ = 0.0;
};

}  // namespace fowt::mooring
