// The design study run (apps/sweep_run.hpp): designs in parallel, each stage a file, the merged summary.
// Moved from apps/cmd_sweep.cpp (the CLI keeps its options, --list, the plots, the warning, the MPI
// work queue and --isolate's child processes) so that Python's fowtsim.sweep runs the same code.
#include "apps/sweep_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "apps/load_case_report.hpp"
#include "apps/sweep_lock.hpp"
#include "apps/sweep_share.hpp"
#include "core/error.hpp"
#include "io/csv_row.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

std::string clean_csv(std::string s) {  // for text that becomes part of a column's name
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = c == '\n' || c == '\r' ? ' ' : ';';
  return s;
}

namespace {

/// OUTPUT/summary.csv, written whole then renamed; returns the count of failed design stages.
int write_summary_csv(const fs::path& sum, const std::string& study_path, const StudyDefinition& st,
                      const SweepSummary& summary) {
  int n_failed = 0;
  io::write_staged(sum.string(), [&](std::ostream& f) {
    f << "# fowtsim sweep " << study_path << " (FNV-1a 64 " << st.text_hash << "), base " << st.base_case << "\n";
    f << "# parameters: ";
    for (std::size_t j = 0; j < st.parameters.size(); ++j) f << (j ? "," : "") << io::csv_field(st.parameters[j].name);
    f << "\n";
    f << "design,stage,status";
    for (const auto& p : st.parameters) f << ',' << io::csv_field(p.name);
    for (const auto& c : summary.metrics) f << ',' << c;
    f << '\n';
    for (std::size_t i = 0; i < summary.results.size(); ++i)
      for (std::size_t s = 0; s < summary.stages.size(); ++s) {
        const StageResult& r = summary.results[i][s];
        if (r.status.rfind("failed", 0) == 0) ++n_failed;
        f << i + 1 << ',' << summary.stages[s] << ',' << io::csv_field(r.status);
        for (const auto& v : st.design_values[i]) f << ',' << io::csv_field(v);
        std::map<std::string, double> m(r.metrics.begin(), r.metrics.end());
        for (const auto& c : summary.metrics) f << ',' << (m.count(c) ? result_number(m[c]) : "");
        f << '\n';
      }
  }, "sweep");
  return n_failed;
}

/// `--merge`: the summary of a study whose tasks have all run, from its designs' files.
SweepRun merge_study(const StudyDefinition& st, const fs::path& out, bool hdf5, const std::function<void(const std::string&)>& say) {
  SweepRun run;
  run.output_dir = out.string();
  const SweepLock lock(out, "");
  std::vector<std::string> missing;
  if (!collect_summary(st, out / "designs", run.summary, missing))
    throw InputError("sweep --merge: " + std::to_string(missing.size()) + " design stage file(s) missing in " +
                     (out / "designs").string() + " (" + missing[0] + (missing.size() > 1 ? ", ..." : "") +
                     "): the tasks that own them have not finished; run them again (a task resumes) and merge then");
  write_study_outputs(st, out.string(), hdf5, run, say);
  return run;
}

/// The designs of `share` through their stages, `threads` at once; the counts into `run`.
void run_share(const SweepContext& c, const SweepShare& share, SweepRun& run) {
  const auto t0 = std::chrono::steady_clock::now();
  int computed = 0, reused = 0, failed = 0;
  // A design's file not written (a full disk: OutputError) stops the study with it, after the loop:
  // no exception may leave an OpenMP loop.
  std::exception_ptr stop;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : computed, reused, failed)
  for (std::size_t k = 0; k < share.designs.size(); ++k) {
    try {
      const StageCounts n = run_design(c, share.designs[k]);
      computed += n.computed;
      reused += n.reused;
      failed += n.failed;
    } catch (...) {
#pragma omp critical(sweep_stop)
      if (!stop) stop = std::current_exception();
    }
  }
  if (stop) std::rethrow_exception(stop);
  run.computed = computed;
  run.reused = reused;
  run.failed = failed;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int sweep_threads(int threads, const StudyDefinition& st) {
  if (threads <= 0 && st.threads > 0) threads = st.threads;
#ifdef _OPENMP
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
#else
  return 1;
#endif
}

void write_study_outputs(const StudyDefinition& st, const std::string& out_dir, bool hdf5, SweepRun& run,
                         const std::function<void(const std::string&)>& say) {
  auto line = [&say](const std::string& s) {
    if (say) say(s);
  };
  const fs::path out(out_dir), sum = out / "summary.csv";
  run.complete = true;
  run.failed_rows = write_summary_csv(sum, st.path, st, run.summary);
  run.files.push_back(sum.string());
  line("-> " + sum.string() + " (" + std::to_string(st.design_values.size()) + " designs x " +
       std::to_string(run.summary.stages.size()) + " stage(s))");
  if (hdf5) {  // the same table, typed columns (docs/sweep.md)
    const fs::path h5 = out / "summary.h5";
    write_summary_hdf5(h5.string(), st, run.summary);
    run.files.push_back(h5.string());
    line("-> " + h5.string());
  }
  if (st.has_load_cases) {  // fatigue.csv and extremes.csv, from the summary's rows alone
    for (const std::string& f : write_load_case_report(out, st, run.summary)) {
      run.files.push_back(f);
      line("-> " + f);
    }
  }
}

SweepRun run_study(const StudyDefinition& st, const SweepRunOptions& o) {
  const bool hdf5 = o.hdf5 || st.hdf5;
  const fs::path out = o.output_dir.empty() ? fs::path(st.output_dir) : fs::path(o.output_dir);
  auto say = [&o](const std::string& s) {
    if (o.on_line) o.on_line(s);
  };
  const SweepContext c = make_context(st, out / "designs", o.on_line, o.isolated);
  io::require_output_dir(out.string(), "sweep");
  io::require_output_dir(c.dir.string(), "sweep");
  if (o.merge) return merge_study(st, out, hdf5, o.on_line);
  SweepRun run;
  run.output_dir = out.string();
  const std::size_t nd = st.design_values.size();
  // Tasks and ranks work on their own files; the last to finish writes the summary.
  const SweepShare share = sweep_share(nd, o.task, o.tasks, true, o.array_env);
  const std::string lock_name = share.kind == SweepShare::Kind::all ? ""
                                : (share.kind == SweepShare::Kind::task ? "task-" : "rank-") + std::to_string(share.index) +
                                      "-of-" + std::to_string(share.count);
  const SweepLock lock(out, lock_name);
  run.rank = share.index;
  run.size = share.count;
  run.designs_run = share.designs.size();
  run.threads = sweep_threads(o.threads, st);
  {
    char b[512];
    std::snprintf(b, sizeof b, "%zu designs (%s%s), %s: %zu of them, %d thread(s)%s", nd, st.linear ? "linear" : "",
                  st.time_domain ? (st.linear ? " + time domain" : "time domain") : "", share.label().c_str(),
                  share.designs.size(), run.threads, o.isolated ? ", each stage in a child process" : "");
    say("fowtsim sweep: " + st.path + ": " + b);
  }
  run_share(c, share, run);
  {
    const std::string who = share.kind == SweepShare::Kind::task ? share.label() : "rank " + std::to_string(share.index);
    char b[160];
    std::snprintf(b, sizeof b, "%s: %d stage(s) computed, %d reused, in %.2f s wall", who.c_str(), run.computed, run.reused,
                  run.wall_s);
    say(b);
  }
  std::vector<std::string> missing;
  if (!collect_summary(st, c.dir, run.summary, missing)) {
    say("designs of other " + std::string(share.kind == SweepShare::Kind::task ? "tasks" : "ranks") + " are still running (" +
        std::to_string(missing.size()) + " stage file(s) missing): the last to finish writes the summary, or `fowtsim sweep " +
        st.path + " -o " + out.string() + " --merge` once all have run");
    return run;
  }
  write_study_outputs(st, out.string(), hdf5, run, o.on_line);
  return run;
}

}  // namespace fowt::apps
