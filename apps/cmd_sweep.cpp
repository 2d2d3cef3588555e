// fowtsim sweep STUDY.yaml [-o DIR] [--threads N] [--plot] [--hdf5]: a design study (docs/sweep.md). Each design is the
// base case with the study's parameters set; stages: linear screening (natural periods, RAO peaks,
// significant responses), then, for the designs that pass its filters, a time-domain run
// (statistics and spectral peak of chosen channels). Designs run in parallel (OpenMP); processes
// started by mpirun share them by rank. Every finished design and stage is a file in
// OUTPUT/designs/, so an interrupted sweep resumes where it stopped; OUTPUT/summary.csv has one row
// per design and stage, in design order, whatever the thread or rank count (and with --hdf5 the same
// table as OUTPUT/summary.h5). A failing design is a row with its message; the sweep goes on and
// exits 0 with a warning count.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "apps/plot_runner.hpp"
#include "apps/sweep_run.hpp"
#include "apps/sweep_study.hpp"
#include "core/error.hpp"
#include "io/hdf5_table.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

struct SweepArgs {
  std::string study_path;
  std::string out_override;  ///< -o: instead of the study's `output:`
  int threads = 0;           ///< --threads per process; 0: the study's `threads:`, else OpenMP's default
  bool plot = false, hdf5 = false, list = false;
};

/// `--list`: the designs and their overrides, without running them.
void list_designs(const StudyDefinition& st) {
  std::printf("design");
  for (const auto& p : st.parameters) std::printf(",%s", clean_csv(p.name).c_str());
  std::printf(",overrides\n");
  for (std::size_t i = 0; i < st.design_values.size(); ++i) {
    std::printf("%zu", i + 1);
    for (const auto& v : st.design_values[i]) std::printf(",%s", clean_csv(v).c_str());
    std::string o;
    for (const auto& x : design_overrides(st, i)) o += (o.empty() ? "" : " ") + x;
    std::printf(",\"%s\"\n", o.c_str());
  }
}

int run_sweep(const SweepArgs& a) {
  const StudyDefinition st = read_study(a.study_path);  // `output: {hdf5: true}` checks that HDF5 is built in
  if (a.list) {
    list_designs(st);
    return 0;
  }
  SweepRunOptions o;
  o.output_dir = a.out_override;
  o.threads = a.threads;
  o.hdf5 = a.hdf5;
  o.on_line = [](const std::string& s) {
    std::printf("%s\n", s.c_str());
    std::fflush(stdout);
  };
  const SweepRun run = run_study(st, o);
  if (!run.complete) return 0;
  const fs::path out(run.output_dir), sum = out / "summary.csv";
  if (run.failed_rows > 0)
    std::fprintf(stderr, "fowtsim sweep: warning: %d design stage(s) failed (their rows say why)\n", run.failed_rows);
  if (a.plot && st.has_load_cases && fs::exists(out / "fatigue.csv")) {  // DEL against wind speed
    const std::string png = (out / "fatigue.png").string();
    run_plot_script("sweep", {"fatigue", "--out", png, (out / "fatigue.csv").string()}, {out / "fatigue.csv"});
    std::printf("-> %s\n", png.c_str());
  }
  if (a.plot && st.parameters.size() <= 2 && !st.has_load_cases) {
    const std::string png = (out / "summary.png").string();
    run_plot_script("sweep", {"sweep", "--out", png, sum.string()}, {sum});
    std::printf("-> %s\n", png.c_str());
  }
  return 0;
}

}  // namespace

Action add_sweep(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand(
      "sweep", "design study: linear screening and time-domain stages over designs, in parallel, resumable (docs/sweep.md)");
  auto a = std::make_shared<SweepArgs>();
  add_input_file(*cmd, a->study_path, "STUDY.yaml", "the study file: base case, parameters, stages (docs/sweep.md)");
  cmd->add_option("-o,--output", a->out_override,
                  "output folder for summary.csv and designs/ (a file per design and stage), created if missing; "
                  "instead of the study's `output:` (default: <study>_sweep in the current folder)")
      ->type_name("DIR");
  add_threads(*cmd, a->threads,
              "designs run at once in this process, one thread each (default: the study's `threads:`, else "
              "every core or OMP_NUM_THREADS); processes started by mpirun share the designs by rank");
  add_plot(*cmd, a->plot, "the summary into OUTPUT/summary.png (studies of one or two parameters)");
  cmd->add_flag("--list", a->list, "print the designs (their columns and --set overrides) as CSV and stop, running none");
  cmd->add_flag("--hdf5", a->hdf5, "also OUTPUT/summary.h5, the same table for h5py/pandas (docs/sweep.md)");
  return [a] {
    if (a->hdf5 && !io::hdf5_available())
      throw InputError("sweep: --hdf5: this fowtsim was built without HDF5 (install libhdf5-dev, re-run cmake and rebuild)");
    return run_sweep(*a);
  };
}

}  // namespace fowt::apps
