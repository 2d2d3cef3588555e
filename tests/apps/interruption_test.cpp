// Interrupted runs (issue #25 item 2): SIGINT and SIGTERM end `fowtsim run` at the next step with
// the .out whole up to then, the summary saying so and exit status 128 + signal; SIGKILL leaves the
// rows written so far, every one whole, in the run's temporary <case>.out.<pid>.part, readable by
// fowtsim's reader, and the next run into the folder is not blocked.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/cli.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::run_cli;
using fowt::test::slurp;

const std::string kCase = std::string(FOWT_SOURCE_DIR) + "/cases/oc4_5mw/rated_jonswap.yaml";  // 600 s

pid_t start_run(const fs::path& dir) {
  const std::string cli = FOWT_CLI;
  const std::string out = dir.string();
  std::vector<std::string> args{cli, "run", kCase, "-o", out, "-q"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (dir / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  EXPECT_EQ(posix_spawn(&pid, cli.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

/// The run's temporary .out (<case>.out.<pid>.part), once it holds more than `bytes`; "" after 300 s.
fs::path wait_for_rows(const fs::path& dir, std::uintmax_t bytes) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(300)) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".part" && e.file_size() > bytes) return e.path();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return {};
}

/// The data rows of a .out (after the names and units rows), split on tabs.
std::vector<std::vector<std::string>> data_rows(const fs::path& p, std::size_t& n_names) {
  std::ifstream f(p);
  std::string line;
  std::vector<std::vector<std::string>> rows;
  bool names = false, units = false;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, '\t')) cells.push_back(c);
    if (!names) {
      if (line.rfind("Time", 0) == 0) {
        names = true;
        n_names = cells.size();
      }
      continue;
    }
    if (!units) {
      units = true;
      continue;
    }
    rows.push_back(cells);
  }
  return rows;
}

int exit_status(pid_t pid, bool& signalled, int& sig) {
  int st = 0;
  waitpid(pid, &st, 0);
  signalled = WIFSIGNALED(st);
  sig = signalled ? WTERMSIG(st) : 0;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

void check_graceful(int signal_number, int expected_status, const char* name) {
  const fs::path d = fresh_temp_dir(std::string("fowt_interrupt_") + name);
  fs::create_directories(d);
  const pid_t pid = start_run(d);
  ASSERT_FALSE(wait_for_rows(d, 20000).empty()) << slurp(d / "stderr.txt");
  kill(pid, signal_number);
  bool signalled = false;
  int sig = 0;
  EXPECT_EQ(exit_status(pid, signalled, sig), expected_status) << slurp(d / "stderr.txt");
  const fs::path out = d / "rated_jonswap.out";
  ASSERT_TRUE(fs::exists(out)) << "the .out is renamed to its name, complete up to the interruption";
  std::size_t n = 0;
  const auto rows = data_rows(out, n);
  ASSERT_GT(rows.size(), 10u);
  for (const auto& r : rows) ASSERT_EQ(r.size(), n) << "a row that is not whole";
  const double t_last = std::stod(rows.back()[0]);
  EXPECT_LT(t_last, 600.0);
  const std::string sum = slurp(d / "rated_jonswap.sum.txt");
  EXPECT_NE(sum.find(std::string("interrupted: ") + name), std::string::npos) << sum;
  const auto at = sum.find("simulated_s: ");
  ASSERT_NE(at, std::string::npos) << sum;
  EXPECT_NEAR(std::stod(sum.substr(at + 13)), t_last, 1e-4) << "the run ends on its last row\n" << sum;
  EXPECT_NE(slurp(d / "stderr.txt").find("interrupted"), std::string::npos);
  EXPECT_EQ(WEXITSTATUS(run_cli("stats " + out.string() + " -c PtfmPitch -o " + (d / "s.csv").string())), 0);
  bool left = false;
  for (const auto& e : fs::directory_iterator(d)) left = left || e.path().extension() == ".part";
  EXPECT_FALSE(left) << "no temporary file is left behind";
  fs::remove_all(d);
}

TEST(Interruption, SigintEndsTheRunWithItsFilesWhole) { check_graceful(SIGINT, 130, "SIGINT"); }

TEST(Interruption, SigtermEndsTheRunWithItsFilesWhole) { check_graceful(SIGTERM, 143, "SIGTERM"); }

TEST(Interruption, SigkillLeavesOnlyWholeRows) {
  const fs::path d = fresh_temp_dir("fowt_interrupt_kill");
  fs::create_directories(d);
  const pid_t pid = start_run(d);
  // Past the first 64 KiB chunk, so that rows are on disk when the kill comes mid-run.
  const fs::path part = wait_for_rows(d, 70000);
  ASSERT_FALSE(part.empty()) << slurp(d / "stderr.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGKILL);
  bool signalled = false;
  int sig = 0;
  exit_status(pid, signalled, sig);
  EXPECT_TRUE(signalled && sig == SIGKILL);
  std::size_t n = 0;
  const auto rows = data_rows(part, n);
  ASSERT_GT(rows.size(), 10u);
  for (const auto& r : rows) ASSERT_EQ(r.size(), n) << "a row cut short";
  const std::string text = slurp(part);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(WEXITSTATUS(run_cli("stats " + part.string() + " -c PtfmPitch -o " + (d / "s.csv").string())), 0);
  // The dead run's lock does not hold the folder.
  EXPECT_EQ(WEXITSTATUS(run_cli("run " + kCase + " -o " + d.string() + " -q --set simulation.t_end=1")), 0);
  fs::remove_all(d);
}

}  // namespace
