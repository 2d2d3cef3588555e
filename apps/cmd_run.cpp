// fowtsim run CASE.yaml [-o DIR] [-q] [--set KEY.PATH=VALUE ...] [--threads N]: the time-domain
// simulation of a case -> DIR/<case>.out (or .outb, outputs.format), <case>.sum.txt (and <case>.events.csv);
// fowtsim check CASE.yaml [--set ...]: the same case read and its system built, nothing simulated.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "apps/interrupt.hpp"
#include "apps/run_checkpoint.hpp"
#include "apps/sea_report.hpp"
#include "apps/thread_budget.hpp"
#include "core/error.hpp"
#include "core/state_archive.hpp"
#include "io/checkpoint_file.hpp"
#include "io/csv_row.hpp"
#include "analysis/run_estimate.hpp"
#include "analysis/simulation.hpp"
#include "io/case_file.hpp"
#include "io/openfast_deck.hpp"
#include "io/openfast_out.hpp"
#include "io/output_file.hpp"
#include "io/output_table.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

struct RunArgs {
  std::string case_path;
  std::string out_dir;                 ///< -o; empty: the current folder (a restart: its checkpoint's)
  bool quiet = false;
  std::vector<std::string> overrides;  ///< --set key.path=VALUE
  int threads = 0;                     ///< --threads; 0: default_threads()
  std::vector<std::string> allow;      ///< an OpenFAST deck's approximations (--allow)
  std::string hydro;                   ///< --hydro strip
  bool print = false;                  ///< check --print
  double checkpoint_every_s = 0.0;     ///< --checkpoint-every T (simulated s); 0: none
  CLI::Option* checkpoint_every = nullptr;  ///< to tell a given 0 from none
  std::string restart;                 ///< --restart FILE.chk
};

/// The options `run` and `check` share (`check` takes `run`'s command line, writes nothing).
std::shared_ptr<RunArgs> add_run_options(CLI::App& cmd, bool check) {
  auto a = std::make_shared<RunArgs>();
  const std::string case_help = "the case file (docs/case_format.md), or an OpenFAST deck DECK.fst (docs/openfast_import.md)";
  if (check) {
    add_input_file(cmd, a->case_path, "CASE.yaml", case_help);
  } else {
    // Optional with --restart: the checkpoint names its case.
    cmd.add_option("CASE.yaml", a->case_path, case_help + "; with --restart, optional (the checkpoint's case)")->type_name("");
    a->checkpoint_every = cmd.add_option("--checkpoint-every", a->checkpoint_every_s,
                                         "write the whole state of the run to DIR/<case>.chk every T simulated "
                                         "seconds (on the first output row at or after each multiple of T; the "
                                         "previous one is replaced whole)")
                              ->type_name("T");
    cmd.add_option("--restart", a->restart,
                   "continue the run saved in FILE.chk: the case (the checkpoint's, or CASE.yaml with the same "
                   "--set values) must be the one it ran; the .out is continued from the checkpoint's row")
        ->type_name("FILE.chk");
  }
  add_case_overrides(cmd, a->overrides);
  add_deck_options(cmd, a->allow, a->hydro);
  if (check) {
    a->out_dir.clear();
    cmd.add_option("-o,--output", a->out_dir,
                   "with --print: write DIR/<case>.resolved.yaml (data-file paths relative to DIR) instead of stdout; "
                   "else accepted as for run and ignored")
        ->type_name("DIR");
    cmd.add_flag("-q,--quiet", a->quiet, "accepted as for run and ignored: check prints one line");
    cmd.add_flag("--print", a->print,
                 "write the case as read, as one YAML case: every default filled in, section files inlined, each "
                 "value's origin (FILE:LINE or default) in a comment; to stdout with data-file paths relative to the "
                 "case's folder (save it beside the case to run it), or with -o DIR to DIR/<case>.resolved.yaml");
  } else {
    add_output_dir(cmd, a->out_dir, "<case>.out (the time series; .outb with outputs.format: binary), <case>.sum.txt and <case>.events.csv");
    cmd.add_flag("-q,--quiet", a->quiet, "no progress bar, events or timing on stderr");
  }
  return a;
}

void progress_bar(double f) {
  const int width = 40;
  const int n = static_cast<int>(f * width);
  std::fprintf(stderr, "\r[%.*s%*s] %3d%%", n, "########################################", width - n, "",
               static_cast<int>(100 * f));
  if (f >= 1.0) std::fputc('\n', stderr);
  std::fflush(stderr);
}

/// The set-up's wall time by part, e.g. "0.41 s (read 0.02, waves 0.01, build 0.05, operating
/// point 0.08, equilibrium 0.20, channels 0.00, start 0.05)".
std::string setup_line(const analysis::SetupTimes& t, double read_s) {
  char b[320];
  std::snprintf(b, sizeof b,
                "%.3f s (read %.3f, stages %.3f, waves %.3f, build %.3f, operating point %.3f, equilibrium %.3f, "
                "channels %.3f, start %.3f)",
                read_s + t.total_s(), read_s, t.stages_s, t.waves_s, t.build_s, t.operating_point_s, t.equilibrium_s,
                t.channels_s, t.start_s);
  return b;
}

/// The kinematics table's blocks, made during the run (inside wall_s).
std::string wave_table_line(const analysis::WaveTableStats& w) {
  if (w.points == 0) return "summed directly (no table)";
  char b[320];
  std::snprintf(b, sizeof b, "%zu blocks of %zu samples x %zu points made during the run in %.3f s, at most %.1f MB held",
                w.blocks, w.block_samples, w.points, w.wall_s, static_cast<double>(w.bytes) / 1e6);
  return b;
}

/// The run summary, <case>.sum.txt.
void write_summary(std::ostream& sum, const RunArgs& a, const io::LoadedCase& c, const analysis::RunSummary& s,
                   double read_s) {
  sum << "fowtsim " << FOWT_VERSION << " run summary\n"
      << "case: " << a.case_path << " (FNV-1a 64 " << c.content_hash << ")\n"
      << "simulated_s: " << s.t_reached_s << "\n"
      << "wall_s: " << s.wall_s << "\n"
      << "wave_setup_wall_s: " << s.wave_setup_wall_s << "\n"
      << "setup_wall_s: " << read_s + s.setup.total_s() << "\n"
      << "setup_wall: " << setup_line(s.setup, read_s) << "\n"
      << "wave_kinematics_wall: " << wave_table_line(s.wave_table) << "\n"
      << "speed_simulated_per_wall: " << (s.wall_s > 0 ? s.t_reached_s / s.wall_s : 0.0) << "\n"
      << "steps: " << s.stats.steps << "\n"
      << "newton_iterations: " << s.stats.newton_iterations << "\n"
      << "rejected_steps: " << s.stats.rejected << "\n"
      << "force_evaluations: " << s.stats.force_evaluations << "\n";
  for (const std::string& line : sea_report(c.system)) sum << "sea: " << line << "\n";
  for (const auto& e : s.events) sum << "event: " << e << "\n";
  for (const auto& ap : c.approximations) sum << "approximated: " << ap << "\n";
  if (!s.ended_by.empty()) sum << "ended_by: " << s.ended_by << "\n";
  if (s.interrupted) sum << "interrupted: " << signal_name(interrupt_signal()) << " at t = " << s.t_reached_s << " s\n";
}

/// A small text file written whole under a temporary name, then renamed (io/output_file.hpp).
void write_whole(const std::string& path, const std::function<void(std::ostream&)>& body) { io::write_staged(path, body, "run"); }

void print_warnings(const io::LoadedCase& c) {
  for (const std::string& w : c.warnings) std::fprintf(stderr, "fowtsim: warning: %s\n", w.c_str());
}

/// The case's system built (its one build: the models' validation and the run's), its input errors
/// at the case's FILE:LINE (io::located_error).
std::unique_ptr<analysis::Simulation> build_located(const io::LoadedCase& c, const coupling::SystemDefinition& sys) {
  try {
    return std::make_unique<analysis::Simulation>(sys);
  } catch (const InputError& e) {
    throw InputError(io::located_error(e.what(), c));
  }
}

/// Before the run (issue #25 item 6): its cost said when it is large, and an output that cannot fit
/// the free space of its folder refused (exit 2, nothing simulated).
void check_resources(const analysis::RunEstimate& e, const std::string& out_dir) {
  const double ram = analysis::physical_memory_bytes();
  for (const std::string& w : analysis::estimate_warnings(e, ram)) std::fprintf(stderr, "fowtsim: warning: %s\n", w.c_str());
  if (const std::string why = analysis::memory_refusal(e, ram); !why.empty()) throw InputError("run: " + why);
  std::error_code ec;
  const fs::space_info sp = fs::space(out_dir, ec);
  if (!ec && e.output_bytes > static_cast<double>(sp.available)) {
    char rows[64];
    std::snprintf(rows, sizeof rows, "%.3g", e.rows);
    throw InputError("run: the output would take about " + analysis::byte_text(e.output_bytes) + " (" + rows + " rows of " +
                     std::to_string(e.channels) + " channels) and " + out_dir + " has " +
                     analysis::byte_text(static_cast<double>(sp.available)) +
                     " free: shorten simulation.t_end, raise outputs.decimation, choose fewer channels or write "
                     "outputs.format: binary_int16");
  }
}

/// A restart's checkpoint, read and checked first: it names its case, its --set values and where its
/// rows are, which fill what the command line left out. None without --restart.
std::optional<io::Checkpoint> read_restart(RunArgs& a) {
  if (a.checkpoint_every && a.checkpoint_every->count() > 0 &&
      !(std::isfinite(a.checkpoint_every_s) && a.checkpoint_every_s > 0.0))
    throw InputError("run: --checkpoint-every: expected a positive number of simulated seconds, got " +
                     a.checkpoint_every->as<std::string>());
  std::optional<io::Checkpoint> chk;
  if (!a.restart.empty()) {
    chk = io::read_checkpoint(a.restart);
    if (a.case_path.empty()) {
      a.case_path = chk->info.case_path;
      a.overrides = chk->info.overrides;
      a.allow = chk->info.allow;
      a.hydro = chk->info.hydro;
    }
    if (a.out_dir.empty()) a.out_dir = fs::path(chk->info.out_path).parent_path().string();
    if (a.checkpoint_every_s == 0.0) a.checkpoint_every_s = chk->info.checkpoint_every_s;
  }
  return chk;
}

/// The checkpoints' writer of a run with --checkpoint-every (what each checkpoint records of the run).
std::optional<CheckpointWriter> checkpoint_writer(const RunArgs& a, const std::optional<io::Checkpoint>& chk,
                                                  const std::string& model_hash, const std::string& out_path,
                                                  const io::StagedOutput& staged, double dt_s) {
  std::optional<CheckpointWriter> w;
  if (!(a.checkpoint_every_s > 0.0)) return w;
  io::CheckpointInfo base;
  base.fowtsim_version = FOWT_VERSION;
  base.model_hash = model_hash;
  base.case_path = fs::absolute(a.case_path).lexically_normal().string();
  base.overrides = a.overrides;
  base.allow = a.allow;
  base.hydro = a.hydro;
  base.out_path = fs::absolute(out_path).lexically_normal().string();
  base.out_part_path = fs::absolute(staged.write_path()).lexically_normal().string();
  w.emplace((fs::path(a.out_dir) / (fs::path(a.case_path).stem().string() + ".chk")).string(), a.checkpoint_every_s, base,
            chk ? chk->info.time_s : 0.0, dt_s);
  return w;
}

/// DIR/<case>.events.csv: one row per event, for scripts and plots (the detail quoted, RFC 4180).
void write_events(const std::string& path, const analysis::RunSummary& s) {
  if (s.event_log.empty()) return;
  write_whole(path, [&](std::ostream& ev) {
    ev << "time_s,kind,detail\n";
    for (const auto& e : s.event_log) ev << e.time_s << "," << e.kind << "," << io::csv_quoted(e.detail) << "\n";
  });
}

/// A restart of another model (case, --set values or data files changed) is refused.
void refuse_other_model(const RunArgs& a, const io::Checkpoint& chk, const std::string& model_hash) {
  if (chk.info.model_hash == model_hash) return;
  throw InputError("run --restart " + a.restart + ": the checkpoint is of another model (model hash " +
                   chk.info.model_hash + ", " + a.case_path + " with these --set values and data files: " +
                   model_hash + "); it was written for " + chk.info.case_path +
                   (chk.info.overrides.empty() ? "" : " with --set values") + ": restart with the same case, its files and --set values");
}

/// What checkpoints need of the run: models whose state can be saved, a text .out.
void refuse_checkpoints(const RunArgs& a, bool restart, const analysis::Simulation& sim, const coupling::SystemDefinition& sys) {
  const std::string opt = restart ? "--restart" : "--checkpoint-every";
  if (const std::string why = sim.checkpoint_refusal(); !why.empty()) throw InputError("run " + opt + ": " + why);
  if (sys.out.format != coupling::OutputFormat::text)
    throw InputError("run " + opt + ": only a text .out can be continued by a restart (outputs.format: text); a "
                     "binary .outb is written whole at the end");
}

/// The files a run writes in its folder.
struct RunFiles {
  std::string out, sum, events;
};

/// A numerical failure: the run's end as far as it went (the controller's last call, the rows
/// flushed, the summary written with the failure: its time, steps, events), as a finished run's;
/// then the failure thrown on with where the rows are.
[[noreturn]] void end_with_failure(const NumericalError& e, analysis::Simulation& sim, io::TimeSeriesWriter& writer,
                                   io::StagedOutput& staged, const RunArgs& a, const io::LoadedCase& c, double read_s,
                                   const RunFiles& files) {
  analysis::RunSummary failed;
  try {
    failed = sim.finish();
  } catch (const std::exception&) {
    failed.t_reached_s = sim.time_s();
  }
  writer.close();
  staged.commit();
  std::string why = e.what();
  for (char& ch : why)
    if (ch == '\n') ch = ' ';
  std::string where = files.out;
  try {
    write_whole(files.sum, [&](std::ostream& f) {
      write_summary(f, a, c, failed, read_s);
      f << "failed: numerical failure at t = " << failed.t_reached_s << " s: " << why << "\n";
    });
    where += ", the summary in " + files.sum;
  } catch (const OutputError& w) {
    std::fprintf(stderr, "fowtsim: note: %s\n", w.what());
  }
  throw NumericalError(std::string(e.what()) + "\n(rows up to the failure are in " + where + ")");
}

/// A run's end: the summary and events written, what ended it said; its exit status (128 + the
/// signal of an interrupted run).
int finish_run(const RunArgs& a, const io::LoadedCase& c, const analysis::RunSummary& s, double read_s,
               const std::optional<io::Checkpoint>& chk, const std::optional<CheckpointWriter>& chk_writer,
               const RunFiles& files, bool bar) {
  write_whole(files.sum, [&](std::ostream& f) {
    write_summary(f, a, c, s, read_s);
    if (chk) f << "restarted_from: " << a.restart << " at t = " << chk->info.time_s << " s\n";
    if (chk_writer && chk_writer->written() > 0)
      f << "checkpoints: " << chk_writer->written() << " written to " << chk_writer->path() << ", the last at t = "
        << chk_writer->last_time_s() << " s, " << chk_writer->last_bytes() << " bytes\n"
        << "checkpoint_wall_s: " << chk_writer->wall_s() << "\n";
  });
  write_events(files.events, s);
  if (!s.ended_by.empty() && !a.quiet) std::fprintf(stderr, "fowtsim: the run ended early: %s\n", s.ended_by.c_str());
  if (s.interrupted) {
    if (bar) std::fputc('\n', stderr);
    const int sig = interrupt_signal();
    std::fprintf(stderr, "fowtsim: interrupted (%s) at t = %g s: %s holds the rows up to then, %s says so\n",
                 signal_name(sig), s.t_reached_s, files.out.c_str(), files.sum.c_str());
    return 128 + sig;
  }
  if (!a.quiet)
    std::fprintf(stderr, "fowtsim: %g s simulated in %.2f s wall (%.0fx real time; set-up before the first step %.2f s) -> %s\n",
                 s.t_reached_s, s.wall_s, s.wall_s > 0 ? s.t_reached_s / s.wall_s : 0.0, read_s + s.setup.total_s(),
                 files.out.c_str());
  return 0;
}

int run_case(RunArgs a) {
  const auto t_read = std::chrono::steady_clock::now();
  const std::optional<io::Checkpoint> chk = read_restart(a);
  if (a.case_path.empty()) throw InputError("run: CASE.yaml is required (or --restart FILE.chk)");
  if (a.out_dir.empty()) a.out_dir = ".";
  // Read, then built once: the Simulation's build is the models' validation (io::read_any_case).
  const io::LoadedCase c = io::read_any_case(a.case_path, a.overrides, deck_options("run", a.allow, a.hydro));
  const std::string model_hash = io::checkpoint_model_hash(c);
  if (chk) refuse_other_model(a, *chk, model_hash);
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_read).count();
  print_warnings(c);  // even with --quiet: they say how the case was read
  coupling::SystemDefinition sys = c.system;
  sys.sim.threads = a.threads > 0 ? a.threads : default_threads();
  const std::unique_ptr<analysis::Simulation> built = build_located(c, sys);
  analysis::Simulation& sim = *built;
  const bool checkpoints = chk || a.checkpoint_every_s > 0.0;
  if (checkpoints) refuse_checkpoints(a, chk.has_value(), sim, sys);
  io::require_output_dir(a.out_dir, "run");
  check_resources(analysis::estimate_run(sys, sim.channels().size()), a.out_dir);
  const std::string stem = fs::path(a.case_path).stem().string();
  // <case>.out, or <case>.outb with outputs.format: binary (io/output_table.hpp).
  const RunFiles files{(fs::path(a.out_dir) / (stem + io::output_extension(sys.out.format))).string(),
                       (fs::path(a.out_dir) / (stem + ".sum.txt")).string(), (fs::path(a.out_dir) / (stem + ".events.csv")).string()};
  const std::string& out_path = files.out;
  // One run at a time writes DIR/<case>.*: a second one is refused while the first lives.
  const io::OutputLock lock((fs::path(a.out_dir) / (stem + ".lock")).string(), out_path, "run");
  for (const std::string& p : {files.sum, files.events})
    if (fs::is_directory(p)) throw InputError("run: cannot write " + p + ": it is a folder");
  std::vector<std::string> title = {
      "These predictions were generated by fowtsim " + std::string(FOWT_VERSION) + ".",
      "Case: " + a.case_path + " (FNV-1a 64 " + c.content_hash + ")" +
          (c.system.title.empty() ? "" : " - " + c.system.title)};
  // The rows go to a temporary file beside the .out, renamed to it at the end (or at a numerical
  // failure, with the rows so far): a reader never sees a half-written .out.
  io::StagedOutput staged(out_path, "run");
  // A restart continues the rows written up to its checkpoint: copied from the .out (or the .part
  // a killed run left) into the new file, which is appended to.
  std::string rows_from;
  std::optional<io::OutAppend> append;
  if (chk) {
    rows_from = continue_rows(chk->info, staged.write_path(), a.restart);
    append = io::OutAppend{chk->info.out_bytes, chk->info.out_fnv1a};
  }
  io::OpenFastOutWriter* text_writer = nullptr;
  std::unique_ptr<io::TimeSeriesWriter> out;
  if (checkpoints) {
    auto w = std::make_unique<io::OpenFastOutWriter>(staged.write_path(), title, out_path, append);
    text_writer = w.get();
    out = std::move(w);
  } else {
    out = io::make_time_series_writer(sys.out.format, staged.write_path(), title, out_path);
  }
  io::TimeSeriesWriter& writer = *out;
  std::optional<CheckpointWriter> chk_writer = checkpoint_writer(a, chk, model_hash, out_path, staged, sys.sim.dt_s);
  const bool bar = !a.quiet && isatty(fileno(stderr));
  if (!a.quiet) sim.on_event([](const std::string& e) { std::fprintf(stderr, "\nfowtsim: event: %s\n", e.c_str()); });
  analysis::RunSummary s;
  const InterruptGuard interrupts;  // Ctrl-C, SIGTERM: the run ends at the next step, its files whole
  try {
    const std::function<void(double)> progress = bar ? std::function<void(double)>(progress_bar) : std::function<void(double)>();
    const std::function<bool()> stop = [] { return interrupt_signal() != 0; };
    std::function<void()> after_row;
    if (chk_writer) after_row = [&] { chk_writer->after_row(sim, *text_writer); };
    if (chk) {
      StateArchive state(chk->state, a.restart);
      sim.resume(state, &writer);
      s = sim.run_resumed(progress, stop, after_row);
    } else {
      s = sim.run(writer, progress, stop, after_row);
    }
  } catch (const NumericalError& e) {
    if (bar) std::fputc('\n', stderr);
    end_with_failure(e, sim, writer, staged, a, c, read_s, files);
  } catch (const OutputError&) {
    if (bar) std::fputc('\n', stderr);
    throw;
  }
  writer.close();
  staged.commit();
  // The rows of a killed run were continued from its .part: it is stale now.
  if (chk && rows_from != fs::absolute(out_path).lexically_normal().string() && rows_from == chk->info.out_part_path) {
    std::error_code ec;
    fs::remove(rows_from, ec);
  }
  for (const std::string& n : writer.notes()) std::fprintf(stderr, "fowtsim: note: %s\n", n.c_str());
  return finish_run(a, c, s, read_s, chk, chk_writer, files, bar);
}

}  // namespace

/// `check --print`: the case as read (io/case_resolution.hpp), to stdout or DIR/<case>.resolved.yaml.
int print_resolved(const RunArgs& a, const io::LoadedCase& c, const std::string& valid) {
  namespace fs = std::filesystem;
  io::ResolvedYamlOptions opt;
  opt.paths_relative_to = a.out_dir.empty() ? fs::path(a.case_path).parent_path().string() : a.out_dir;
  if (opt.paths_relative_to.empty()) opt.paths_relative_to = ".";
  opt.header = {std::string("fowtsim ") + FOWT_VERSION + " check --print: " + valid,
                "every value as read (FILE:LINE) or defaulted (default); sections kept in their own files are inlined;",
                "data-file paths are relative to " + opt.paths_relative_to + "/"};
  for (const std::string& s : a.overrides) opt.header.push_back("--set " + s);
  const std::string text = io::resolved_yaml(c.resolved, opt);
  if (a.out_dir.empty()) {
    io::write_text("", text, "check --print");
    return 0;
  }
  const fs::path out = fs::path(a.out_dir) / (fs::path(a.case_path).stem().string() + ".resolved.yaml");
  io::write_text(out.string(), text, "check --print");
  std::printf("%s\nwrote %s\n", valid.c_str(), out.string().c_str());
  return 0;
}

Action add_check(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("check", "validate a case file, simulate nothing");
  const auto a = add_run_options(*cmd, true);
  return [a] {
    // Read, then built once, as a run builds it (the build is the models' validation).
    const io::LoadedCase c = io::read_any_case(a->case_path, a->overrides, deck_options("check", a->allow, a->hydro));
    print_warnings(c);
    coupling::SystemDefinition sys = c.system;
    sys.sim.threads = default_threads();  // the wave-kinematics cache is built as for a run
    const std::unique_ptr<analysis::Simulation> built = build_located(c, sys);
    const analysis::Simulation& sim = *built;
    const analysis::RunEstimate e = analysis::estimate_run(sys, sim.channels().size());
    const double ram = analysis::physical_memory_bytes();
    for (const std::string& w : analysis::estimate_warnings(e, ram)) std::fprintf(stderr, "fowtsim: warning: %s\n", w.c_str());
    if (const std::string why = analysis::memory_refusal(e, ram); !why.empty()) std::fprintf(stderr, "fowtsim: warning: a run %s\n", why.c_str());
    char valid[512];
    std::snprintf(valid, sizeof valid, "%s: valid (%zu hull members, %zu output channels; a run: %.3g steps, %s of output, %zu wave components)",
                  a->case_path.c_str(), c.system.hull.members.size(), sim.channels().size(), e.steps,
                  analysis::byte_text(e.output_bytes).c_str(), e.wave_components);
    if (!a->print) {
      std::printf("%s\n", valid);
      for (const std::string& line : sea_report(c.system)) std::printf("  sea: %s\n", line.c_str());
      return 0;
    }
    return print_resolved(*a, c, valid);
  };
}

Action add_run(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("run", "time-domain simulation -> DIR/<case>.out (OpenFAST-style text) or .outb (binary)");
  const auto a = add_run_options(*cmd, false);
  add_threads(*cmd, a->threads,
              "threads for the setup of the wave kinematics (default: every core, or OMP_NUM_THREADS); the "
              "results do not depend on it");
  return [a] { return run_case(*a); };
}

}  // namespace fowt::apps
