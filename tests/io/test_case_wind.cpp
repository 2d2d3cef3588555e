// The case file's `wind:` section (docs/wind.md): parsed into fields, and every bad input reported
// with file, line and key path.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>

#include "aero/full_field_wind.hpp"
#include "aero/steady_wind.hpp"
#include "aero/wind_gust.hpp"
#include "core/error.hpp"
#include "io/case_wind.hpp"
#include "io/yaml_node.hpp"

using namespace fowt;

namespace {

const std::string kFormats = std::string(FOWT_REFERENCE_DIR) + "/formats/";

struct Parsed {
  std::shared_ptr<const aero::WindField> field;
  ErrorList errs;
  std::string all() const { return errs.empty() ? std::string() : errs.format(); }
};

/// Parses the `wind:` section of `yaml` as if it were the case file `case_file`.
std::unique_ptr<Parsed> parse(const std::string& yaml, const std::string& case_file = "case.yaml") {
  auto out = std::make_unique<Parsed>();
  const YAML::Node root = YAML::Load(yaml);
  io::Node top(root, "", std::make_shared<const std::string>(case_file), &out->errs);
  io::Node wind = top.child("wind");
  const aero::WindDefinition def = io::parse_wind(wind, case_file);
  out->field = aero::has_wind(def) ? aero::make_wind(def) : nullptr;
  return out;
}

bool contains(const std::string& s, const std::string& needle) { return s.find(needle) != std::string::npos; }

TEST(CaseWind, SteadyWithShearDirectionAndUpflow) {
  const auto p = parse(R"(
wind:
  type: steady
  speed_mps: 11.4
  reference_height_m: 90
  shear_exponent: 0.14
  direction_deg: 30
  upflow_deg: 4
)");
  ASSERT_TRUE(p->errs.empty()) << p->all();
  ASSERT_TRUE(p->field);
  const auto* s = dynamic_cast<const aero::SteadyWind*>(p->field.get());
  ASSERT_NE(s, nullptr);
  EXPECT_DOUBLE_EQ(s->reference_speed(), 11.4);
  // Closed form: U (z/90)^0.14 [cos 4 cos 30, cos 4 sin 30, sin 4] (degrees at the edge, radians inside).
  const Vec3 v = s->velocity(0.0, Vec3(0, 0, 60.0));
  const double u = 11.4 * std::pow(60.0 / 90.0, 0.14);
  EXPECT_NEAR(v.x(), u * std::cos(4 * kDegToRad) * std::cos(30 * kDegToRad), 1e-12);
  EXPECT_NEAR(v.y(), u * std::cos(4 * kDegToRad) * std::sin(30 * kDegToRad), 1e-12);
  EXPECT_NEAR(v.z(), u * std::sin(4 * kDegToRad), 1e-12);
}

TEST(CaseWind, NoneGivesNoField) {
  const auto p = parse("wind: {type: none}\n");
  EXPECT_TRUE(p->errs.empty()) << p->all();
  EXPECT_EQ(p->field, nullptr);
}

TEST(CaseWind, EogFromTheIecClass) {
  // NREL 5 MW, class IB: V_gust = 3.3 sigma_1 / (1 + 0.1 D / Lambda_1) = 5.0287 m/s at 11.4 m/s
  // (IEC 61400-1 ed.3 6.3.2.2).
  const auto p = parse(R"(
wind:
  type: steady
  speed_mps: 11.4
  reference_height_m: 90
  gust: {type: eog, start_time_s: 50, rotor_diameter_m: 126, turbine_class: I, turbulence_class: B}
)");
  ASSERT_TRUE(p->errs.empty()) << p->all();
  const auto* s = dynamic_cast<const aero::SteadyWind*>(p->field.get());
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->gust().kind, aero::GustKind::eog);
  EXPECT_NEAR(s->gust().speed_change_ms, 3.3 * 0.14 * (0.75 * 11.4 + 5.6) / 1.3, 1e-12);
  EXPECT_DOUBLE_EQ(s->gust().duration_s, 10.5);
  EXPECT_NEAR(s->velocity(55.25, Vec3(0, 0, 90)).x(), 11.4 + 0.74 * s->gust().speed_change_ms, 1e-12);
}

TEST(CaseWind, StepRampAndEdc) {
  auto p = parse("wind: {type: steady, speed_mps: 8, reference_height_m: 90,\n"
                 "       gust: {type: ramp, start_time_s: 10, duration_s: 20, speed_change_mps: 4}}\n");
  ASSERT_TRUE(p->errs.empty()) << p->all();
  EXPECT_NEAR(p->field->velocity(20.0, Vec3(0, 0, 90)).x(), 10.0, 1e-12);
  p = parse("wind: {type: steady, speed_mps: 8, reference_height_m: 90,\n"
            "       gust: {type: step, start_time_s: 10, speed_change_mps: -2}}\n");
  ASSERT_TRUE(p->errs.empty()) << p->all();
  EXPECT_NEAR(p->field->velocity(10.0, Vec3(0, 0, 90)).x(), 6.0, 1e-12);
  p = parse("wind: {type: steady, speed_mps: 10, reference_height_m: 90,\n"
            "       gust: {type: edc, start_time_s: 0, direction_change_deg: -30}}\n");
  ASSERT_TRUE(p->errs.empty()) << p->all();
  const Vec3 v = p->field->velocity(100.0, Vec3(0, 0, 90));
  EXPECT_NEAR(std::atan2(v.y(), v.x()), -30.0 * kDegToRad, 1e-12);
}

TEST(CaseWind, TurbSimFileRelativeToTheCaseFile) {
  const auto p = parse(R"(
wind:
  type: turbsim
  file: example_turbsim_fullfield.bts
  direction_deg: 10
  out_of_grid: clamp
)",
                       kFormats + "some_case.yaml");
  ASSERT_TRUE(p->errs.empty()) << p->all();
  const auto* f = dynamic_cast<const aero::FullFieldWind*>(p->field.get());
  ASSERT_NE(f, nullptr);
  EXPECT_NEAR(f->reference_speed(), 8.31094, 1e-5);
  EXPECT_TRUE(f->data().periodic);
  EXPECT_EQ(f->options().out_of_grid, aero::OutOfGrid::clamp);
  EXPECT_NEAR(f->options().direction_rad, 10.0 * kDegToRad, 1e-15);
}

TEST(CaseWind, BadInputNamesFileLineAndKey) {
  // Negative speed.
  auto p = parse("wind:\n  type: steady\n  speed_mps: -3\n  reference_height_m: 90\n");
  EXPECT_EQ(p->field, nullptr);
  EXPECT_TRUE(contains(p->all(), "case.yaml:3: wind.speed_mps: must be >= 0")) << p->all();
  // Unknown gust type, with the closest name suggested.
  p = parse("wind:\n  type: steady\n  speed_mps: 8\n  reference_height_m: 90\n  gust:\n    type: eogg\n"
            "    start_time_s: 1\n");
  EXPECT_EQ(p->field, nullptr);
  EXPECT_TRUE(contains(p->all(), "case.yaml:6: wind.gust.type: unknown value 'eogg'")) << p->all();
  EXPECT_TRUE(contains(p->all(), "did you mean 'eog'")) << p->all();
  // Missing TurbSim file.
  p = parse("wind:\n  type: turbsim\n  file: nowhere.bts\n", kFormats + "c.yaml");
  EXPECT_EQ(p->field, nullptr);
  EXPECT_TRUE(contains(p->all(), "c.yaml:3: wind.file: cannot open TurbSim file")) << p->all();
  EXPECT_TRUE(contains(p->all(), "nowhere.bts")) << p->all();
  // Unknown key (a typo), with a suggestion; keys of another type are unknown too.
  p = parse("wind:\n  type: steady\n  speed_mps: 8\n  reference_height_m: 90\n  shear_exponant: 0.1\n"
            "  file: x.bts\n");
  EXPECT_TRUE(contains(p->all(), "case.yaml:5: wind.shear_exponant: unknown key (did you mean 'shear_exponent'?)"))
      << p->all();
  EXPECT_TRUE(contains(p->all(), "case.yaml:6: wind.file: unknown key")) << p->all();
  // Missing required keys.
  p = parse("wind:\n  type: steady\n  speed_mps: 8\n");
  EXPECT_TRUE(contains(p->all(), "wind.reference_height_m: missing")) << p->all();
  p = parse("wind:\n  speed_mps: 8\n");
  EXPECT_TRUE(contains(p->all(), "wind.type: missing")) << p->all();
  // EOG: both the magnitude and the class keys.
  p = parse("wind:\n  type: steady\n  speed_mps: 8\n  reference_height_m: 90\n  gust:\n    type: eog\n"
            "    start_time_s: 1\n    v_gust_mps: 4\n    rotor_diameter_m: 126\n");
  EXPECT_TRUE(contains(p->all(), "case.yaml:9: wind.gust.rotor_diameter_m: give either `v_gust_mps`")) << p->all();
  // Shear out of range.
  p = parse("wind: {type: steady, speed_mps: 8, reference_height_m: 90, shear_exponent: 1.5}\n");
  EXPECT_TRUE(contains(p->all(), "wind.shear_exponent: must be in [0, 1]")) << p->all();
  // Out-of-grid policy misspelt.
  p = parse("wind: {type: turbsim, file: example_turbsim_fullfield.bts, out_of_grid: clip}\n", kFormats + "c.yaml");
  EXPECT_TRUE(contains(p->all(), "wind.out_of_grid: unknown value 'clip'")) << p->all();
}

TEST(CaseWind, TruncatedTurbSimFileIsReportedAtTheFileKey) {
  std::ifstream in(kFormats + "example_turbsim_fullfield.bts", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() - 100);
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "cut.bts", std::ios::binary) << bytes;
  const auto p = parse("wind:\n  type: turbsim\n  file: cut.bts\n", dir + "case.yaml");
  EXPECT_EQ(p->field, nullptr);
  EXPECT_TRUE(contains(p->all(), "case.yaml:3: wind.file: ")) << p->all();
  EXPECT_TRUE(contains(p->all(), "cut.bts: TurbSim full-field file: truncated")) << p->all();
  // The reported problems become an InputError when the caller throws them.
  EXPECT_THROW(p->errs.throw_if_any(), InputError);
}

}  // namespace
