// OpenFAST binary output through the CLI: `fowtsim stats` on OpenFAST's own .outb (an r-test
// baseline, FileID 4) against an independent reader's numbers (tests/io/outb_reference.py, numpy),
// a bad .outb is exit 2, and `outputs.format: binary` / `binary_int16` runs write <case>.outb
// (FileID 3 / 2) with the checked, staged write of the text .out.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/openfast_binary.hpp"
#include "io/output_table.hpp"
#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::read_csv_table;
using fowt::test::slurp;

const std::string kWavesWN =
    std::string(FOWT_REFERENCE_DIR) + "/openfast_r_test/5MW_OC4Semi_WSt_WavesWN/5MW_OC4Semi_WSt_WavesWN.outb";

/// One column, one rigid mass, three chains, a small regular wave, 1 s (tests/apps/output_errors_test.cpp's).
const std::string kCase =
    "fowtsim: 1\n"
    "environment:\n"
    "  water_depth: 100\n"
    "  waves:\n"
    "    - {type: regular, height: 1.0, period: 10.0, direction_deg: 0}\n"
    "platform:\n"
    "  masses:\n"
    "    - {name: body, mass: 1.61e6, cog: [0, 0, -12], inertia: [1.3e8, 1.3e8, 2.0e7]}\n"
    "  hull:\n"
    "    strip_length: 1.0\n"
    "    members:\n"
    "      - {name: column, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 10, cd: 0.6, ca: 1.0}\n"
    "mooring:\n"
    "  model: quasi_static\n"
    "  line_types:\n"
    "    - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}\n"
    "  lines:\n"
    "    - {name: line1, type: chain, anchor: [400, 0, -100], fairlead: [5, 0, -14], length: 420}\n"
    "    - {name: line2, type: chain, anchor: [-200, 346.41, -100], fairlead: [-2.5, 4.33, -14], length: 420}\n"
    "    - {name: line3, type: chain, anchor: [-200, -346.41, -100], fairlead: [-2.5, -4.33, -14], length: 420}\n"
    "simulation:\n"
    "  dt: 0.1\n"
    "  t_end: 1\n"
    "outputs:\n"
    "  channels: [Time, PtfmSurge, PtfmHeave, PtfmPitch, FAIRTEN1]\n";

struct Result {
  int status = -1;
  std::string err;
};

Result cli(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(FOWT_CLI) + " " + args + " </dev/null >/dev/null 2>" + err.string();
  const int rc = std::system(cmd.c_str());
  Result r;
  if (rc != -1 && WIFEXITED(rc)) r.status = WEXITSTATUS(rc);
  r.err = slurp(err);
  return r;
}

struct Folder {
  fs::path dir;
  explicit Folder(const std::string& name) : dir(fresh_temp_dir(name)) {
    fs::create_directories(dir);
    std::ofstream(dir / "case.yaml") << kCase;
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string case_path() const { return (dir / "case.yaml").string(); }
};


}  // namespace

// outb_reference.py summary (numpy.mean over the 4801 rows): PtfmSurge 5.640112738638763 m,
// GenPwr 1635.444339798527 kW; stats prints 10 significant digits.
TEST(OutbCli, StatsOnAnOpenFastBaselineGivesTheNumpyMean) {
  Folder f("fowt_outb_stats_");
  const fs::path csv = f.dir / "stats.csv";
  const Result r = cli("stats " + kWavesWN + " -c PtfmSurge,GenPwr -o " + csv.string(), f.dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = read_csv_table(csv);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.at(0, "channel"), "PtfmSurge");
  EXPECT_EQ(t.at(0, "unit"), "m");
  EXPECT_EQ(t.num(0, "n"), 4801);
  EXPECT_DOUBLE_EQ(t.num(0, "t_last_s"), 60.0);
  EXPECT_NEAR(t.num(0, "mean"), 5.640112738638763, 5e-10 * 5.640112738638763);
  EXPECT_EQ(t.at(1, "unit"), "kW");
  EXPECT_NEAR(t.num(1, "mean"), 1635.444339798527, 5e-10 * 1635.444339798527);
  // psd reads it too (the same entry).
  ASSERT_EQ(cli("psd " + kWavesWN + " -c Wave1Elev -o " + f.dir.string(), f.dir).status, 0);
  EXPECT_TRUE(fs::exists(f.dir / "5MW_OC4Semi_WSt_WavesWN_psd.csv"));
}

TEST(OutbCli, ABadOutbIsExitTwoNamingTheFileAndTheByte) {
  Folder f("fowt_outb_bad_");
  std::ifstream in(kWavesWN, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path bad = f.dir / "bad.outb";
  std::ofstream(bad, std::ios::binary) << bytes.substr(0, 5000);  // in the middle of the names
  Result r = cli("stats " + bad.string(), f.dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ": byte 28: NumOutChans 98 and NT 4801 need 943566 bytes from here"), std::string::npos) << r.err;
  bytes[0] = 9;  // FileID 9 (a tab; the NUL bytes after it still say binary)
  bytes[1] = 0;
  std::ofstream(bad, std::ios::binary) << bytes;
  r = cli("stats " + bad.string(), f.dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("byte 0: FileID 9; expected 1, 2, 3 or 4"), std::string::npos) << r.err;
}

// outputs.format: binary -> <case>.outb, FileID 3: the values of the text run to its 8 digits, the
// full float64 besides; nothing else left in the folder.
TEST(OutbCli, RunWritesOutbWithOutputsFormatBinary) {
  Folder f("fowt_outb_run_");
  const fs::path text = f.dir / "text", bin = f.dir / "bin", i16 = f.dir / "i16";
  ASSERT_EQ(cli("run " + f.case_path() + " -q -o " + text.string(), f.dir).status, 0);
  Result r = cli("run " + f.case_path() + " -q -o " + bin.string() + " --set outputs.format=binary", f.dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no note: the names fit, the time grid is one
  EXPECT_TRUE(fs::exists(bin / "case.outb"));
  EXPECT_FALSE(fs::exists(bin / "case.out"));
  for (const auto& e : fs::directory_iterator(bin))
    EXPECT_TRUE(e.path().extension() == ".outb" || e.path().extension() == ".txt") << e.path();
  int id = 0;
  const auto b = fowt::io::read_openfast_binary((bin / "case.outb").string(), &id);
  EXPECT_EQ(id, 3);
  const auto t = fowt::io::read_output_table((text / "case.out").string());
  ASSERT_EQ(b.names, t.names);
  ASSERT_EQ(b.units, t.units);
  EXPECT_EQ(b.title.at(0).rfind("These predictions were generated by fowtsim ", 0), 0u);
  ASSERT_EQ(b.columns[0].size(), 11u);
  for (std::size_t k = 0; k < t.names.size(); ++k)
    for (std::size_t i = 0; i < 11; ++i)  // text: %14.7E, 8 significant digits (Time %10.4f)
      EXPECT_NEAR(b.columns[k][i], t.columns[k][i], 5e-8 * std::abs(t.columns[k][i]) + 5e-5 * (k == 0)) << t.names[k];
  // The same run as int16 (FileID 2): within half a step of each channel's range (65535 steps; a
  // few fewer for FAIRTEN1, 3.0e5 N varying by 1 kN, whose float32 offset, 1.9e7, is 2 steps apart).
  r = cli("run " + f.case_path() + " -q -o " + i16.string() + " --set outputs.format=binary_int16", f.dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto q = fowt::io::read_openfast_binary((i16 / "case.outb").string(), &id);
  EXPECT_EQ(id, 2);
  for (std::size_t k = 1; k < b.names.size(); ++k) {
    double lo = INFINITY, hi = -INFINITY;
    for (double x : b.columns[k]) lo = std::min(lo, x), hi = std::max(hi, x);
    for (std::size_t i = 0; i < 11; ++i)
      EXPECT_LE(std::abs(q.columns[k][i] - b.columns[k][i]), (hi - lo) / 65535.0 / 2.0 * 1.001)
          << b.names[k];
  }
}

TEST(OutbCli, AnUnknownFormatIsExitTwoAndAFullDiskExitThree) {
  Folder f("fowt_outb_errors_");
  Result r = cli("run " + f.case_path() + " -q -o " + f.dir.string() + " --set outputs.format=excel", f.dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("outputs.format"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("binary"), std::string::npos) << r.err;
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const fs::path out = f.dir / "full";
  fs::create_directories(out);
  fs::create_symlink("/dev/full", out / "case.outb");
  r = cli("run " + f.case_path() + " -q -o " + out.string() + " --set outputs.format=binary", f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("cannot write " + (out / "case.outb").string() + ": No space left on device"), std::string::npos)
      << r.err;
}

// fatigue reads .outb through the same entry.
TEST(OutbCli, FatigueReadsAnOutb) {
  Folder f("fowt_outb_fatigue_");
  const Result r = cli("fatigue " + kWavesWN + " -c FAIRTEN1 -o " + (f.dir / "del.csv").string(), f.dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(f.dir / "del.csv"));
}
