// `spreading` of a spectral wave system in the case file (docs/case_format.md, "Directional
// spreading"; issue #10): what the reader makes of it, the short-crested twin-hull case, and the
// input errors (each with its key path). The command-line form of the errors (exit 2, file:line)
// is in tests/apps/bad_input_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"
#include "hydro/sea_state.hpp"
#include "io/case_file.hpp"
#include "support/small_cases.hpp"

using namespace fowt;

namespace {

// A minimal valid case (one column, linear mooring) whose one wave system is `wave`.
std::string case_with(const std::string& wave) {
  return fowt::test::column_case_with_wave(wave, "spreading reader test");
}

// The message of the InputError that loading `wave` throws ("" if it loads).
std::string error_of(const std::string& wave) {
  try {
    io::load_case_text(case_with(wave), "spread.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseSpreading, ReadsCos2sAndCosn) {
  const auto a = io::load_case_text(
      case_with("{type: jonswap, hs: 4, tp: 10, direction_deg: 180, "
                "spreading: {type: cos2s, s: 10, n_directions: 11, max_deg: 90}}"),
      "spread.yaml");
  ASSERT_EQ(a.system.waves.size(), 1u);
  const hydro::DirectionalSpreading& s = a.system.waves[0].spreading;
  EXPECT_EQ(s.kind, hydro::SpreadingKind::cos2s);
  EXPECT_EQ(s.exponent, 10.0);
  EXPECT_EQ(s.n_directions, 11);
  EXPECT_NEAR(s.half_range_rad, 0.5 * kPi, 1e-15);
  EXPECT_NEAR(a.system.waves[0].direction_rad, kPi, 1e-15);

  // Defaults: 11 directions over the whole support (180 deg for cos2s, 90 deg for cosn).
  const auto b = io::load_case_text(case_with("{type: ittc, h13: 3, t1: 9, spreading: {type: cosn, n: 2}}"),
                                    "spread.yaml");
  const hydro::DirectionalSpreading& t = b.system.waves[0].spreading;
  EXPECT_EQ(t.kind, hydro::SpreadingKind::cosn);
  EXPECT_EQ(t.exponent, 2.0);
  EXPECT_EQ(t.n_directions, 11);
  EXPECT_NEAR(t.half_range_rad, 0.5 * kPi, 1e-15);
  const auto c = io::load_case_text(
      case_with("{type: white_noise, hs: 1, band_hz: [0.05, 0.2], spreading: {type: cos2s, s: 2}}"), "spread.yaml");
  EXPECT_NEAR(c.system.waves[0].spreading.half_range_rad, kPi, 1e-15);
  // Without `spreading`: unidirectional, as before.
  const auto d = io::load_case_text(case_with("{type: pierson_moskowitz, hs: 2, tp: 8}"), "spread.yaml");
  EXPECT_EQ(d.system.waves[0].spreading.kind, hydro::SpreadingKind::none);
}

TEST(CaseSpreading, ShortCrestedTwinHullCase) {
  // cases/twin_hull/seakeeping/short_crested_ss6.yaml: ITTC SS6 (H1/3 5.00 m, T1 12.4 s), head seas
  // (ship 180 deg, bow at +x -> travelling towards -x: fowtsim direction_deg 180), cos-2s, 150 m.
  const auto c = io::load_case(std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/seakeeping/short_crested_ss6.yaml");
  ASSERT_EQ(c.system.waves.size(), 1u);
  const hydro::WaveSystem& w = c.system.waves[0];
  EXPECT_EQ(w.kind, hydro::WaveKind::ittc);
  EXPECT_EQ(w.height_m, 5.0);
  EXPECT_EQ(w.period_s, 12.4);
  EXPECT_NEAR(w.direction_rad, kPi, 1e-15);
  EXPECT_EQ(w.spreading.kind, hydro::SpreadingKind::cos2s);
  EXPECT_GT(w.spreading.n_directions, 1);
  EXPECT_EQ(c.system.sea.depth_m, 150.0);
}

TEST(CaseSpreading, BadSpreadingIsAnInputErrorWithItsKeyPath) {
  struct Bad {
    std::string wave, key_path, what;
  };
  const std::string p = "environment.waves[0].";
  const std::vector<Bad> bad{
      {"{type: jonswap, hs: 4, tp: 10, spreading: {type: cos2s, s: 10, n_directions: 0}}",
       p + "spreading.n_directions", "must be >= 1"},
      {"{type: jonswap, hs: 4, tp: 10, spreading: {type: cos2s, s: 10, n_directions: -3}}",
       p + "spreading.n_directions", "must be >= 1"},
      {"{type: jonswap, hs: 4, tp: 10, spreading: {type: cos2s, s: 10, n_directions: 2.5}}",
       p + "spreading.n_directions", "expected an integer"},
      {"{type: jonswap, hs: 4, tp: 10, spreading: 10}", p + "spreading", "expected a mapping"},
      {"{type: jonswap, hs: 4, tp: 10, spreading: [cos2s, 10]}", p + "spreading", "expected a mapping"},
      {"{type: jonswap, hs: 4, tp: 10, spreading: {s: 10}}", p + "spreading.type", "missing"},
      {"{type: jonswap, hs: 4, tp: 10, spreading: }", p + "spreading", "empty"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cos2s, s: 0}}", p + "spreading.s", "must be > 0"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cos2s, s: -4}}", p + "spreading.s", "must be > 0"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cosn, n: 0}}", p + "spreading.n", "must be > 0"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cosn}}", p + "spreading.n", "missing"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cosn, s: 2}}", p + "spreading.s", "did you mean 'n'"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cos2, s: 10}}", p + "spreading.type", "did you mean 'cos2s'"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cosm, n: 2}}", p + "spreading.type", "did you mean 'cosn'"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cosn, n: 2, max_deg: 120}}", p + "spreading.max_deg", "(0, 90]"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cos2s, s: 2, max_deg: 0}}", p + "spreading.max_deg", "(0, 180]"},
      {"{type: ittc, h13: 3, t1: 9, spreading: {type: cos2s, s: 2, n_direction: 5}}", p + "spreading.n_direction",
       "did you mean 'n_directions'"},
      {"{type: regular, height: 2, period: 10, spreading: {type: cos2s, s: 2}}", p + "spreading", "spreading applies to jonswap"},
      {"{type: ittc, h13: 3, t1: 9, direction_deg: 400, spreading: {type: cos2s, s: 2}}", p + "direction_deg",
       "[-360, 360]"},
      {"{type: ittc, h13: 3, t1: 9, direction_deg: -361}", p + "direction_deg", "[-360, 360]"},
  };
  for (const Bad& b : bad) {
    const std::string msg = error_of(b.wave);
    ASSERT_FALSE(msg.empty()) << b.wave << " was accepted";
    EXPECT_NE(msg.find("spread.yaml:6: " + b.key_path), std::string::npos) << b.wave << "\n" << msg;
    EXPECT_NE(msg.find(b.what), std::string::npos) << b.wave << "\n" << msg;
  }
}

}  // namespace
