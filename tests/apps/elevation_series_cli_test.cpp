// An `elevation_series` sea whose record cannot be read is an input error at the command line:
// `fowtsim run` exits 2 before anything runs, naming the case file, line and key and the record
// file (docs/case_format.md, "Waves from a measured elevation"; apps/main.cpp's exit codes).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.hpp"
#include "support/small_cases.hpp"

namespace fs = std::filesystem;

namespace {

std::string case_with(const std::string& wave) {
  return fowt::test::column_case_with_wave(wave, "elevation_series CLI test",
                                           "simulation: {dt: 0.1, t_end: 2}\n"
                                           "outputs: {channels: [Time, Wave1Elev, PtfmHeave]}\n");
}

struct CliRun {
  int status;
  std::string err;
};

CliRun run(const fs::path& dir, const std::string& wave) {
  const fs::path c = dir / "case.yaml";
  std::ofstream(c) << case_with(wave);
  const int rc = fowt::test::run_cli_split("run " + c.string() + " -o " + (dir / "out").string() + " --quiet",
                                           "/dev/null", (dir / "err.txt").string());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, fowt::test::slurp(dir / "err.txt")};
}

TEST(ElevationSeriesCli, ARecordThatRunsAndOnesThatCannotBeRead) {
  const fs::path dir = fowt::test::fresh_temp_dir("fowtsim_elev_cli");
  fs::create_directories(dir);
  {
    std::ofstream r(dir / "sea.out");
    r << "a title line\nTime\tWave1Elev\n(s)\t(m)\n";
    for (int k = 0; k < 40; ++k) r << 0.1 * k << "\t" << 0.5 * std::cos(2.0 * 3.141592653589793 * k / 40.0) << "\n";
  }
  // The record read by its channel: the run succeeds (exit 0).
  CliRun ok = run(dir, "{type: elevation_series, file: sea.out, channel: Wave1Elev}");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "case.out")) << ok.err;

  // A missing file: exit 2, "case.yaml:6: environment.waves[0].file: ... nowhere.txt ...".
  CliRun missing = run(dir, "{type: elevation_series, file: nowhere.txt}");
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_NE(missing.err.find("case.yaml:6"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("environment.waves[0].file"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("nowhere.txt"), std::string::npos) << missing.err;

  // A channel the file does not have: exit 2, naming the key, the channel and the file.
  CliRun channel = run(dir, "{type: elevation_series, file: sea.out, channel: Wave2Elev}");
  EXPECT_EQ(channel.status, 2) << channel.err;
  EXPECT_NE(channel.err.find("environment.waves[0].channel"), std::string::npos) << channel.err;
  EXPECT_NE(channel.err.find("Wave2Elev"), std::string::npos) << channel.err;
  EXPECT_NE(channel.err.find("sea.out"), std::string::npos) << channel.err;
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
