// The twin-hull semi case files (cases/twin_hull/, issue #2) as a user runs them, against the
// closed-form hydrostatics of boxes. The geometry is a union of rectangular prisms that touch but
// do not overlap (pontoons z -18 .. -8.3, columns -8.3 .. +10.7), so every quantity below has an
// exact closed form:
//   box hydrostatics: V = sum of L B T of the submerged boxes, A_wp = sum of the column areas,
//   KB = volume-weighted centroid height of the submerged boxes, I_T, I_L of the waterplane by the
//   parallel-axis theorem, BM = I / V, GM = KB + BM - KG
//   (Biran, Ship Hydrostatics and Stability, 2nd ed., ch. 2 (areas, volumes, centroids) and
//   ch. 3-4 (metacentre, BM = I/V, GM));
//   heave natural period of an undamped mass-spring, T = 2 pi sqrt((m + A33) / (rho g A_wp))
//   (e.g. Faltinsen, Sea Loads on Ships and Offshore Structures, 1990, ch. 3, or Newman, Marine
//   Hydrodynamics, 1977, 6.17).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "coupling/output_sink.hpp"
#include "coupling/assembly.hpp"
#include "analysis/simulation.hpp"
#include "hydro/hull.hpp"
#include "io/case_file.hpp"
#include "structure/mass_properties.hpp"

using namespace fowt;

namespace {

const std::string kCases = std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/";

// Geometry of issue #2 (cases/twin_hull/twin_hull_platform.yaml).
constexpr double kPontoonL = 104.0, kPontoonB = 13.0, kPontoonH = 9.7;  // length, width, depth [m]
constexpr double kColumnSide = 13.0;                                    // square columns [m]
constexpr double kDraft = 18.0;                                         // keel at z = -18 [m]
constexpr double kColumnX = 27.0, kColumnY = 26.0;                      // column centres (+-x, +-y) [m]
constexpr double kGmT = 2.3;                                            // target GM_T [m]

struct Box {
  double V, V_pontoons, V_columns, KB, A_wp, I_T, I_L, BM_T, BM_L, KG, GM_L;
};

Box box_hydrostatics() {
  Box b;
  b.V_pontoons = 2.0 * kPontoonL * kPontoonB * kPontoonH;                       // 26,228.8 m^3
  const double column_draft = kDraft - kPontoonH;                               // 8.3 m
  b.V_columns = 4.0 * kColumnSide * kColumnSide * column_draft;                 // 5,610.8 m^3
  b.V = b.V_pontoons + b.V_columns;                                             // 31,839.6 m^3
  // Centroids above the keel: pontoons at half their depth, the columns' wet part at its middle.
  b.KB = (b.V_pontoons * 0.5 * kPontoonH + b.V_columns * (kPontoonH + 0.5 * column_draft)) / b.V;
  const double a = kColumnSide * kColumnSide;
  const double i0 = std::pow(kColumnSide, 4) / 12.0;  // own second moment of one 13 x 13 square
  b.A_wp = 4.0 * a;
  b.I_T = 4.0 * (i0 + a * kColumnY * kColumnY);  // about the x axis (transverse stability)
  b.I_L = 4.0 * (i0 + a * kColumnX * kColumnX);  // about the y axis (longitudinal)
  b.BM_T = b.I_T / b.V;
  b.BM_L = b.I_L / b.V;
  b.KG = b.KB + b.BM_T - kGmT;  // the case puts the cg where GM_T = 2.3 m
  b.GM_L = b.KB + b.BM_L - b.KG;
  return b;
}

/// Keeps the rows of a run in memory.
class MemorySink final : public coupling::OutputSink {
 public:
  void begin(const std::vector<coupling::ChannelInfo>& channels) override { channels_ = channels; }
  void row(const std::vector<double>& values) override { rows_.push_back(values); }
  void flush() override {}

  std::vector<double> column(const std::string& name) const {
    std::vector<double> out;
    for (std::size_t k = 0; k < channels_.size(); ++k) {
      if (channels_[k].name != name) continue;
      for (const auto& r : rows_) out.push_back(r[k]);
    }
    return out;
  }

 private:
  std::vector<coupling::ChannelInfo> channels_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace

TEST(TwinHullCase, AllCasesLoad) {
  for (const char* name : {"free_decay_heave.yaml", "free_decay_roll.yaml", "regular_waves_beam.yaml",
                           "irregular_ittc_ss5.yaml"}) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW({
      const io::LoadedCase c = io::load_case(kCases + name);
      EXPECT_EQ(c.system.hull.members.size(), 6u);
      EXPECT_DOUBLE_EQ(c.system.sea.depth_m, 150.0);
      EXPECT_TRUE(fowt::mooring::has_mooring(c.system.mooring));
    });
  }
}

TEST(TwinHullCase, DisplacedVolumeIsTheBoxVolume) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const hydro::Hydrostatics hs = hull.hydrostatics(RigidMotion{});
  const Box b = box_hydrostatics();
  std::printf("twin hull: V %.4f m^3 (box %.4f = pontoons %.1f + columns %.1f)\n", hs.volume_m3, b.V, b.V_pontoons,
              b.V_columns);
  EXPECT_NEAR(b.V, 31839.6, 1e-9);  // the arithmetic quoted in the case file
  EXPECT_NEAR(hs.volume_m3, b.V, 1e-6 * b.V);
}

TEST(TwinHullCase, WaterplaneAreaAndSecondMoments) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const hydro::Hydrostatics hs = hull.hydrostatics(RigidMotion{});
  const Box b = box_hydrostatics();
  std::printf("twin hull: A_wp %.4f (box %.1f)  Ixx %.2f (box %.2f)  Iyy %.2f (box %.2f) m^4\n", hs.waterplane_area_m2,
              b.A_wp, hs.waterplane_ixx_m4, b.I_T, hs.waterplane_iyy_m4, b.I_L);
  EXPECT_NEAR(hs.waterplane_area_m2, 4.0 * 169.0, 1e-9 * b.A_wp);
  EXPECT_NEAR(hs.waterplane_centroid_m.x(), 0.0, 1e-9);
  EXPECT_NEAR(hs.waterplane_centroid_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(hs.waterplane_ixx_m4, b.I_T, 1e-9 * b.I_T);
  EXPECT_NEAR(hs.waterplane_iyy_m4, b.I_L, 1e-9 * b.I_L);
}

TEST(TwinHullCase, CentreOfBuoyancyFromTheBoxCentroids) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const hydro::Hydrostatics hs = hull.hydrostatics(RigidMotion{});
  const Box b = box_hydrostatics();
  std::printf("twin hull: KB %.5f m (box %.5f), z_B %.5f\n", hs.centre_of_buoyancy_m.z() + kDraft, b.KB,
              hs.centre_of_buoyancy_m.z());
  EXPECT_NEAR(hs.centre_of_buoyancy_m.x(), 0.0, 1e-9);
  EXPECT_NEAR(hs.centre_of_buoyancy_m.y(), 0.0, 1e-9);
  EXPECT_NEAR(hs.centre_of_buoyancy_m.z(), b.KB - kDraft, 1e-6);
}

// C44 of the whole body, upright, about the reference point on the SWL: buoyancy part
// rho g (I_T + V z_B) from Hull::linearise, gravity part -m g z_G; C44 = rho g V GM_T when m = rho V.
TEST(TwinHullCase, MetacentricHeightsFromTheStiffness) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const structure::MassProperties mp = structure::MassProperties::combine(c.system.masses);
  const double rho = c.system.sea.density_kgm3, g = c.system.sea.gravity_ms2;
  const double V = hull.hydrostatics(RigidMotion{}).volume_m3;
  const Mat6 K = hull.linearise(RigidMotion{}).stiffness;
  const double c44 = K(3, 3) - mp.mass_kg * g * mp.cog_m.z();
  const double c55 = K(4, 4) - mp.mass_kg * g * mp.cog_m.z();
  const double gm_t = c44 / (rho * g * V), gm_l = c55 / (rho * g * V);
  const Box b = box_hydrostatics();
  std::printf("twin hull: BM_T %.4f  BM_L %.4f  KG %.5f (case %.5f)  GM_T %.5f (target %.2f)  GM_L %.5f (box %.5f)\n",
              b.BM_T, b.BM_L, b.KG, mp.cog_m.z() + kDraft, gm_t, kGmT, gm_l, b.GM_L);
  EXPECT_NEAR(gm_t, kGmT, 1e-3);
  EXPECT_NEAR(gm_l, b.GM_L, 1e-3);
  // Heave stiffness: rho g A_wp; no roll-pitch coupling for a doubly symmetric waterplane.
  EXPECT_NEAR(K(2, 2), rho * g * b.A_wp, 1e-9 * rho * g * b.A_wp);
  EXPECT_NEAR(K(3, 4), 0.0, 1e-6 * K(3, 3));
}

TEST(TwinHullCase, MassBalancesTheModelledDisplacement) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const structure::MassProperties mp = structure::MassProperties::combine(c.system.masses);
  const double rho = c.system.sea.density_kgm3;
  const Box b = box_hydrostatics();
  std::printf("twin hull: mass %.1f kg, rho V %.1f kg (source displacement 31,636 t: box +%.2f %%)\n", mp.mass_kg,
              rho * b.V, 100.0 * (rho * b.V / 31636e3 - 1.0));
  EXPECT_NEAR(mp.mass_kg, rho * b.V, 1e-9 * rho * b.V);  // heave equilibrium at zero offset, no preload
  EXPECT_NEAR(mp.cog_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(mp.cog_m.y(), 0.0, 1e-12);
  // Radii of gyration about the cg (source): 26.0 / 26.125 / 26.125 m, I = m k^2.
  const double k[3] = {26.0, 26.125, 26.125};
  for (int i = 0; i < 3; ++i) {
    const double expect = mp.mass_kg * k[i] * k[i];
    EXPECT_NEAR(mp.inertia_cog_kgm2(i, i), expect, 1e-6 * expect) << "axis " << i;
  }
  // And the platform floats: buoyancy minus weight at rest is zero (to the precision of the mass).
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const double net = rho * c.system.sea.gravity_ms2 * hull.hydrostatics(RigidMotion{}).volume_m3 -
                     mp.mass_kg * c.system.sea.gravity_ms2;
  EXPECT_NEAR(net, 0.0, 1e-9 * mp.mass_kg * c.system.sea.gravity_ms2);
}

// The case as `fowtsim run` runs it (all six DOFs free, HHT, Morison drag on): the heave period
// from the zero crossings against T = 2 pi sqrt((m + A33) / (rho g A_wp)), A33 the strips' heave
// added mass. The vertical column walls keep the waterplane constant and the pontoons stay
// submerged, so the only departures are the quadratic drag (damping ratio ~ 2 %, period change
// ~ 0.02 %) and the integrator.
TEST(TwinHullCase, HeaveFreeDecayPeriod) {
  io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  c.system.sim.t_end_s = 130.0;  // six periods, enough for the test (the case runs 200 s)
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const structure::MassProperties mp = structure::MassProperties::combine(c.system.masses);
  const double rho = c.system.sea.density_kgm3, g = c.system.sea.gravity_ms2;
  const double a33 = hull.linearise(RigidMotion{}).mass(2, 2);
  const double c33 = rho * g * hull.hydrostatics(RigidMotion{}).waterplane_area_m2;
  const double t_expect = 2.0 * kPi * std::sqrt((mp.mass_kg + a33) / c33);

  const auto t0 = std::chrono::steady_clock::now();
  analysis::Simulation sim(c.system);
  MemorySink sink;
  sim.run(sink);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<double> t = sink.column("Time"), z = sink.column("PtfmHeave");
  ASSERT_EQ(t.size(), z.size());
  ASSERT_GT(t.size(), 100u);
  EXPECT_NEAR(z.front(), 1.5, 1e-12);

  // Downward zero crossings, linearly interpolated (the equilibrium is at zero heave).
  std::vector<double> crossings;
  for (std::size_t i = 1; i < z.size(); ++i)
    if (z[i - 1] > 0.0 && z[i] <= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * z[i - 1] / (z[i - 1] - z[i]));
  ASSERT_GE(crossings.size(), 4u);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  double z_max_late = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (t[i] > t.back() - t_expect) z_max_late = std::max(z_max_late, std::abs(z[i]));
  std::printf("twin hull heave decay: A33 %.4e kg, T %.3f s (closed form %.3f s, %+.2f %%), %zu crossings, "
              "last-cycle amplitude %.3f m, run %.2f s wall\n",
              a33, period, t_expect, 100.0 * (period / t_expect - 1.0), crossings.size(), z_max_late, wall);
  EXPECT_NEAR(period, t_expect, 0.02 * t_expect);
  // It decays (drag) but slowly, and stays a pure heave motion by symmetry.
  EXPECT_LT(z_max_late, 1.5);
  EXPECT_GT(z_max_late, 0.5);
  for (const char* ch : {"PtfmSurge", "PtfmSway", "PtfmRoll", "PtfmPitch"}) {
    double worst = 0.0;
    for (double v : sink.column(ch)) worst = std::max(worst, std::abs(v));
    EXPECT_LT(worst, 1e-6) << ch;
  }
}

// The strips' added mass against its closed form (the coefficients of twin_hull_platform.yaml times
// rho times the section area times the wet length, summed by hand), and the natural periods of the
// linear placeholder mooring quoted in twin_hull_mooring.yaml.
TEST(TwinHullCase, StripAddedMassAndMooringPeriods) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const structure::MassProperties mp = structure::MassProperties::combine(c.system.masses);
  const double rho = c.system.sea.density_kgm3;
  const Mat6 A = hull.linearise(RigidMotion{}).mass;
  const double area_p = kPontoonB * kPontoonH, area_c = kColumnSide * kColumnSide;
  const double wet_c = kDraft - kPontoonH;
  const double r_end = std::sqrt(area_p / kPi), end_am = 1.08 * rho * (2.0 / 3.0) * kPi * std::pow(r_end, 3);
  const double col = rho * 1.19 * area_c * wet_c;                 // one column, either horizontal axis
  const double a11 = 4.0 * col + 4.0 * end_am;                    // columns + pontoon ends (axial)
  const double a22 = 4.0 * col + 2.0 * rho * 0.94 * area_p * kPontoonL;
  const double a33 = 2.0 * rho * 1.54 * area_p * kPontoonL;
  // Pontoon sway strips in yaw: each 1 m strip is a point added mass at its centre, so the sum is
  // the midpoint rule of int x^2 dx over [-L/2, L/2]: sum x_i^2 ds = L (L^2 - ds^2) / 12.
  const double ds = 1.0;  // hull.strip_length
  const double a66 = 4.0 * col * (kColumnX * kColumnX + kColumnY * kColumnY) +
                     2.0 * rho * 0.94 * area_p * kPontoonL * (kPontoonL * kPontoonL - ds * ds) / 12.0 +
                     4.0 * end_am * kColumnY * kColumnY;
  EXPECT_NEAR(A(0, 0), a11, 1e-9 * a11);
  EXPECT_NEAR(A(1, 1), a22, 1e-9 * a22);
  EXPECT_NEAR(A(2, 2), a33, 1e-9 * a33);
  EXPECT_NEAR(A(5, 5), a66, 1e-9 * a66);
  const Mat6 K = fowt::coupling::build_mooring(c.system)->linearise(RigidMotion{}).stiffness;
  const double m = mp.mass_kg, izz = mp.inertia_cog_kgm2(2, 2);
  const double t1 = 2.0 * kPi * std::sqrt((m + A(0, 0)) / K(0, 0)), t2 = 2.0 * kPi * std::sqrt((m + A(1, 1)) / K(1, 1));
  const double t6 = 2.0 * kPi * std::sqrt((izz + A(5, 5)) / K(5, 5));
  std::printf("twin hull: A11 %.4e A22 %.4e A33 %.4e A44 %.4e A55 %.4e A66 %.4e; mooring periods surge %.1f s, "
              "sway %.1f s, yaw %.1f s\n",
              A(0, 0), A(1, 1), A(2, 2), A(3, 3), A(4, 4), A(5, 5), t1, t2, t6);
  EXPECT_GT(t1, 100.0);
  EXPECT_LT(t1, 150.0);
}
