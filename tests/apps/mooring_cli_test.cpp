// `fowtsim mooring`: the real CLI on the real case files, and the case reader's multi-segment keys.
#include <gtest/gtest.h>

#include <cstdio>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "coupling/assembly.hpp"
#include "io/case_file.hpp"

namespace {

namespace fs = std::filesystem;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) out.push_back(c);
  return out;
}

Csv read_csv(const fs::path& p) {
  Csv t;
  std::ifstream f(p);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (t.header.empty())
      t.header = split(line);
    else
      t.rows.push_back(split(line));
  }
  return t;
}

fs::path out_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("fowt_mooring_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

int run(const std::string& args) {
  const std::string cmd = std::string(FOWT_CLI) + " mooring " + args + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

const std::string kHead = R"(fowtsim: 1
environment: {water_depth: 150, water_density: 1025, gravity: 9.80665}
platform: )" + std::string(FOWT_SOURCE_DIR) + R"(/cases/twin_hull/twin_hull_platform.yaml
simulation: {dt: 0.05, t_end: 1}
mooring:
  model: quasi_static
  line_types:
    - {name: chain, diameter: 0.1837, mass_per_length: 208.18, ea: 9.51e10}
    - {name: polyester, diameter: 0.1005, mass_per_length: 10.948, ea: 4.40e11}
  lines:
)";

std::string load_error(const std::string& lines) {
  try {
    fowt::io::load_case_text(kHead + lines, "bad.yaml");
  } catch (const fowt::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// OC4 DeepCwind: the offsets CSV's surge restoring slope at zero offset against the published
// linearised mooring stiffness K11 = 7.08e4 N/m (data/oc4semi/DEFINITION.md, from
// NREL/TP-5000-60601): dFx/dx = -K11 within 2 %, by central differences over +-2 m (the default
// --range 30 --n 31 grid).
TEST(MooringCli, Oc4OffsetsCsvAndSurgeSlope) {
  const fs::path d = out_dir("oc4");
  ASSERT_EQ(run(std::string(FOWT_SOURCE_DIR) + "/cases/oc4/free_decay_heave.yaml -o " + d.string()), 0);
  const Csv t = read_csv(d / "free_decay_heave_mooring_offsets.csv");
  const std::vector<std::string> expect = {"dof", "offset_m", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm",
                                           "FAIRTEN1_N", "FAIRTEN2_N", "FAIRTEN3_N", "ANCHTEN1_N", "ANCHTEN2_N",
                                           "ANCHTEN3_N"};
  EXPECT_EQ(t.header, expect);
  ASSERT_EQ(t.rows.size(), 3u * 31u);
  std::map<double, double> fx;
  for (const auto& r : t.rows)
    if (r[0] == "surge") fx[std::stod(r[1])] = std::stod(r[2]);
  ASSERT_TRUE(fx.count(2.0) && fx.count(-2.0) && fx.count(0.0));
  const double slope = (fx[2.0] - fx[-2.0]) / 4.0;
  std::printf("OC4 surge restoring slope %.4e N/m (published -K11 = -7.08e4 N/m)\n", slope);
  EXPECT_NEAR(slope / -7.08e4, 1.0, 0.02);
  const Csv k = read_csv(d / "free_decay_heave_mooring_stiffness.csv");
  ASSERT_EQ(k.rows.size(), 6u);
  EXPECT_NEAR(std::stod(k.rows[0][1]) / 7.08e4, 1.0, 0.02);
  const Csv s = read_csv(d / "free_decay_heave_mooring_shape.csv");
  EXPECT_EQ(s.header, (std::vector<std::string>{"line", "node", "x_m", "y_m", "z_m"}));
  ASSERT_EQ(s.rows.size(), 3u * 21u);  // 20 intervals per line: 21 nodes
  // Line 1 ends at its anchor and fairlead (cases/oc4/oc4_mooring.yaml).
  EXPECT_NEAR(std::stod(s.rows[0][2]), 418.8, 1e-6);
  EXPECT_NEAR(std::stod(s.rows[0][4]), -200.0, 1e-6);
  EXPECT_NEAR(std::stod(s.rows[20][2]), 20.434, 1e-5);
  EXPECT_NEAR(std::stod(s.rows[20][4]), -14.0, 1e-5);
  fs::remove_all(d);
}

// Twin-hull four three-segment lines: loads through the case reader; double symmetry (about x and
// about y) gives zero horizontal force and equal tensions at zero offset, and equal and opposite
// surge forces at +-x.
TEST(MooringCli, TwinHullFourLinesSymmetric) {
  const fs::path d = out_dir("twin");
  ASSERT_EQ(run(std::string(FOWT_SOURCE_DIR) + "/cases/twin_hull/mooring/free_decay_surge.yaml --range 2 --n 5 -o " +
                d.string()),
            0);
  const Csv t = read_csv(d / "free_decay_surge_mooring_offsets.csv");
  ASSERT_EQ(t.rows.size(), 15u);
  const auto& zero = t.rows[2];  // surge, 0
  ASSERT_EQ(zero[1], "0");
  const double T1 = std::stod(zero[static_cast<std::size_t>(t.col("FAIRTEN1_N"))]);
  EXPECT_GT(T1, 1e5);
  for (const char* c : {"FAIRTEN2_N", "FAIRTEN3_N", "FAIRTEN4_N"})
    EXPECT_NEAR(std::stod(zero[static_cast<std::size_t>(t.col(c))]), T1, 1e-6 * T1);
  EXPECT_NEAR(std::stod(zero[2]), 0.0, 1e-6 * T1);
  EXPECT_NEAR(std::stod(zero[3]), 0.0, 1e-6 * T1);
  EXPECT_NEAR(std::stod(t.rows[0][2]), -std::stod(t.rows[4][2]), 1e-6 * T1);
  fs::remove_all(d);
}

TEST(MooringCli, BadArgumentsExitTwo) {
  EXPECT_EQ(run(""), 2);
  EXPECT_EQ(run(std::string(FOWT_SOURCE_DIR) + "/cases/oc4/free_decay_heave.yaml --n 2"), 2);
  EXPECT_EQ(run(std::string(FOWT_SOURCE_DIR) + "/cases/oc4/free_decay_heave.yaml --bogus"), 2);
}

// Case reader: multi-segment keys and their errors, each with file, line and key path.
TEST(MooringCaseReader, MultiSegmentLinesAndErrors) {
  const std::string good = R"(    - {name: L1, anchor: [250, 0, -150], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 40}, {type: polyester, length: 250}],
       connections: [{mass: 5000, volume: 1.0}], break_time: 100, breaking_strength: 9.0e6}
)";
  EXPECT_EQ(load_error(good), "");
  const auto c = fowt::io::load_case_text(kHead + good, "good.yaml");
  ASSERT_TRUE(fowt::mooring::has_mooring(c.system.mooring));
  EXPECT_EQ(fowt::coupling::build_mooring(c.system)->n_lines(), 1u);

  std::string e = load_error(R"(    - {anchor: [250, 0, -150], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 0}, {type: polyster, length: 250}]}
)");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("mooring.lines[0].segments[0].length"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown line type 'polyster'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'polyester'"), std::string::npos) << e;

  e = load_error(R"(    - {anchor: [250, 0, -5], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 40}, {type: polyester, length: 250}]}
)");
  EXPECT_NE(e.find("mooring.lines[0].anchor"), std::string::npos) << e;
  EXPECT_NE(e.find("below its fairlead"), std::string::npos) << e;

  e = load_error(R"(    - {anchor: [250, 0, -150], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 40}, {type: polyester, length: 250}], connections: [{}, {}]}
)");
  EXPECT_NE(e.find("mooring.lines[0].connections"), std::string::npos) << e;

  e = load_error(R"(    - {anchor: [600, 0, -150], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 40}, {type: polyester, length: 250}]}
)");
  EXPECT_NE(e.find("cannot reach its anchor"), std::string::npos) << e;

  // EA <= 0 in a segment's line type.
  std::string head = kHead;
  head.replace(head.find("ea: 4.40e11"), 11, "ea: 0");
  try {
    fowt::io::load_case_text(head + good, "bad.yaml");
    ADD_FAILURE() << "expected InputError";
  } catch (const fowt::InputError& x) {
    EXPECT_NE(std::string(x.what()).find("mooring.line_types[1].ea"), std::string::npos) << x.what();
  }
}

// Case reader, `model: lumped_mass` with multi-segment lines: the same line description builds a
// LumpedMassMooring with the per-segment element counts; its errors carry file, line and key path.
TEST(MooringCaseReader, LumpedMassMultiSegmentLinesAndErrors) {
  std::string head = kHead;
  head.replace(head.find("model: quasi_static"), 19, "model: lumped_mass\n  element_length: 50");
  const std::string good = R"(    - {name: L1, anchor: [250, 0, -150], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 40, n_elements: 2}, {type: polyester, length: 250}],
       connections: [{mass: 5000, volume: 1.0}]}
)";
  const auto c = fowt::io::load_case_text(head + good, "good.yaml");
  ASSERT_TRUE(fowt::mooring::has_mooring(c.system.mooring));
  const auto m = fowt::coupling::build_mooring(c.system);
  ASSERT_EQ(m->n_lines(), 1u);
  EXPECT_EQ(m->n_nodes(0), 8u);  // 2 + round(250 / 50) elements
  // Settled on the quasi-static shape of the same description (fairlead tension within 2 %).
  std::string good_qs = good;  // the same lines without the lumped-mass key
  good_qs.erase(good_qs.find(", n_elements: 2"), 15);
  const auto qs = fowt::coupling::build_mooring(fowt::io::load_case_text(kHead + good_qs, "good.yaml").system);
  const double T_qs = qs->tensions()[0].fairlead_N;
  std::printf("  lumped-mass vs quasi-static fairlead tension: %.1f N vs %.1f N\n", m->tensions()[0].fairlead_N, T_qs);
  EXPECT_NEAR(m->tensions()[0].fairlead_N, T_qs, 0.02 * T_qs);

  const auto error = [&](const std::string& h, const std::string& lines) -> std::string {
    try {
      fowt::io::load_case_text(h + lines, "bad.yaml");
    } catch (const fowt::InputError& e) {
      return e.what();
    }
    return "";
  };
  std::string e = error(head, R"(    - {anchor: [250, 0, -150], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 40, n_elements: 0}, {type: polyestr, length: 0}]}
)");
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("mooring.lines[0].segments[0].n_elements"), std::string::npos) << e;
  EXPECT_NE(e.find("mooring.lines[0].segments[1].length"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'polyester'"), std::string::npos) << e;
  // n_elements is a lumped-mass key; element_length and waves too.
  e = error(kHead, R"(    - {anchor: [250, 0, -150], fairlead: [33.5, 0, -8.3],
       segments: [{type: chain, length: 40, n_elements: 2}, {type: polyester, length: 250}]}
)");
  EXPECT_NE(e.find("mooring.lines[0].segments[0].n_elements"), std::string::npos) << e;
  EXPECT_NE(e.find("lumped_mass"), std::string::npos) << e;
  std::string qs_waves = kHead;
  qs_waves.replace(qs_waves.find("model: quasi_static"), 19, "model: quasi_static\n  waves: true");
  e = error(qs_waves, good);
  EXPECT_NE(e.find("mooring.waves"), std::string::npos) << e;
  // EA = 0 in a segment's type.
  std::string no_ea = head;
  no_ea.replace(no_ea.find("ea: 4.40e11"), 11, "ea: 0");
  e = error(no_ea, good);
  EXPECT_NE(e.find("mooring.line_types[1].ea"), std::string::npos) << e;
}
