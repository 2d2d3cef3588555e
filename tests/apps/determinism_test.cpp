// Determinism (issue #25 item 4; docs/conventions.md "Reproducibility"): the same case and seed give
// byte-identical files on repeated runs, with 1 or N threads however they are asked for (--threads,
// OMP_NUM_THREADS), on the paths that use threads (the wave-kinematics table, whole or streamed in
// blocks); and a sweep's every file (summary and per-design results) is the same whatever the order
// in which its designs complete (1 thread: in order; 2: as they finish). The reference of each
// comparison is the other run, byte for byte: nothing is compared with a stored output.
#include <gtest/gtest.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

/// The summary without its clock readings (wall times, speeds): those are the machine's, not results.
std::string summary_without_clocks(const fs::path& p) {
  std::ifstream f(p);
  std::string out;
  for (std::string line; std::getline(f, line);)
    if (line.find("wall") == std::string::npos && line.rfind("speed_", 0) != 0) out += line + "\n";
  return out;
}

int run(const std::string& args, const std::string& env = "") { return WEXITSTATUS(fowt::test::run_cli(args, env)); }

TEST(Determinism, RepeatedRunsOfOneCaseAndSeedAreByteIdentical) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build runs the shorter sweep-order tests)";
  // The coupled OC4 + 5 MW in a JONSWAP sea (seeded random phases), baseline controller.
  const std::string kase = std::string(FOWT_SOURCE_DIR) + "/cases/oc4_5mw/rated_jonswap.yaml --set simulation.t_end=8 -q";
  std::string first, first_sum;
  for (int i = 0; i < 3; ++i) {
    const fs::path d = fresh_temp_dir("fowt_determinism_rep" + std::to_string(i) + "_");
    ASSERT_EQ(run("run " + kase + " --threads 2 -o " + d.string()), 0);
    const std::string out = bytes_of(d / "rated_jonswap.out");
    const std::string sum = summary_without_clocks(d / "rated_jonswap.sum.txt");
    ASSERT_GT(out.size(), 10000u);
    if (i == 0) {
      first = out;
      first_sum = sum;
    } else {
      EXPECT_EQ(out, first) << "run " << i;
      EXPECT_EQ(sum, first_sum) << "run " << i;
    }
    fs::remove_all(d);
  }
}

TEST(Determinism, OneOrManyThreadsGiveTheSameBytesWholeOrStreamedTable) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build runs the shorter sweep-order tests)";
  // The irregular-sea platform case: its kinematics table made by 1 or 2 threads, held whole and
  // (wave_table_mb: 1) streamed in blocks; threads asked by --threads or by OMP_NUM_THREADS.
  const std::string base = std::string(FOWT_SOURCE_DIR) + "/cases/oc4/irregular_jonswap.yaml --set simulation.t_end=30 -q";
  for (const std::string& table : {std::string(""), std::string(" --set simulation.wave_table_mb=1")}) {
    SCOPED_TRACE(table.empty() ? "whole table" : "streamed table");
    std::map<std::string, std::string> outs;
    const std::vector<std::pair<std::string, std::string>> ways = {
        {"--threads 1", ""}, {"--threads 2", ""}, {"", "OMP_NUM_THREADS=1"}, {"", "OMP_NUM_THREADS=2"}};
    for (const auto& [opt, env] : ways) {
      const fs::path d = fresh_temp_dir("fowt_determinism_thr_");
      ASSERT_EQ(run("run " + base + table + " " + opt + " -o " + d.string(), env), 0) << opt << env;
      outs[opt + env] = bytes_of(d / "irregular_jonswap.out");
      if (!table.empty()) {
        const std::string sum = bytes_of(d / "irregular_jonswap.sum.txt");
        EXPECT_NE(sum.find("blocks of"), std::string::npos) << "the table is streamed\n" << sum;
      }
      fs::remove_all(d);
    }
    const std::string& ref = outs.begin()->second;
    ASSERT_GT(ref.size(), 10000u);
    for (const auto& [way, out] : outs) EXPECT_EQ(out, ref) << way;
  }
}

/// Every file under `dir`, by its path relative to it.
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = bytes_of(e.path());
  return m;
}

TEST(Determinism, SweepFilesDoNotDependOnTheOrderOfCompletion) {
  // Six designs of the twin hull (linear screening, then a time-domain decay of those it keeps) and
  // an irregular-sea design set: with 2 threads the designs complete in the order the machine gives.
  const fs::path s = fresh_temp_dir("fowt_determinism_study_");
  fs::create_directories(s);
  std::ofstream(s / "study.yaml") << "fowtsim_sweep: 1\n"
                                     "base: " << FOWT_SOURCE_DIR << "/cases/twin_hull/free_decay_heave.yaml\n"
                                     "parameters:\n"
                                     "  - {name: column_cd, set: [platform.hull.members.2.cd, platform.hull.members.3.cd], values: [1.0, 2.0]}\n"
                                     "  - {name: cog_z_m, set: platform.masses.0.cog.2, values: [0.0, 0.78744, 1.5]}\n"
                                     "  - {name: freqs, set: linear.frequencies_hz, values: [{min: 0.01, max: 0.3, n: 30}]}\n"
                                     "  - {name: headings, set: linear.headings_deg, values: [[90]]}\n"
                                     "stages:\n"
                                     "  linear: {}\n"
                                     "  time_domain: {t_end: 40, start: 5, channels: [PtfmHeave, PtfmRoll]}\n";
  const fs::path a = fresh_temp_dir("fowt_determinism_sw1_"), b = fresh_temp_dir("fowt_determinism_sw2_");
  ASSERT_EQ(run("sweep " + (s / "study.yaml").string() + " -o " + a.string() + " --threads 1"), 0);
  ASSERT_EQ(run("sweep " + (s / "study.yaml").string() + " -o " + b.string() + " --threads 2"), 0);
  const auto fa = files_under(a), fb = files_under(b);
  ASSERT_GE(fa.size(), 7u);  // the summary and the designs' files
  ASSERT_TRUE(fa.count("summary.csv"));
  std::vector<std::string> names_a, names_b;
  for (const auto& [n, _] : fa) names_a.push_back(n);
  for (const auto& [n, _] : fb) names_b.push_back(n);
  EXPECT_EQ(names_a, names_b);
  for (const auto& [n, bytes] : fa)
    if (fb.count(n)) EXPECT_EQ(bytes, fb.at(n)) << n;
  // A forced order: two ranks sharing the folder, one after the other, the second first (design i
  // is rank i mod 2's: d0002, d0004, d0006 complete before d0001, d0003, d0005); whichever rank
  // finds every design's files writes the summary. (Release only: under the sanitizers it repeats
  // the runs above, 10 s a sweep.)
  if (!std::getenv("FOWT_SANITIZED")) {
    const fs::path c = fresh_temp_dir("fowt_determinism_sw3_");
    ASSERT_EQ(run("sweep " + (s / "study.yaml").string() + " -o " + c.string(), "OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=1"), 0);
    EXPECT_FALSE(fs::exists(c / "summary.csv"));
    ASSERT_EQ(run("sweep " + (s / "study.yaml").string() + " -o " + c.string(), "OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=0"), 0);
    const auto fc = files_under(c);
    std::vector<std::string> names_c;
    for (const auto& [n, _] : fc) names_c.push_back(n);
    EXPECT_EQ(names_a, names_c);
    for (const auto& [n, bytes] : fa)
      if (fc.count(n)) EXPECT_EQ(bytes, fc.at(n)) << n << " (ranks in reverse order)";
    fs::remove_all(c);
  }
  fs::remove_all(a);
  fs::remove_all(b);
  fs::remove_all(s);
}

}  // namespace
