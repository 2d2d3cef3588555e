// Hull: construction/validation, strips, added-mass assembly, no-load / no-allocation cases, the
// OC4 low-frequency added mass against WAMIT (marin_semi.1), and evaluate() timing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "hydro/dispersion.hpp"
#include "hydro/hull.hpp"

// The replaced operator new/delete pair malloc/free; GCC's -Wmismatched-new-delete cannot see that.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
// ---- allocation counter (replaces the global operator new for this test binary) ----
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow pair too (std::stable_sort's temporary buffer): otherwise the sanitizer runtime's
// nothrow new meets the free above (AddressSanitizer: alloc-dealloc-mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace fowt::hydro::test {

/// The OC4 DeepCwind semi from the HydroDyn deck
/// (data/oc4semi/NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat, MEMBER JOINTS and
/// MEMBERS tables). The base column (members 5-7) and its cap (23-25) are one member from z = -20
/// to -14. Coefficients: transverse Cd from the deck (DEFINITION.md), Ca = `ca` on every member,
/// and at the base-column bottoms the heave-plate axial drag 4.8 (the deck's AxCd 9.6 in HydroDyn's 1/4 rho AxCd A |v|v) and axial Ca = `ca_plate`.
HullDefinition oc4_hull(double strip_m, double ca, double ca_plate) {
  const double J[45][3] = {{0, 0, 0},
                           {0.00000, 0.00000, -20.00000},   {0.00000, 0.00000, 10.00000},
                           {14.43376, 25.00000, -14.00000}, {14.43376, 25.00000, 12.00000},
                           {-28.86751, 0.00000, -14.00000}, {-28.86751, 0.00000, 12.00000},
                           {14.43376, -25.00000, -14.00000}, {14.43376, -25.00000, 12.00000},
                           {14.43375, 25.00000, -20.00000}, {-28.86750, 0.00000, -20.00000},
                           {14.43375, -25.00000, -20.00000}, {9.23760, 22.00000, 10.00000},
                           {-23.67130, 3.00000, 10.00000},  {-23.67130, -3.00000, 10.00000},
                           {9.23760, -22.00000, 10.00000},  {14.43375, -19.00000, 10.00000},
                           {14.43375, 19.00000, 10.00000},  {4.04145, 19.00000, -17.00000},
                           {-18.47520, 6.00000, -17.00000}, {-18.47520, -6.00000, -17.00000},
                           {4.04145, -19.00000, -17.00000}, {14.43375, -13.00000, -17.00000},
                           {14.43375, 13.00000, -17.00000}, {1.62500, 2.81500, 10.00000},
                           {11.43376, 19.80385, 10.00000},  {-3.25000, 0.00000, 10.00000},
                           {-22.87000, 0.00000, 10.00000},  {1.62500, -2.81500, 10.00000},
                           {11.43376, -19.80385, 10.00000}, {1.62500, 2.81500, -17.00000},
                           {8.43376, 14.60770, -17.00000},  {-3.25000, 0.00000, -17.00000},
                           {-16.87000, 0.00000, -17.00000}, {1.62500, -2.81500, -17.00000},
                           {8.43376, -14.60770, -17.00000}, {1.62500, 2.81500, -16.20000},
                           {11.43376, 19.80385, 9.13000},   {-3.25000, 0.00000, -16.20000},
                           {-22.87000, 0.00000, 9.13000},   {1.62500, -2.81500, -16.20000},
                           {11.43376, -19.80385, 9.13000},  {14.43376, 25.00000, -19.94000},
                           {-28.86751, 0.00000, -19.94000}, {14.43376, -25.00000, -19.94000}};
  struct M { const char* name; int a, b; double d, cd; };
  const M list[] = {{"Main column", 1, 2, 6.5, 0.56},      {"Upper column 1", 3, 4, 12, 0.61},
                    {"Upper column 2", 5, 6, 12, 0.61},    {"Upper column 3", 7, 8, 12, 0.61},
                    {"Base column 1", 9, 3, 24, 0.68},     {"Base column 2", 10, 5, 24, 0.68},
                    {"Base column 3", 11, 7, 24, 0.68},    {"Delta pontoon upper 1", 12, 13, 1.6, 0.63},
                    {"Delta pontoon upper 2", 14, 15, 1.6, 0.63}, {"Delta pontoon upper 3", 16, 17, 1.6, 0.63},
                    {"Delta pontoon lower 1", 18, 19, 1.6, 0.63}, {"Delta pontoon lower 2", 20, 21, 1.6, 0.63},
                    {"Delta pontoon lower 3", 22, 23, 1.6, 0.63}, {"Y pontoon upper 1", 24, 25, 1.6, 0.63},
                    {"Y pontoon upper 2", 26, 27, 1.6, 0.63}, {"Y pontoon upper 3", 28, 29, 1.6, 0.63},
                    {"Y pontoon lower 1", 30, 31, 1.6, 0.63}, {"Y pontoon lower 2", 32, 33, 1.6, 0.63},
                    {"Y pontoon lower 3", 34, 35, 1.6, 0.63}, {"Cross brace 1", 36, 37, 1.6, 0.63},
                    {"Cross brace 2", 38, 39, 1.6, 0.63},  {"Cross brace 3", 40, 41, 1.6, 0.63}};
  HullDefinition def;
  for (const M& m : list) {
    MemberDefinition d;
    d.name = m.name;
    d.end_a_m = Vec3(J[m.a][0], J[m.a][1], J[m.a][2]);
    d.end_b_m = Vec3(J[m.b][0], J[m.b][1], J[m.b][2]);
    d.diameter_m = m.d;
    d.cd = m.cd;
    d.ca = ca;
    d.cp = 1.0;
    d.strip_length_m = strip_m;
    if (m.d == 24) {
      d.end_a.cd_axial = 4.8;
      d.end_a.ca_axial = ca_plate;
    }
    def.members.push_back(d);
  }
  return def;
}

SeaEnvironment oc4_sea() { return SeaEnvironment{1025.0, 9.80665, 200.0, 0.0}; }

}  // namespace fowt::hydro::test

namespace fowt::hydro {
namespace {

MemberDefinition cylinder(const Vec3& a, const Vec3& b, double d) {
  MemberDefinition m;
  m.name = "cyl";
  m.end_a_m = a;
  m.end_b_m = b;
  m.diameter_m = d;
  m.strip_length_m = 1.0;
  return m;
}

TEST(HullConstruction, ErrorNamesMemberAndExpectation) {
  HullDefinition def;
  def.members.push_back(cylinder({0, 0, -10}, {0, 0, 5}, 2.0));
  MemberDefinition bad = cylinder({0, 0, -10}, {0, 0, 5}, -2.0);
  bad.name = "Base column 1";
  def.members.push_back(bad);
  try {
    Hull h(def, SeaEnvironment{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hull.members[1] (Base column 1): diameter must be > 0, got -2"),
              std::string::npos)
        << e.what();
  }
}

TEST(HullConstruction, RejectsEachBadInput) {
  auto expect_error = [](MemberDefinition m, const char* text) {
    HullDefinition def;
    def.members.push_back(m);
    try {
      Hull h(def, SeaEnvironment{});
      ADD_FAILURE() << "expected InputError for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  MemberDefinition m = cylinder({0, 0, -10}, {0, 0, -10}, 2.0);
  expect_error(m, "distinct");
  m = cylinder({0, 0, -10}, {0, 0, 5}, 2.0);
  m.strip_length_m = 0.0;
  expect_error(m, "strip length must be > 0");
  m = cylinder({0, 0, -10}, {0, 0, 5}, 2.0);
  m.cd = -0.1;
  expect_error(m, "cd must be >= 0");
  m = cylinder({0, 0, -10}, {0, 0, 5}, 2.0);
  m.end_a.plate_diameter_m = 1.0;
  expect_error(m, "plate diameter");
  m = cylinder({0, 0, -210}, {0, 0, 5}, 2.0);
  expect_error(m, "below the seabed");
  m = cylinder({0, 0, -10}, {0, 0, 5}, 2.0);
  m.shape = MemberShape::rectangular;
  m.width_m = 1.0;
  m.height_m = 0.0;
  expect_error(m, "height must be > 0");
}

TEST(HullConstruction, StripsNoLongerThanRequested) {
  HullDefinition def;
  MemberDefinition m = cylinder({0, 0, -10}, {0, 0, 0.5}, 2.0);
  m.strip_length_m = 2.0;
  def.members.push_back(m);
  Hull h(def, SeaEnvironment{});
  EXPECT_EQ(h.strip_count(), 6u);  // ceil(10.5 / 2)
  EXPECT_EQ(h.cache_point_count(), 6u + 3u);
  EXPECT_EQ(h.cache_points(RigidMotion{}).size(), h.cache_point_count());
}

// A single submerged strip at offset r: the assembled 6x6 must give the same wrench as applying
// -m a_point at the strip centre, m = rho Ca A ds (I - t t^T), a_point = a0 + alpha x r
// (rigid-body kinematics; force_at from core/wrench.hpp).
TEST(HullAddedMass, StripAtOffsetMatchesPointMassWrench) {
  const SeaEnvironment env;
  HullDefinition def;
  const Vec3 a(3.0, -2.0, -15.0), b(5.0, -1.0, -14.5);  // one strip (length 2.29 m < strip length)
  MemberDefinition m = cylinder(a, b, 1.2);
  m.ca = 0.8;
  m.strip_length_m = 5.0;
  def.members.push_back(m);
  Hull hull(def, env);
  RigidMotion body;
  body.position_m = Vec3(0.5, 0.2, -0.3);
  body.orientation = rotation_from_euler(0.1, -0.05, 0.3);
  body.acceleration_ms2 = Vec3(0.3, -0.7, 0.2);
  body.alpha_rads2 = Vec3(0.05, 0.02, -0.03);
  HullOutput out = hull.make_output();
  hull.evaluate(0.0, body, WaveInput{}, CurrentProfile{}, 1.0, out);

  const Vec3 r = body.orientation * (0.5 * (a + b));
  const Vec3 t = body.orientation * (b - a).normalized();
  const double ds = (b - a).norm();
  const Mat3 mt = env.density_kgm3 * 0.8 * kPi * 0.36 * ds * (Mat3::Identity() - t * t.transpose());
  const Vec3 ap = body.acceleration_ms2 + body.alpha_rads2.cross(r);
  const Wrench expected = force_at(-mt * ap, r);
  Vec6 acc;
  acc << body.acceleration_ms2, body.alpha_rads2;
  const Vec6 got = -out.added_mass * acc;
  EXPECT_LT((got - to_vector(expected)).norm(), 1e-9 * to_vector(expected).norm());
  // Symmetric, as an added-mass matrix of a potential-flow-like model must be.
  EXPECT_LT((out.added_mass - out.added_mass.transpose()).norm(), 1e-9 * out.added_mass.norm());
}

// A submerged member of four strips on a rotating, accelerating body: the assembled 6x6 (gathered
// per member as moments of the strips' offsets) gives the same wrench as -m (a0 + alpha x r_j) at
// each strip centre r_j, and the member's inertia load in still water is the strips' centripetal
// reaction, -m (w x (w x r_j)) at each r_j (m = rho Ca A ds (I - t t^T), ds = L / 4).
TEST(HullAddedMass, StripsMatchTheirPointMassWrenchesAndCentripetalReaction) {
  const SeaEnvironment env;
  HullDefinition def;
  const Vec3 a(-6.0, 4.0, -20.0), b(4.0, -2.0, -16.0);
  MemberDefinition m = cylinder(a, b, 1.6);
  m.ca = 0.9;
  m.cd = 0.0;
  m.strip_length_m = 0.26 * (b - a).norm();  // four strips
  def.members.push_back(m);
  Hull hull(def, env);
  ASSERT_EQ(hull.strip_count(), 4u);
  RigidMotion body;
  body.position_m = Vec3(0.5, 0.2, -0.3);
  body.orientation = rotation_from_euler(0.1, -0.05, 0.3);
  body.omega_rads = Vec3(0.04, -0.1, 0.07);
  body.acceleration_ms2 = Vec3(0.3, -0.7, 0.2);
  body.alpha_rads2 = Vec3(0.05, 0.02, -0.03);
  HullOutput out = hull.make_output();
  hull.evaluate(0.0, body, WaveInput{}, CurrentProfile{}, 1.0, out);

  const Vec3 t = body.orientation * (b - a).normalized();
  const double ds = 0.25 * (b - a).norm();
  const Mat3 mt = env.density_kgm3 * 0.9 * kPi * 0.64 * ds * (Mat3::Identity() - t * t.transpose());
  Wrench expected, centripetal;
  for (int j = 0; j < 4; ++j) {
    const Vec3 r = body.orientation * (a + (j + 0.5) * 0.25 * (b - a));
    expected += force_at(-mt * (body.acceleration_ms2 + body.alpha_rads2.cross(r)), r);
    centripetal += force_at(-mt * body.omega_rads.cross(body.omega_rads.cross(r)), r);
  }
  Vec6 acc;
  acc << body.acceleration_ms2, body.alpha_rads2;
  EXPECT_LT((-out.added_mass * acc - to_vector(expected)).norm(), 1e-9 * to_vector(expected).norm());
  EXPECT_LT((out.added_mass - out.added_mass.transpose()).norm(), 1e-9 * out.added_mass.norm());
  EXPECT_LT((to_vector(out.members[0].inertia) - to_vector(centripetal)).norm(), 1e-9 * to_vector(centripetal).norm());
}

TEST(HullEvaluate, DryMemberCarriesNothingAndNoAllocation) {
  HullDefinition def;
  MemberDefinition m = cylinder({0, 0, 2}, {10, 0, 3}, 1.0);  // above the still-water level
  m.cd = 1.0;
  m.ca = 1.0;
  m.end_a.ca_axial = 1.0;
  def.members.push_back(m);
  def.members.push_back(cylinder({0, 0, -10}, {0, 0, 5}, 2.0));  // a wet one, to exercise the loops
  def.members.back().cd = 1.0;
  def.members.back().ca = 1.0;
  Hull hull(def, SeaEnvironment{});
  HullOutput out = hull.make_output();
  RigidMotion body;
  body.velocity_ms = Vec3(0.5, 0.1, 0.0);
  CurrentProfile cur;
  cur.kind = CurrentKind::uniform;
  cur.surface_speed_ms = 1.0;
  const long before = g_allocations.load();
  hull.evaluate(1.0, body, WaveInput{}, cur, 1.0, out);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(to_vector(out.members[0].drag).norm(), 0.0);
  EXPECT_EQ(to_vector(out.members[0].inertia).norm(), 0.0);
  EXPECT_EQ(to_vector(out.members[0].buoyancy).norm(), 0.0);
  EXPECT_GT(to_vector(out.members[1].drag).norm(), 0.0);
  // Only the wet member's added mass: zero if that member is removed.
  HullDefinition dry;
  dry.members.push_back(m);
  Hull hd(dry, SeaEnvironment{});
  HullOutput od = hd.make_output();
  hd.evaluate(1.0, body, WaveInput{}, cur, 1.0, od);
  EXPECT_EQ(od.added_mass.norm(), 0.0);
  EXPECT_EQ(to_vector(od.total).norm(), 0.0);
}

// Low-frequency added mass of the OC4 strips vs WAMIT (OpenFAST r-test's marin_semi.1, not copied:
// data/oc4semi/README.md; WAMIT writes the zero-frequency (infinite-period) limit with PER = -1 and the
// infinite-frequency limit with PER = 0; dimensional = rho * value, L = 1).
// Coefficients: Ca = 1 on every member (2D potential flow of a circle); heave plates (base-column
// bottoms, D = 24 m): axial added mass of a thin circular disc, (8/3) rho R^3 (Lamb, Hydrodynamics
// sec. 108; DNV-RP-C205 Table D-2: C_A = 2/pi on V_R = 4/3 pi R^3), i.e. ca_axial = 4/pi in
// HydroDyn's rho (2/3) pi R^3 normalisation.
TEST(HullOc4, LowFrequencyAddedMassVsWamit) {
  const SeaEnvironment env = test::oc4_sea();
  const double ca_plate = 4.0 / kPi;
  Hull hull(test::oc4_hull(1.0, 1.0, ca_plate), env);
  const Mat6 A = hull.linearise(RigidMotion{}).mass;
  const double rho = env.density_kgm3;
  const double a11_wamit = rho * 8.526887e3, a33_wamit = rho * 1.462155e4, a55_wamit = rho * 7.440574e6;
  std::printf("OC4 added mass (Ca=1, plate ca_ax=4/pi): A11 %.4e (WAMIT %.4e, ratio %.3f)  A33 %.4e (WAMIT %.4e, "
              "ratio %.3f)  A55 %.4e (WAMIT %.4e, ratio %.3f)  A15 %.4e (WAMIT %.4e)\n",
              A(0, 0), a11_wamit, A(0, 0) / a11_wamit, A(2, 2), a33_wamit, A(2, 2) / a33_wamit, A(4, 4), a55_wamit,
              A(4, 4) / a55_wamit, A(0, 4), rho * -1.049548e5);
  // Heave: the plates dominate; strip theory + thin-disc plates within 10% of WAMIT.
  EXPECT_NEAR(A(2, 2) / a33_wamit, 1.0, 0.10);
  // Surge: the 2D Ca = 1 strip sum, checked against its closed form rho Ca pi R^2 L_wet summed by
  // hand over the wet lengths (columns: 20, 3 x 14, 3 x 6 m; pontoons/braces from the geometry).
  // It is NOT close to WAMIT (x1.6, see the printout): 2D Ca = 1 overestimates the short, fat base
  // columns (6 m tall, 24 m wide). The OC4 case therefore calibrates their transverse Ca; that case
  // is checked against WAMIT in tests/io/oc4_case_test.cpp.
  double a11_closed = rho * kPi * (3.25 * 3.25 * 20 + 3 * 36.0 * 14 + 3 * 144.0 * 6);
  for (const MemberDefinition& m : test::oc4_hull(1.0, 1.0, ca_plate).members) {
    if (m.diameter_m != 1.6) continue;
    const Vec3 d = m.end_b_m - m.end_a_m;
    double wet = d.norm();
    if (std::max(m.end_a_m.z(), m.end_b_m.z()) > 0.0) {
      if (std::min(m.end_a_m.z(), m.end_b_m.z()) > 0.0) continue;
      wet *= -std::min(m.end_a_m.z(), m.end_b_m.z()) / std::abs(d.z());
    }
    const Vec3 t = d.normalized();
    a11_closed += rho * kPi * 0.64 * wet * (1.0 - t.x() * t.x());
  }
  EXPECT_NEAR(A(0, 0) / a11_closed, 1.0, 1e-3);  // strip cut at the waterline: exact to rounding
}

TEST(HullOc4, EvaluateTimingWithCache) {
  const SeaEnvironment env = test::oc4_sea();
  Hull hull(test::oc4_hull(1.5, 1.0, 4.0 / kPi), env);
  std::vector<WaveComponent> comps;
  for (int i = 0; i < 50; ++i) {
    const double w = 0.3 + 0.02 * i;
    comps.push_back({0.1, w, wavenumber(w, env.depth_m, env.gravity_ms2), 0.7 * i, 0.0});
  }
  WaveField field(comps, env, Stretching::wheeler);
  WaveKinematicsCache cache(field, hull.cache_points(RigidMotion{}), 30.0, 0.25);
  HullOutput out = hull.make_output();
  RigidMotion body;
  body.position_m = Vec3(1.0, 0.0, 0.2);
  body.orientation = rotation_from_euler(0.0, 0.04, 0.0);
  body.velocity_ms = Vec3(0.3, 0, 0.1);
  CurrentProfile cur;
  cur.kind = CurrentKind::uniform;
  cur.surface_speed_ms = 0.5;
  const int n = 2000;
  // The table's samples are made at its first look-up (one block for this 30 s run): that
  // allocates, once; the evaluations after it allocate nothing.
  hull.evaluate(0.0, body, WaveInput{&field, &cache}, cur, 1.0, out);
  const long before = g_allocations.load();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) hull.evaluate(0.01 * i, body, WaveInput{&field, &cache}, cur, 1.0, out);
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(g_allocations.load() - before, 0);
  std::printf("OC4 evaluate() with cache, %zu strips: %.1f us per call\n", hull.strip_count(),
              std::chrono::duration<double, std::micro>(t1 - t0).count() / n);
  EXPECT_TRUE(std::isfinite(out.total.force_N.norm()));
}

}  // namespace
}  // namespace fowt::hydro
