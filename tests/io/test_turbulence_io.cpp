// The turbulence generator's files: the .bts writer (against TurbSim's own scaling, and a genuine
// TurbSim file written back bit for bit), the TurbSim .inp mapping (against TurbSim's .sum of the
// same deck: data/turbsim/90m_12mps_twr.{inp,sum}, OpenFAST r-test, Apache-2.0), the case's
// `wind: {type: turbulent}`, and bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "aero/turbulence_spectrum.hpp"
#include "aero/veers_generator.hpp"
#include "core/error.hpp"
#include "coupling/system_definition.hpp"
#include "io/case_wind.hpp"
#include "io/turbsim_bts.hpp"
#include "io/turbsim_bts_writer.hpp"
#include "io/turbsim_input.hpp"
#include "io/yaml_node.hpp"

using namespace fowt;

namespace {

const std::string kInp = std::string(FOWT_REFERENCE_DIR) + "/turbsim/90m_12mps_twr.inp";
const std::string kBts = std::string(FOWT_REFERENCE_DIR) + "/formats/example_turbsim_fullfield.bts";

std::string temp(const std::string& name) { return ::testing::TempDir() + name; }

std::vector<unsigned char> slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::int16_t i16_at(const std::vector<unsigned char>& b, std::size_t at) {
  const std::uint16_t u = static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
  std::int16_t v;
  std::memcpy(&v, &u, 2);
  return v;
}

aero::TurbulenceSpec small_spec(std::uint64_t seed) {
  aero::TurbulenceSpec s;
  s.grid = {5, 4, 40.0, 30.0, 60.0, 0.1, 20.0, true};
  s.reference_speed_ms = 10.0;
  s.reference_height_m = 60.0;
  s.sigma_u_ms = 1.5;
  s.seed = seed;
  return s;
}

TEST(TurbulenceBts, WrittenIntegersAreTurbSimsScalingAndTheReaderDecodesThem) {
  const aero::FullFieldData f = aero::generate_turbulence(small_spec(3));
  ASSERT_GT(f.n_tower, 1);
  const std::string path = temp("turb_small.bts");
  io::write_turbsim_bts(path, f, "fowtsim test field");
  const std::vector<unsigned char> b = slurp(path);
  const io::TurbSimFile r = io::read_turbsim_bts(path);
  EXPECT_EQ(r.header.id, 8);  // periodic
  EXPECT_EQ(r.header.nz, f.nz);
  EXPECT_EQ(r.header.ny, f.ny);
  EXPECT_EQ(r.header.n_tower, f.n_tower);
  EXPECT_EQ(r.header.nt, f.nt);
  EXPECT_EQ(r.header.description, "fowtsim test field");
  EXPECT_FLOAT_EQ(static_cast<float>(r.header.hub_speed_ms), static_cast<float>(f.mean_speed_ms));
  EXPECT_FLOAT_EQ(static_cast<float>(r.header.z_bottom_m), static_cast<float>(f.z_bottom_m));
  // TurbSim's WrBinTURBSIM (TS_FileIO.f90), written out here independently: per component over
  // grid and tower, slope = 65535 / (max - min), offset = -32768 - slope min (float32),
  // int16 = NINT(clamp(slope v + offset)).
  for (int c = 0; c < 3; ++c) {
    float lo = 1e30f, hi = -1e30f;
    for (std::size_t i = c; i < f.grid.size(); i += 3) lo = std::min(lo, f.grid[i]), hi = std::max(hi, f.grid[i]);
    for (std::size_t i = c; i < f.tower.size(); i += 3) lo = std::min(lo, f.tower[i]), hi = std::max(hi, f.tower[i]);
    const float slope = 65535.0f / (hi - lo), offset = -32768.0f - slope * lo;
    EXPECT_EQ(static_cast<float>(r.header.slope[c]), slope);
    EXPECT_EQ(static_cast<float>(r.header.offset[c]), offset);
    std::size_t at = r.header.header_bytes + 2 * c;
    const std::size_t per_step = (static_cast<std::size_t>(f.nz) * f.ny + f.n_tower) * 3;
    for (int it = 0; it < f.nt; ++it)
      for (std::size_t k = 0; k < per_step / 3; ++k, at += 6) {
        const float v = k < static_cast<std::size_t>(f.nz * f.ny)
                            ? f.grid[(it * static_cast<std::size_t>(f.nz) * f.ny + k) * 3 + c]
                            : f.tower[(it * static_cast<std::size_t>(f.n_tower) + (k - f.nz * f.ny)) * 3 + c];
        const float x = std::min(std::max(slope * v + offset, -32768.0f), 32767.0f);
        const std::int16_t q = static_cast<std::int16_t>(std::lround(x));
        ASSERT_EQ(i16_at(b, at), q) << "component " << c << ", step " << it << ", point " << k;
        // The reader's value is (int16 - offset) / slope, within half a step of the original.
        const float back = k < static_cast<std::size_t>(f.nz * f.ny)
                               ? r.field.grid[(it * static_cast<std::size_t>(f.nz) * f.ny + k) * 3 + c]
                               : r.field.tower[(it * static_cast<std::size_t>(f.n_tower) + (k - f.nz * f.ny)) * 3 + c];
        ASSERT_EQ(back, static_cast<float>((q - static_cast<double>(offset)) / static_cast<double>(slope)));
        ASSERT_LE(std::abs(back - v), 0.51f / slope + 1e-6f * std::abs(v));
      }
  }
}

TEST(TurbulenceBts, GenuineTurbSimFileIsWrittenBackBitForBit) {
  // data/formats/example_turbsim_fullfield.bts (TurbSim, OpenFAST r-test ModAmb_3 Low.bts): read,
  // written by our writer, the velocity integers equal TurbSim's own, every one.
  const io::TurbSimFile in = io::read_turbsim_bts(kBts);
  const std::string path = temp("turb_rewritten.bts");
  io::write_turbsim_bts(path, in.field, in.header.description);
  const std::vector<unsigned char> a = slurp(kBts), b = slurp(path);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), 2 + 16));  // ID and sizes
  const std::size_t h = in.header.header_bytes;
  EXPECT_EQ(0, std::memcmp(a.data() + h, b.data() + h, a.size() - h));
  const io::TurbSimFile back = io::read_turbsim_bts(path);
  EXPECT_EQ(back.header.description, in.header.description);
}

TEST(TurbulenceBts, AnUnwritablePathIsAnInputError) {
  const aero::FullFieldData f = aero::generate_turbulence(small_spec(3));
  EXPECT_THROW(io::write_turbsim_bts(temp("no_such_folder/x.bts"), f, ""), InputError);
}

TEST(TurbSimInput, TheDeckMapsOntoTheGridAndIntensityOfItsSummary) {
  const io::TurbSimInput in = io::read_turbsim_input(kInp);
  const aero::TurbulenceSpec& s = in.spec;
  // 90m_12mps_twr.sum: 31 x 31 points, 0.05 s, 630 s analysis time, hub 90 m, grid 145 x 145 m,
  // IECKAI class B NTM, PL 0.200, 12.000 m/s at 90 m, Z0 0.030 m, random seed 13428, tower data.
  EXPECT_EQ(s.grid.nz, 31);
  EXPECT_EQ(s.grid.ny, 31);
  EXPECT_DOUBLE_EQ(s.grid.dt_s, 0.05);
  EXPECT_DOUBLE_EQ(s.grid.duration_s, 630.0);
  EXPECT_DOUBLE_EQ(s.grid.hub_height_m, 90.0);
  EXPECT_DOUBLE_EQ(s.grid.height_m, 145.0);
  EXPECT_DOUBLE_EQ(s.grid.width_m, 145.0);
  EXPECT_TRUE(s.grid.tower_points);
  EXPECT_EQ(s.profile, aero::MeanProfileKind::power_law);
  EXPECT_DOUBLE_EQ(s.shear_exponent, 0.2);
  EXPECT_DOUBLE_EQ(s.roughness_m, 0.03);
  EXPECT_DOUBLE_EQ(s.reference_speed_ms, 12.0);
  EXPECT_DOUBLE_EQ(s.reference_height_m, 90.0);
  EXPECT_EQ(s.seed, 13428u);
  // "Characteristic value of standard deviation = 2.044 m/s", "hub turbulence intensity = 17.033%".
  EXPECT_NEAR(s.sigma_u_ms, 2.044, 5e-4);
  EXPECT_NEAR(100.0 * s.sigma_u_ms / 12.0, 17.033, 5e-3);
  // "Number of time steps in the FFT = 12600".
  EXPECT_EQ(aero::turbulence_steps(s.grid), 12600);
  // The keys it does not use are listed; the ones it uses are not.
  auto listed = [&](const std::string& k) { return std::find(in.ignored.begin(), in.ignored.end(), k) != in.ignored.end(); };
  EXPECT_TRUE(listed("RandSeed2"));
  EXPECT_TRUE(listed("WrBLFF"));
  EXPECT_FALSE(listed("TurbModel"));
  EXPECT_FALSE(listed("URef"));
}

TEST(TurbSimInput, TheFieldHasTheSummarysGridAndStatistics) {
  // The generated field's grid (the summary's heights 17.50 .. 162.50 m, y -72.50 .. 72.50 m, 3
  // tower points below: 964 points simulated) and, on a 2 x 2 grid of the same spectra (v, w have
  // no coherence: their amplitudes per frequency are deterministic, so their sigma is the discrete
  // spectrum's, TurbSim's too), "Lateral (v) Sigma 1.599", "Vertical (w) Sigma 0.999" m/s.
  io::TurbSimInput in = io::read_turbsim_input(kInp);
  in.spec.grid.ny = in.spec.grid.nz = 2;
  in.spec.grid.width_m = in.spec.grid.height_m = 10.0;
  const aero::FullFieldData f = aero::generate_turbulence(in.spec);
  for (int c = 1; c < 3; ++c) {
    double q = 0.0;
    for (int it = 0; it < f.nt; ++it) q += std::pow(f.grid[f.grid_index(it, 1, 0) + c], 2);
    EXPECT_NEAR(std::sqrt(q / f.nt), c == 1 ? 1.599 : 0.999, 5e-4) << "component " << c;
  }
  aero::TurbulenceGridSpec g = io::read_turbsim_input(kInp).spec.grid;
  g.duration_s = 1.0;  // the geometry only
  aero::TurbulenceSpec s = in.spec;
  s.grid = g;
  const aero::FullFieldData full = aero::generate_turbulence(s);
  EXPECT_DOUBLE_EQ(full.z_bottom_m, 17.5);
  EXPECT_NEAR(full.z_bottom_m + 30 * full.dz_m, 162.5, 1e-9);
  EXPECT_NEAR(-0.5 * (full.ny - 1) * full.dy_m, -72.5, 1e-9);
  EXPECT_EQ(full.ny * full.nz + full.n_tower - 1, 964);
}

void expect_inp_error(const std::string& edit_from, const std::string& edit_to, const std::string& needle) {
  std::ifstream f(kInp);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(edit_from);
  ASSERT_NE(at, std::string::npos) << edit_from;
  text.replace(at, edit_from.size(), edit_to);
  const std::string path = temp("bad_turbsim.inp");
  std::ofstream(path) << text;
  try {
    io::read_turbsim_input(path);
    FAIL() << "expected InputError for " << edit_to;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(needle), std::string::npos) << m;
  }
}

TEST(TurbSimInput, BadDecksNameTheFileLineAndKey) {
  expect_inp_error("\"IECKAI\"      TurbModel", "\"IECVKM\"      TurbModel", ":31: TurbModel: 'IECVKM' is not supported");
  expect_inp_error("\"1-ed3\"       IECstandard", "\"1-ed2\"       IECstandard", ":33: IECstandard:");
  expect_inp_error("\"B\"           IECturbc", "\"D\"           IECturbc", "IECturbc: 'D'");
  expect_inp_error("\"NTM\"         IEC_WindType", "\"ETM\"         IEC_WindType", "IEC_WindType: 'ETM'");
  expect_inp_error("         31   NumGrid_Z", "          1   NumGrid_Z", "NumGrid_Z: '1'");
  expect_inp_error("         12   URef", "        -12   URef", "URef: must be > 0");
  expect_inp_error("       0.05   TimeStep", "       abc   TimeStep", "TimeStep: 'abc' is not a number");
  expect_inp_error("\"PL\"          WindProfileType", "\"JET\"         WindProfileType", "WindProfileType: 'JET'");
}

// --- the case's `wind: {type: turbulent}` ---

struct Parsed {
  coupling::SystemDefinition sys;
  ErrorList errs;
  std::string all() const { return errs.empty() ? std::string() : errs.format(); }
};

std::unique_ptr<Parsed> parse(const std::string& yaml) {
  auto out = std::make_unique<Parsed>();
  const YAML::Node root = YAML::Load(yaml);
  io::Node top(root, "", std::make_shared<const std::string>("case.yaml"), &out->errs);
  io::Node wind = top.child("wind");
  out->sys.sim.t_end_s = 30.0;
  out->sys.wind = io::parse_wind(wind, "case.yaml");
  io::complete_wind(wind, out->sys);
  return out;
}

bool contains(const std::string& s, const std::string& needle) { return s.find(needle) != std::string::npos; }

TEST(CaseTurbulentWind, BuildsTheFieldWithTheClassIntensity) {
  const auto p = parse(R"(
wind:
  type: turbulent
  speed_mps: 11.4
  hub_height_m: 90
  turbulence_class: B
  seed: 7
  grid: {ny: 5, nz: 5, width_m: 60, height_m: 60, dt_s: 0.1}
)");
  ASSERT_TRUE(p->errs.empty()) << p->all();
  const auto* ff = std::get_if<aero::FullFieldWindDefinition>(&p->sys.wind);
  ASSERT_NE(ff, nullptr);
  const aero::FullFieldData& d = *ff->data;
  EXPECT_EQ(d.ny, 5);
  EXPECT_DOUBLE_EQ(d.hub_height_m, 90.0);
  EXPECT_NEAR(d.mean_speed_ms, 11.4, 1e-12);
  EXPECT_DOUBLE_EQ(d.z_bottom_m, 60.0);
  EXPECT_EQ(d.n_tower, 0);  // no tower in this case
  // duration: t_end (30 s) + width / U (60 / 11.4 = 5.26 s) = 35.26 s -> 353 steps of 0.1 s, up to 360.
  EXPECT_EQ(d.nt, 360);
  // The same keys with the explicit intensity of the class's NTM value give the same field.
  const double ti = aero::iec_ntm_sigma1(11.4, 0.14) / 11.4;  // IEC 61400-1 ed.3 eq. 11, I_ref 0.14
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", ti);
  const auto q = parse(std::string(R"(
wind:
  type: turbulent
  speed_mps: 11.4
  hub_height_m: 90
  ti: )") + buf + R"(
  seed: 7
  grid: {ny: 5, nz: 5, width_m: 60, height_m: 60, dt_s: 0.1}
)");
  ASSERT_TRUE(q->errs.empty()) << q->all();
  const aero::FullFieldData& e = *std::get_if<aero::FullFieldWindDefinition>(&q->sys.wind)->data;
  ASSERT_EQ(e.grid.size(), d.grid.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < d.grid.size(); ++i) worst = std::max(worst, double(std::abs(e.grid[i] - d.grid[i])));
  EXPECT_LT(worst, 1e-5);
}

TEST(CaseTurbulentWind, BadKeysAreReportedWithFileLineAndKey) {
  struct Bad {
    const char* yaml;
    const char* needle;
  };
  const Bad bad[] = {
      {"wind: {type: turbulent, speed_mps: -3, hub_height_m: 90, turbulence_class: B, seed: 1, grid: {width_m: 50}}",
       "wind.speed_mps: must be > 0"},
      {"wind: {type: turbulent, speed_mps: 10, hub_height_m: 90, turbulence_class: D, seed: 1, grid: {width_m: 50}}",
       "wind.turbulence_class"},
      {"wind: {type: turbulent, speed_mps: 10, hub_height_m: 90, turbulence_class: B, seed: 1, grid: {ny: 1, width_m: 50}}",
       "wind.grid.ny"},
      {"wind: {type: turbulent, speed_mps: 10, hub_height_m: 90, turbulence_class: B, grid: {width_m: 50}}",
       "wind.seed: required"},
      {"wind: {type: turbulent, speed_mps: 10, turbulence_class: B, seed: 1, grid: {width_m: 50}}",
       "wind.hub_height_m: required"},
      {"wind: {type: turbulent, speed_mps: 10, hub_height_m: 90, turbulence_class: B, seed: 1, grid: {widht_m: 50}}",
       "width_m"},
      {"wind: {type: turbulent, speed_mps: 10, hub_height_m: 90, ti: 0.1, turbulence_class: B, seed: 1, grid: {width_m: 50}}",
       "wind.ti: give either"},
      {"wind: {type: turbulent, speed_mps: 10, hub_height_m: 30, turbulence_class: B, seed: 1, grid: {width_m: 50, height_m: 70}}",
       "above the surface"},
  };
  for (const Bad& b : bad) {
    const auto p = parse(b.yaml);
    EXPECT_FALSE(p->errs.empty()) << b.yaml;
    EXPECT_TRUE(contains(p->all(), b.needle)) << b.yaml << "\n" << p->all();
    EXPECT_TRUE(contains(p->all(), "case.yaml:")) << p->all();
  }
}

}  // namespace
