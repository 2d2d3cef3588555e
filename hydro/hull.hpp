#pragma once
/// \file The hull model: Morison strip theory, MacCamy-Fuchs, nonlinear hydrostatics, on members.
#include <cstddef>
#include <vector>

#include "core/linear_contribution.hpp"
#include "core/rigid_motion.hpp"
#include "core/wrench.hpp"
#include "hydro/current_profile.hpp"
#include "hydro/hull_definition.hpp"
#include "hydro/member_geometry.hpp"
#include "hydro/sea_environment.hpp"
#include "hydro/wave_field.hpp"
#include "hydro/wave_kinematics_cache.hpp"

namespace fowt::hydro {

/// Where the hull reads incident-wave kinematics: the exact field at the strips' instantaneous
/// positions, or a cache built from `Hull::cache_points` (then `cache` has them in that order).
struct WaveInput {
  const WaveField* field = nullptr;             ///< exact field; not read when `cache` is set; both null = still water
  const WaveKinematicsCache* cache = nullptr;   ///< optional: used when not null
};

/// Per-member load totals about the body reference point, global frame.
struct MemberLoads {
  Wrench drag;       ///< transverse + axial quadratic drag
  Wrench inertia;    ///< Froude-Krylov + diffraction (incident acceleration) terms, incl. end pressure,
                     ///< and the added mass's reaction to the strips' centripetal acceleration
  Wrench buoyancy;   ///< hydrostatic pressure on the instantaneous wetted geometry
};

/// Submerged geometry of the hull at a pose, below a flat water plane z = level.
struct Hydrostatics {
  double volume_m3 = 0.0;
  Vec3 centre_of_buoyancy_m = Vec3::Zero();  ///< global frame
  double waterplane_area_m2 = 0.0;
  Vec3 waterplane_centroid_m = Vec3::Zero(); ///< global frame (z = level)
  double waterplane_ixx_m4 = 0.0;            ///< second moments of the waterplane about its centroid,
  double waterplane_iyy_m4 = 0.0;            ///< global x and y axes
};

/// Output of one evaluation (allocated once by `Hull::make_output`, reused every step).
struct HullOutput {
  Wrench total;                 ///< about the body reference point (excl. the added-mass reaction)
  Mat6 added_mass = Mat6::Zero();  ///< instantaneous added mass about the reference point, global
  std::vector<MemberLoads> members;
};

/// One direction of quadratic drag at one point of the hull, for linearisation: the load there is
/// F = coeff |u| u along `axis`, u = (fluid - body velocity) . axis.
struct DragAxis {
  Vec3 position_m = Vec3::Zero();  ///< load point, global [m]
  Vec3 axis = Vec3::UnitX();       ///< unit direction, global
  double coeff_kgm = 0.0;          ///< [kg/m] (N per (m/s)^2)
};

class Hull {
 public:
  /// Validates the definition (throws InputError naming the member) and builds the strips.
  Hull(HullDefinition def, SeaEnvironment env);

  HullOutput make_output() const;

  /// Loads at time t on the body in motion `body` (reference point = platform reference point).
  /// `ramp` in [0, 1] scales the wave and current kinematics (not the hydrostatics).
  /// The added-mass reaction -A a is NOT in `out.total`: it is returned as `out.added_mass`,
  /// and the coupling puts it on the mass side.
  void evaluate(double t_s, const RigidMotion& body, const WaveInput& waves, const CurrentProfile& current,
                double ramp, HullOutput& out) const;

  /// Submerged volume, centre of buoyancy and waterplane properties at a pose, still water.
  Hydrostatics hydrostatics(const RigidMotion& pose) const;

  /// Linearisation about a pose in still water: added mass, hydrostatic stiffness (buoyancy
  /// part only: waterplane and centre-of-buoyancy terms; gravity is the body's), zero damping.
  LinearContribution linearise(const RigidMotion& pose) const;

  /// The quadratic drag of the wet strips and ends at a pose in still water, one entry per
  /// strip and section axis (circular: two axes normal to the member, same coefficient
  /// 1/2 rho Cd D ds; rectangular: each axis its own) and per wet end with axial drag: the same
  /// coefficients `evaluate` applies. For stochastic / harmonic drag linearisation.
  std::vector<DragAxis> drag_axes(const RigidMotion& pose) const;

  /// Points (global, at `reference_pose`) whose kinematics a WaveKinematicsCache should tabulate,
  /// each asking for the channels the hull reads there (CachePoint::channels): the strips' motion,
  /// the member ends' motion and pressure, the waterline points' elevation.
  std::vector<CachePoint> cache_points(const RigidMotion& reference_pose) const;

  const HullDefinition& definition() const { return def_; }
  const SeaEnvironment& environment() const { return env_; }

 /// Number of strips (over all members, dry ones included); strip i is cache point i.
  std::size_t strip_count() const { return strips_.size(); }
  /// Cache-point index layout (cache_points order): strips [0, n_strips), then the two ends of
  /// member m at n_strips + 2m (end a) and n_strips + 2m + 1 (end b), then the waterline point of
  /// member m at n_strips + 2 n_members + m.
  std::size_t cache_point_count() const { return strips_.size() + 3 * members_.size(); }

  /// Buoyancy of member m alone, nonlinear, below the flat plane z = level_m, about the body
  /// reference point at `pose` (global frame). Zero for flooded members.
  Wrench member_buoyancy(std::size_t m, const RigidMotion& pose, double level_m) const;
  /// Added mass (6x6 about the reference point, global) of the strips and ends wet below the
  /// plane z = level_m at `pose`.
  Mat6 added_mass(const RigidMotion& pose, double level_m) const;

 private:
  /// One end of a member, precomputed constants.
  struct EndData {
    double drag_coeff = 0.0;   ///< 1/2 rho Cd_ax A_end [kg/m]
    double added_mass = 0.0;   ///< ca_ax rho (2/3) pi R_end^3 [kg]
    double fk_area_m2 = 0.0;   ///< Cp A_section (net end-pressure area, plate annulus cancels) [m^2]
  };
  /// Per-member data; per-unit-length constants in the section axes (circular: both the same).
  struct MemberData {
    MemberGeometry body;        ///< geometry in the body frame (relative to the reference point)
    std::size_t first_strip = 0, n_strips = 0;
    Vec3 waterline_body_m = Vec3::Zero();  ///< axis point at SWL at the reference pose (or mid-point)
    /// Exact field: the axis's crossing of the surface refined (a steep member piercing the SWL).
    bool refine_waterline = false;
    bool maccamy_fuchs = false, flooded = false;
    double drag1 = 0.0, drag2 = 0.0;        ///< 1/2 rho Cd D (per section axis) [kg/m^2]
    double inertia1 = 0.0, inertia2 = 0.0;  ///< rho (Cp + Ca) A [kg/m]
    double amass1 = 0.0, amass2 = 0.0;      ///< rho Ca A [kg/m]
    EndData end[2];
    Vec6 f0 = Vec6::Zero();     ///< linear hydrostatics: buoyancy at the reference pose
    Mat6 k0 = Mat6::Zero();     ///< linear hydrostatics: stiffness at the reference pose
  };
  /// The strips of every member, structure of arrays (strip j of the hull is entry j of each).
  struct StripTable {
    std::vector<std::size_t> member;
    std::vector<double> s0, s1;  ///< axial interval [m]
    std::vector<double> ds;      ///< s1 - s0: the wet length when all its sections are wet [m]
    std::size_t size() const { return member.size(); }
    void add(std::size_t m, double a, double b);
  };

  MemberGeometry placed(const MemberData& m, const RigidMotion& pose) const;
  /// The parts of evaluate(), member by member (EvalContext: the sea, the current and the body
  /// of this evaluation, defined in hull.cpp).
  struct EvalContext;
  /// The water level at member `im` (the cached or exact surface elevation at its waterline).
  double member_level(const MemberData& m, const MemberGeometry& g, std::size_t im, const EvalContext& c) const;
  /// Drag and inertia of the wet strips and ends below `level`; their added mass into `added_mass`.
  void member_flow_loads(const MemberData& m, const MemberGeometry& g, std::size_t im, double level,
                         const EvalContext& c, MemberLoads& ml, Mat6& added_mass) const;
  /// The member's ends' axial drag, Froude-Krylov pressure and axial added mass, added to `ml`.
  void end_flow_loads(const MemberData& m, const MemberGeometry& g, std::size_t im, double level, const EvalContext& c,
                      MemberLoads& ml, Mat6& added_mass) const;
  /// Buoyancy of the member's wet volume below `level` (or the linear hydrostatics).
  Wrench member_buoyancy_in(const MemberData& m, const MemberGeometry& g, double level, const EvalContext& c) const;
  /// A strip's transverse added-mass tensor per unit length at the placed geometry g [kg/m].
  static Mat3 unit_added_mass(const MemberData& m, const MemberGeometry& g);
  /// The buoyancy stiffness (linearise's) of members [first, last) alone, about the pose.
  LinearContribution stiffness_only(const RigidMotion& pose, std::size_t first, std::size_t last) const;

  HullDefinition def_;
  SeaEnvironment env_;
  std::vector<MemberData> members_;
  StripTable strips_;
};

}  // namespace fowt::hydro
