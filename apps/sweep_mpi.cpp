// A sweep under mpirun with the MPI work queue (apps/sweep_mpi.hpp), moved from apps/cmd_sweep.cpp.
#include "apps/sweep_mpi.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/sweep_lock.hpp"
#include "apps/sweep_queue.hpp"
#include "apps/sweep_share.hpp"
#include "core/error.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

DesignOutcome outcome_of(const SweepContext& c, std::size_t i) {
  const auto t0 = std::chrono::steady_clock::now();
  const StageCounts n = run_design(c, i);
  DesignOutcome o;
  o.computed = n.computed;
  o.reused = n.reused;
  o.failed = n.failed;
  o.busy_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

/// Rank 0's closing line: the totals, each rank's busy time, the efficiency.
std::string totals_line(const MpiSession& mpi, const QueueTotals& t, double wall, int threads) {
  double busy = 0.0;
  std::string per;
  for (int r = 0; r < mpi.size(); ++r) {
    busy += t.busy_s[static_cast<std::size_t>(r)];
    char b[96];
    std::snprintf(b, sizeof b, "%s rank %d %d design(s) %.2f s", r ? "," : "", r, t.designs[static_cast<std::size_t>(r)],
                  t.busy_s[static_cast<std::size_t>(r)]);
    per += b;
  }
  char b[160];
  std::snprintf(b, sizeof b, "all ranks: %d stage(s) computed, %d reused, in %.2f s wall; busy:", t.computed, t.reused, wall);
  char e[64];
  std::snprintf(e, sizeof e, "; efficiency %.1f %%", wall > 0.0 ? 100.0 * busy / (wall * mpi.size() * threads) : 100.0);
  return b + per + e;
}

}  // namespace

int run_study_mpi(const StudyDefinition& st, const SweepRunOptions& o, const std::string& rank_dir, SweepRun& run) {
  auto say = [&o](const std::string& s) {
    if (o.on_line) o.on_line(s);
  };
  const bool hdf5 = o.hdf5 || st.hdf5;
  const fs::path out = o.output_dir.empty() ? fs::path(st.output_dir) : fs::path(o.output_dir);
  run = SweepRun{};
  run.output_dir = out.string();
  run.threads = sweep_threads(o.threads, st);
  MpiSession mpi;
  run.rank = mpi.rank();
  run.size = mpi.size();
  fs::path mine = out;
  if (mpi.rank() > 0 && !rank_dir.empty()) {
    std::string d = rank_dir;
    for (std::size_t p; (p = d.find("%r")) != std::string::npos;) d.replace(p, 2, std::to_string(mpi.rank()));
    mine = d;
  }
  // Set-up on every rank; if one fails, all stop (rank 0's message is the one printed).
  std::unique_ptr<SweepLock> lock;
  std::exception_ptr setup;
  try {
    io::require_output_dir(mine.string(), "sweep");
    io::require_output_dir((mine / "designs").string(), "sweep");
    if (mpi.rank() == 0) lock = std::make_unique<SweepLock>(out, "");
  } catch (...) {
    setup = std::current_exception();
  }
  if (!mpi.agree(!setup)) {
    if (setup) std::rethrow_exception(setup);
    return 2;  // another rank's set-up failed: it says why
  }
  const SweepContext c0 = make_context(st, out / "designs", o.on_line, o.isolated);
  const SweepContext cr = make_context(st, mine / "designs", o.on_line, o.isolated);
  const std::size_t nd = st.design_values.size();
  std::vector<std::size_t> all(nd);
  for (std::size_t i = 0; i < nd; ++i) all[i] = i;
  const std::vector<std::size_t> order = cost_order(st, all);
  if (mpi.rank() == 0) {
    char b[512];
    std::snprintf(b, sizeof b, "%zu designs (%s%s), MPI work queue on rank 0 of %d, %d thread(s) a rank", nd,
                  st.linear ? "linear" : "", st.time_domain ? (st.linear ? " + time domain" : "time domain") : "", mpi.size(),
                  run.threads);
    say("fowtsim sweep: " + st.path + ": " + b);
  }
  QueueHooks h;
  h.run_local = [&](std::size_t i) { return outcome_of(c0, i); };
  h.cached = [&](std::size_t i) { return design_files(st, c0.dir, i); };
  h.store = [&](std::size_t, const DesignOutcome& r) { put_design_files(c0.dir, r.files); };
  h.run_remote = [&](std::size_t i, const DesignFiles& have) {
    put_design_files(cr.dir, have);  // rank 0's files of it: reused when their keys match
    DesignOutcome r = outcome_of(cr, i);
    r.files = design_files(st, cr.dir, i);
    return r;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const QueueTotals t = run_work_queue(mpi, order, run.threads, h);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.computed = t.computed;
  run.reused = t.reused;
  run.failed = t.failed;
  if (mpi.rank() != 0) {
    char b[160];
    std::snprintf(b, sizeof b, "rank %d: %d stage(s) computed, %d reused, in %.2f s wall; its results went to rank 0", mpi.rank(),
                  t.computed, t.reused, run.wall_s);
    say(b);
    return 0;
  }
  say(totals_line(mpi, t, run.wall_s, run.threads));
  if (!t.error.empty()) throw OutputError(t.error);
  std::vector<std::string> missing;
  if (!collect_summary(st, c0.dir, run.summary, missing))
    throw Error("sweep: after the MPI queue, " + std::to_string(missing.size()) + " design file(s) missing, e.g. " + missing[0]);
  write_study_outputs(st, out.string(), hdf5, run, o.on_line);
  return 0;
}

}  // namespace fowt::apps
