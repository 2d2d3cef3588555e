// Multi-segment lumped-mass lines (LumpedMassLine with MooringLine::segments / connections):
// the element split, the segment stiffnesses of the twin-hull line (cases/twin_hull/mooring/
// four_lines.yaml), the settled line against the quasi-static MultiSegmentLine shape and tensions,
// a clump weight's effect against the quasi-static prediction, the sub-step of mixed elements,
// and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "mooring/lumped_mass_line.hpp"
#include "mooring/quasi_static_mooring.hpp"

using namespace fowt;
using namespace fowt::mooring;

namespace {

LineType type(const char* name, double d, double m, double ea) {
  LineType t;
  t.name = name;
  t.diameter_m = d;
  t.mass_per_length_kgm = m;
  t.ea_N = ea;
  return t;
}

// Twin-hull line L1 (cases/twin_hull/mooring/four_lines.yaml, issue #3): 30 m chain (nominal
// d 0.102, volume-equivalent 0.18370 m, 208.18 kg/m, EA 9.51e10 N), 250 m polyester (0.127;
// 0.10050 m, 10.948 kg/m, EA 4.40e11 N), 25 m soft fibre link (0.120; 0.09701 m, 8.4262 kg/m,
// EA 7.64e7 N); 150 m of water, anchor on the seabed.
MooringEnvironment twin_env() { return {1025.0, 9.80665, 150.0}; }

MooringLine twin_line() {
  MooringLine ln;
  ln.name = "twin.L1";
  ln.anchor_m = Vec3(224.702, 223.702, -150.0);
  ln.fairlead_body_m = Vec3(33.5, 32.5, -8.3);
  ln.segments = {{type("chain", 0.18370, 208.18, 9.51e10), 30.0, 0},
                 {type("polyester", 0.10050, 10.948, 4.40e11), 250.0, 0},
                 {type("fibre_link", 0.09701, 8.4262, 7.64e7), 25.0, 0}};
  ln.seabed_friction = 0.0;
  return ln;
}

// OC4 chain (data/oc4semi/..._MoorDyn.dat) cut at 500 m from the anchor, in the
// suspended part, so that a clump weight there hangs in the water.
MooringEnvironment oc4_env() { return {1025.0, 9.80665, 200.0}; }

MooringLine oc4_split_line(double clump_mass_kg) {
  LineType t = type("main", 0.0766, 113.35, 7.536e8);
  t.cd_normal = 2.0;
  t.cd_axial = 0.4;
  t.ca_normal = 0.8;
  t.ca_axial = 0.25;
  MooringLine ln;
  ln.name = "oc4.split";
  ln.anchor_m = Vec3(-837.6, 0.0, -200.0);
  ln.fairlead_body_m = Vec3(-40.868, 0.0, -14.0);
  ln.segments = {{t, 500.0, 0}, {t, 335.35, 0}};
  ln.connections = {{clump_mass_kg, clump_mass_kg / 7850.0}};  // steel clump
  return ln;
}

double max_offset(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

}  // namespace

// The split of N over the segments and its overrides (lumped_mass_properties.hpp).
TEST(LumpedMassMultiSegment, ElementsPerSegment) {
  const MooringLine ln = twin_line();
  LumpedMassOptions opt;
  opt.n_segments = 20;  // 20 x (30, 250, 25) / 305 = 1.97, 16.39, 1.64 -> 1, 16, 1 + largest remainders
  EXPECT_EQ(elements_per_segment(ln.segments, opt), (std::vector<int>{2, 16, 2}));
  opt.element_length_m = 10.0;  // round(3, 25, 2.5)
  EXPECT_EQ(elements_per_segment(ln.segments, opt), (std::vector<int>{3, 25, 3}));
  std::vector<LineSegment> s = ln.segments;
  s[1].n_elements = 5;
  EXPECT_EQ(elements_per_segment(s, opt), (std::vector<int>{3, 5, 3}));
  opt.element_length_m = 0.0;
  EXPECT_EQ(elements_per_segment(s, opt), (std::vector<int>{11, 5, 9}));  // 15 over 55 m
}

// Reference: the quasi-static MultiSegmentLine (frictionless; itself checked against the single
// catenary and the series stiffness in multi_segment_test.cpp). The segment stiffnesses are the
// source's (four_lines.yaml): EA/L = 31.7e5, 17.6e5, 3056 kN/m. After the relaxation and 20 s of
// free dynamics with the fairlead held, tensions within 1 % and the nodes within 1 % of the depth
// of the quasi-static shape at the same unstretched arc lengths.
TEST(LumpedMassMultiSegment, TwinHullThreeSegmentLineAtRestMatchesQuasiStatic) {
  const MooringLine ln = twin_line();
  LumpedMassOptions opt;
  opt.n_segments = 20;
  LumpedMassLine line(ln, twin_env(), opt);
  const LumpedMassProperties& p = line.properties();
  ASSERT_EQ(p.n, 20);
  const double k_ref[] = {31.7e8, 17.6e8, 3.056e6};  // [N/m]
  for (int s = 0; s < 3; ++s) {
    const int e0 = p.segment_node[static_cast<std::size_t>(s)];
    const double k_seg = line.segment_stiffness_Nm(e0) / p.elements_per_segment[static_cast<std::size_t>(s)];
    EXPECT_NEAR(k_seg, k_ref[s], 1e-3 * k_ref[s]) << "segment " << s;
  }
  for (int k = 1; k <= 400; ++k) line.commit(0.05 * k, RigidMotion{});

  MooringLine qs_line = ln;
  const QuasiStaticMooring qs({qs_line}, twin_env());
  const std::vector<Vec3> ref = qs.line_shape(0, p.elements_per_segment);
  const CatenarySolution& s = qs.line_solution(0);
  const LineTension& T = line.tension();
  const double dmax = max_offset(line.node_positions(), ref);
  std::printf("  twin-hull L1 at rest: fairlead %.0f N (quasi-static %.0f, %+.3f %%), anchor %.0f N (%.0f, %+.3f %%), "
              "largest node offset %.3f m; sub-step %.2e s, relaxed %.0f s\n",
              T.fairlead_N, s.fairlead_tension_N, 100.0 * (T.fairlead_N / s.fairlead_tension_N - 1.0), T.anchor_N,
              s.anchor_tension_N, 100.0 * (T.anchor_N / s.anchor_tension_N - 1.0), dmax, line.substep_s(),
              line.relaxation_time_used_s());
  EXPECT_NEAR(T.fairlead_N, s.fairlead_tension_N, 0.01 * s.fairlead_tension_N);
  EXPECT_NEAR(T.anchor_N, s.anchor_tension_N, 0.01 * s.anchor_tension_N);
  const Vec3 e = (Vec3(ln.anchor_m.x(), ln.anchor_m.y(), 0.0) - Vec3(33.5, 32.5, 0.0)).normalized();
  EXPECT_NEAR(line.fairlead_force_N().dot(e), s.horizontal_N, 0.01 * s.horizontal_N);
  EXPECT_NEAR(-line.fairlead_force_N().z(), s.vertical_N, 0.01 * s.vertical_N);
  EXPECT_LT(dmax, 0.01 * 150.0);
  double vmax = 0.0;
  for (const Vec3& v : line.state().velocity_ms) vmax = std::max(vmax, v.norm());
  EXPECT_LT(vmax, 1e-3);

  // Sub-step of mixed elements: the stiff, light polyester decides; no larger than the polyester
  // alone with the same elements (the connection nodes are not more critical here).
  MooringLine poly = ln;
  poly.segments = {ln.segments[1]};
  poly.segments[0].n_elements = 16;
  poly.anchor_m = Vec3(0.0, 0.0, -150.0);
  poly.fairlead_body_m = Vec3(240.0, 0.0, -20.0);
  LumpedMassOptions o2 = opt;
  o2.relaxation_time_s = 0.0;
  const LumpedMassLine poly_line(poly, twin_env(), o2);
  std::printf("  sub-step: three segments %.3e s, polyester alone %.3e s\n", line.substep_s(), poly_line.substep_s());
  EXPECT_LE(line.substep_s(), poly_line.substep_s() * (1.0 + 1e-12));
  EXPECT_GT(line.substep_s(), 0.5 * poly_line.substep_s());
}

// A clump weight (30 t of steel, net 256 kN) at the connection of the split OC4 chain (N = 40):
// the settled lumped-mass line puts the clump node where the quasi-static MultiSegmentLine does,
// and its drop (with vs without the clump) and the fairlead tension change agree within 2 %.
TEST(LumpedMassMultiSegment, ClumpWeightShiftsShapeAsQuasiStaticPredicts) {
  LumpedMassOptions opt;
  opt.n_segments = 40;
  struct Result { Vec3 lm, qs; double T_lm, T_qs; };
  const auto run = [&](double mass) {
    const MooringLine ln = oc4_split_line(mass);
    const LumpedMassLine line(ln, oc4_env(), opt);
    MooringLine q = ln;
    const QuasiStaticMooring qs({q}, oc4_env());
    const auto& p = line.properties();
    const auto node = static_cast<std::size_t>(p.segment_node[1]);
    const std::vector<Vec3> ref = qs.line_shape(0, p.elements_per_segment);
    return Result{line.node_positions()[node], ref[node], line.tension().fairlead_N,
                  qs.line_solution(0).fairlead_tension_N};
  };
  const Result a = run(0.0), b = run(30000.0);
  const double drop_lm = a.lm.z() - b.lm.z(), drop_qs = a.qs.z() - b.qs.z();
  std::printf("  clump 30 t at 500 m: node z %.2f -> %.2f m (quasi-static %.2f -> %.2f), drop %.3f m vs %.3f m "
              "(%+.2f %%); fairlead %.0f -> %.0f N (quasi-static %.0f -> %.0f)\n",
              a.lm.z(), b.lm.z(), a.qs.z(), b.qs.z(), drop_lm, drop_qs, 100.0 * (drop_lm / drop_qs - 1.0), a.T_lm,
              b.T_lm, a.T_qs, b.T_qs);
  EXPECT_GT(drop_qs, 5.0);  // the clump matters
  EXPECT_NEAR(drop_lm, drop_qs, 0.02 * drop_qs);
  EXPECT_LT((b.lm - b.qs).norm(), 0.01 * 200.0);
  EXPECT_NEAR(b.T_lm, b.T_qs, 0.01 * b.T_qs);
  EXPECT_NEAR(b.T_lm - a.T_lm, b.T_qs - a.T_qs, 0.02 * std::abs(b.T_qs - a.T_qs) + 0.002 * b.T_qs);
}

TEST(LumpedMassMultiSegment, BadInputNamesTheSegment) {
  const auto message = [](const MooringLine& ln) -> std::string {
    try {
      LumpedMassLine line(ln, twin_env(), LumpedMassOptions{});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  MooringLine a = twin_line();
  a.segments[1].length_m = 0.0;
  EXPECT_NE(message(a).find("twin.L1.segments[1].length_m"), std::string::npos) << message(a);
  MooringLine b = twin_line();
  b.segments[2].type.ea_N = 0.0;
  EXPECT_NE(message(b).find("twin.L1.segments[2].type.ea_N"), std::string::npos) << message(b);
  MooringLine c = twin_line();
  c.connections = {{1000.0, 0.0}};  // 3 segments need 2
  EXPECT_NE(message(c).find("twin.L1.connections"), std::string::npos) << message(c);
  MooringLine d = twin_line();
  d.connections = {{-1.0, 0.0}, {}};
  EXPECT_NE(message(d).find("connections[0]"), std::string::npos) << message(d);
}
