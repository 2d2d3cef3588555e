// Outputs that cannot be written (issue #25): a full disk (/dev/full in the place of an output file)
// is exit status 3 naming the file and the OS error, never a run that "succeeded"; an output path
// that cannot be used (a read-only folder, a folder where a file goes, a file where a folder goes)
// is exit status 2 with the path, before anything is computed. Two runs into one folder do not mix
// their files: the .out is written under a temporary name and renamed at the end, and a second run
// of the same case name is refused while the first holds DIR/<case>.lock.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/openfast_out.hpp"
#include "support/cli.hpp"
#include "support/small_cases.hpp"

namespace {
namespace fs = std::filesystem;
using fowt::test::fresh_temp_dir;
using fowt::test::slurp;

const std::string kCase = fowt::test::moored_column_case();

struct Result {
  int status = -1;  ///< exit status; -1 if killed by a signal
  std::string err;
};

/// `fowtsim ARGS` with stdout to `out` (default /dev/null), stderr kept.
Result cli(const std::string& args, const fs::path& dir, const std::string& out = "/dev/null") {
  const fs::path err = dir.parent_path() / (dir.filename().string() + "_stderr.txt");
  const std::string cmd = std::string(FOWT_CLI) + " " + args + " </dev/null >" + out + " 2>" + err.string();
  const int rc = std::system(cmd.c_str());
  Result r;
  if (rc != -1 && WIFEXITED(rc)) r.status = WEXITSTATUS(rc);
  r.err = slurp(err);
  fs::remove(err);
  return r;
}

/// A fresh folder holding case.yaml; removed by the destructor.
struct Folder {
  fs::path dir, case_path;
  explicit Folder(const std::string& name) : dir(fresh_temp_dir(name)) {
    fs::create_directories(dir);
    case_path = dir / "case.yaml";
    std::ofstream(case_path) << kCase;
  }
  ~Folder() {
    std::error_code ec;
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir, ec);
  }
  fs::path out() const { return dir / "out"; }
};

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Full disk.

TEST(OutputErrors, OutOnAFullDiskIsExitThreeWithThePathAndTheOsError) {
  Folder f("fowt_full_out_");
  fs::create_directories(f.out());
  fs::create_symlink("/dev/full", f.out() / "case.out");
  const Result r = cli("run " + f.case_path.string() + " -o " + f.out().string() + " --quiet", f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, (f.out() / "case.out").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_FALSE(fs::exists(f.out() / "case.sum.txt"));  // no summary of a run that did not save its rows
  EXPECT_FALSE(fs::exists(f.out() / "case.lock"));
}

TEST(OutputErrors, SummaryOnAFullDiskIsExitThree) {
  Folder f("fowt_full_sum_");
  fs::create_directories(f.out());
  fs::create_symlink("/dev/full", f.out() / "case.sum.txt");
  const Result r = cli("run " + f.case_path.string() + " -o " + f.out().string() + " --quiet", f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, (f.out() / "case.sum.txt").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
}

TEST(OutputErrors, CsvWritersOnAFullDiskAreExitThree) {
  Folder f("fowt_full_csv_");
  fs::create_directories(f.out());
  // mooring: its first table.
  fs::create_symlink("/dev/full", f.out() / "case_mooring_offsets.csv");
  Result r = cli("mooring " + f.case_path.string() + " -o " + f.out().string(), f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, (f.out() / "case_mooring_offsets.csv").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  // linear: its modes table.
  fs::create_symlink("/dev/full", f.out() / "case_linear_modes.csv");
  r = cli("linear " + f.case_path.string() + " -o " + f.out().string(), f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "case_linear_modes.csv: No space left on device")) << r.err;
  // stats of a run: into a file, and to a standard output that is a full disk.
  const fs::path run_dir = f.dir / "run";
  ASSERT_EQ(cli("run " + f.case_path.string() + " -o " + run_dir.string() + " --quiet", f.dir).status, 0);
  const std::string out = (run_dir / "case.out").string();
  r = cli("stats " + out + " -o /dev/full", f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "/dev/full: No space left on device")) << r.err;
  r = cli("stats " + out, f.dir, "/dev/full");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "standard output: No space left on device")) << r.err;
}

// The events table of a run whose line breaks (written after the .out and the summary), and a
// sweep's summary and design files: each on a full disk is exit 3 naming the file.
TEST(OutputErrors, EventsAndSweepFilesOnAFullDiskAreExitThree) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  Folder f("fowt_full_events");
  fs::create_directories(f.out());
  fs::create_symlink("/dev/full", f.out() / "case.events.csv");
  Result r = cli("run " + f.case_path.string() + " -q -o " + f.out().string() + " --set mooring.lines.0.break_time=0.5", f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, (f.out() / "case.events.csv").string() + ": No space left on device")) << r.err;
  // A two-design study of the same case (its summary.csv, then a design's stage file).
  const fs::path study = f.dir / "study.yaml";
  std::ofstream(study) << "fowtsim_sweep: 1\nbase: " << f.case_path.string()
                       << "\nparameters:\n  - {name: cd, set: platform.hull.members.0.cd, values: [0.6, 0.8]}\nstages:\n  linear: {}\n";
  const fs::path sw = f.dir / "sweep";
  fs::create_directories(sw);
  fs::create_symlink("/dev/full", sw / "summary.csv");
  r = cli("sweep " + study.string() + " -o " + sw.string() + " --threads 1", f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, (sw / "summary.csv").string() + ": No space left on device")) << r.err;
  const fs::path sw2 = f.dir / "sweep2";
  fs::create_directories(sw2 / "designs");
  fs::create_symlink("/dev/full", sw2 / "designs" / "d0002_linear.csv");
  r = cli("sweep " + study.string() + " -o " + sw2.string() + " --threads 1", f.dir);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "d0002_linear.csv: No space left on device")) << r.err;
}

// ---------------------------------------------------------------------------------------------
// Output paths that cannot be used: exit 2 with the path, not an internal error.

TEST(OutputErrors, ReadOnlyOutputFolderIsBadInput) {
  Folder f("fowt_ro_");
  // Root writes into any folder whatever its mode bits; sysfs refuses new files even to root.
  if (::geteuid() != 0) {
    fs::create_directories(f.out());
    fs::permissions(f.out(), fs::perms::owner_read | fs::perms::owner_exec);
    const Result r = cli("run " + f.case_path.string() + " -o " + f.out().string() + " --quiet", f.dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, f.out().string())) << r.err;
    fs::permissions(f.out(), fs::perms::owner_all);
  }
  if (fs::is_directory("/sys/kernel")) {
    const Result r = cli("run " + f.case_path.string() + " -o /sys/kernel --quiet", f.dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "/sys/kernel")) << r.err;
    const Result m = cli("mooring " + f.case_path.string() + " -o /sys/kernel", f.dir);
    EXPECT_EQ(m.status, 2) << m.err;
    EXPECT_TRUE(contains(m.err, "/sys/kernel")) << m.err;
  }
}

TEST(OutputErrors, FolderInThePlaceOfTheOutIsBadInput) {
  Folder f("fowt_outdir_");
  fs::create_directories(f.out() / "case.out");
  const Result r = cli("run " + f.case_path.string() + " -o " + f.out().string() + " --quiet", f.dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, (f.out() / "case.out").string() + ": it is a folder")) << r.err;
  // The summary's name, too: found before the run, not after it.
  fs::remove(f.out() / "case.out");
  fs::create_directories(f.out() / "case.sum.txt");
  const Result s = cli("run " + f.case_path.string() + " -o " + f.out().string() + " --quiet", f.dir);
  EXPECT_EQ(s.status, 2) << s.err;
  EXPECT_TRUE(contains(s.err, (f.out() / "case.sum.txt").string())) << s.err;
  EXPECT_FALSE(fs::exists(f.out() / "case.out"));
}

TEST(OutputErrors, SweepOutputThatIsAFileIsBadInput) {
  Folder f("fowt_sweepfile_");
  const fs::path study = f.dir / "study.yaml";
  std::ofstream(study) << "fowtsim_sweep: 1\n"
                          "base: case.yaml\n"
                          "parameters:\n"
                          "  - {name: cd, set: platform.hull.members.0.cd, values: [0.6, 0.8]}\n"
                          "stages:\n"
                          "  linear: {}\n";
  const fs::path file = f.dir / "not_a_folder";
  std::ofstream(file) << "x\n";
  const Result r = cli("sweep " + study.string() + " -o " + file.string(), f.dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, file.string())) << r.err;
}

// ---------------------------------------------------------------------------------------------
// Two runs, one folder.

TEST(OutputErrors, ARunHoldingTheOutputRefusesASecondOneAndAStaleLockIsTakenOver) {
  Folder f("fowt_lock_");
  fs::create_directories(f.out());
  const fs::path lock = f.out() / "case.lock";
  // A live holder: this process, with the lock file locked as fowtsim locks it.
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string me = std::to_string(::getpid()) + "\n";
  ASSERT_EQ(::write(fd, me.data(), me.size()), static_cast<ssize_t>(me.size()));
  Result r = cli("run " + f.case_path.string() + " -o " + f.out().string() + " --quiet", f.dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "another fowtsim run (pid " + std::to_string(::getpid()) + ")")) << r.err;
  EXPECT_FALSE(fs::exists(f.out() / "case.out"));
  ::close(fd);
  // The holder gone, its file left behind with its pid (as after a kill -9): taken over.
  ASSERT_TRUE(fs::exists(lock));
  r = cli("run " + f.case_path.string() + " -o " + f.out().string() + " --quiet", f.dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(lock));
  const auto t = fowt::io::read_openfast_out((f.out() / "case.out").string());
  EXPECT_EQ(t.columns[0].size(), 11u);
  for (const auto& e : fs::directory_iterator(f.out()))  // no temporary file left
    EXPECT_EQ(e.path().string().find(".part"), std::string::npos) << e.path();
}

TEST(OutputErrors, TwoConcurrentRunsIntoOneFolderDoNotCorruptEachOther) {
  // The pair: two cases of the same name (free_decay_heave) from two folders, into one.
  Folder f("fowt_two_runs_");
  const std::string src = FOWT_SOURCE_DIR;
  const std::string a = src + "/cases/oc4/free_decay_heave.yaml", b = src + "/cases/oc4_5mw/free_decay_heave.yaml";
  const std::string out = f.out().string(), d = f.dir.string();
  const std::string cmd = "cd " + d + " && (" + FOWT_CLI + " run " + a + " -o " + out +
                          " --set simulation.t_end=40 --quiet 2>a.err; echo $? >a.rc) & (" + FOWT_CLI + " run " + b +
                          " -o " + out + " --set simulation.t_end=40 --quiet 2>b.err; echo $? >b.rc) & wait";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const int ra = std::atoi(slurp(f.dir / "a.rc").c_str()), rb = std::atoi(slurp(f.dir / "b.rc").c_str());
  const std::string ea = slurp(f.dir / "a.err"), eb = slurp(f.dir / "b.err");
  // Either both ran (one after the other) or one was refused with exit 2, naming the other's lock.
  EXPECT_TRUE((ra == 0 && rb == 0) || (ra == 0 && rb == 2) || (ra == 2 && rb == 0)) << ra << " " << rb << "\n" << ea << eb;
  for (const auto& [rc, e] : {std::pair{ra, ea}, std::pair{rb, eb}}) {
    if (rc == 2) {
      EXPECT_TRUE(contains(e, "is being written by another fowtsim run")) << e;
    }
  }
  // The .out is whole and one case's, and the summary names the same case.
  const std::string text = slurp(f.out() / "free_decay_heave.out");
  EXPECT_EQ(text.find('\0'), std::string::npos);
  const auto t = fowt::io::read_openfast_out((f.out() / "free_decay_heave.out").string());
  ASSERT_FALSE(t.columns.empty());
  const double t_last = t.columns[0].back();
  EXPECT_NEAR(t_last, 40.0, 1e-6);
  const bool from_a = contains(text, "Case: " + a), from_b = contains(text, "Case: " + b);
  EXPECT_NE(from_a, from_b);
  const std::string sum = slurp(f.out() / "free_decay_heave.sum.txt");
  EXPECT_TRUE(contains(sum, "case: " + (from_a ? a : b))) << sum;
  EXPECT_FALSE(fs::exists(f.out() / "free_decay_heave.lock"));
}
