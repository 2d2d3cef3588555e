// fowtsim compare REF RUN [-c CH,..] [--start T] [--end T] [-o FILE.csv]
// A run against a reference record (an OpenFAST baseline .outb, a model test, another run),
// channel by channel: means, standard deviations, correlation and rms difference, the run
// interpolated onto the reference's times (post/comparison.hpp); docs/postprocessing.md.
#include <cstdio>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "apps/post_channels.hpp"
#include "core/error.hpp"
#include "io/output_file.hpp"
#include "io/output_table.hpp"
#include "post/comparison.hpp"

namespace fowt::apps {
namespace {

struct CompareArgs {
  std::string reference, run;
  std::vector<std::string> channels;
  post::TimeWindow window;
  std::string output;  ///< a CSV file; "" = stdout
};

/// fowtsim's name of a channel OpenFAST's files spell otherwise: MAP++'s fairlead and anchor
/// tensions of line k, `T[k]` and `T_a[k]`, are FAIRTENk and ANCHTENk; "" for the others.
std::string fowtsim_alias(const std::string& name) {
  for (const auto& [prefix, ours] : {std::pair<const char*, const char*>{"T[", "FAIRTEN"}, {"T_a[", "ANCHTEN"}}) {
    const std::string p = prefix;
    if (name.size() > p.size() + 1 && name.compare(0, p.size(), p) == 0 && name.back() == ']') {
      const std::string k = name.substr(p.size(), name.size() - p.size() - 1);
      if (k.find_first_not_of("0123456789") == std::string::npos) return ours + k;
    }
  }
  return "";
}

/// The run's column of the reference's channel `name`: the same name (as channel_index matches
/// it), or its fowtsim alias.
std::size_t run_index(const io::OutTable& run, const std::string& name, const std::string& path) {
  const std::string alias = fowtsim_alias(name);
  if (!alias.empty() && run.index(alias) >= 0 && run.index(name) < 0) return static_cast<std::size_t>(run.index(alias));
  return channel_index(run, name, "compare", path);
}

/// The channel names both files hold (the reference's order, Time left out), matched as
/// run_index matches them.
std::vector<std::string> common_channels(const io::OutTable& ref, const io::OutTable& run) {
  std::vector<std::string> names;
  for (std::size_t i = 1; i < ref.names.size(); ++i) {
    try {
      run_index(run, ref.names[i], "");
      names.push_back(ref.names[i]);
    } catch (const InputError&) {
    }
  }
  return names;
}

int run_compare(const CompareArgs& a) {
  if (!(a.window.t_start_s <= a.window.t_end_s)) throw InputError("compare: --start is after --end");
  const io::OutTable ref = io::read_output_table(a.reference), run = io::read_output_table(a.run);
  if (ref.columns.empty() || run.columns.empty()) throw InputError("compare: a record without a Time column");
  const std::vector<std::string> names = a.channels.empty() ? common_channels(ref, run) : a.channels;
  if (names.empty()) throw InputError("compare: " + a.reference + " and " + a.run + " have no channel in common besides Time");
  std::ostringstream csv;
  csv << std::setprecision(9);
  csv << "# fowtsim " << FOWT_VERSION << " compare; reference " << a.reference << "; run " << a.run
      << " (interpolated linearly onto the reference's times); window [" << a.window.t_start_s << ", " << a.window.t_end_s
      << "] s; std: population (1/N); correlation: Pearson's r\n";
  csv << "channel,unit_ref,unit_run,n,mean_ref,mean_run,std_ref,std_run,std_ratio,correlation,rms_difference\n";
  int unit_mismatch = 0;
  for (const std::string& n : names) {
    const std::size_t i = channel_index(ref, n, "compare", a.reference), j = run_index(run, n, a.run);
    const post::ChannelComparison c = post::compare_channel(ref.columns[0], ref.columns[i], run.columns[0], run.columns[j], a.window);
    if (ref.units[i] != run.units[j]) ++unit_mismatch;
    csv << ref.names[i] << "," << ref.units[i] << "," << run.units[j] << "," << c.n << "," << c.mean_ref << "," << c.mean_run << ","
        << c.std_ref << "," << c.std_run << "," << (c.std_ref > 0.0 ? c.std_run / c.std_ref : 0.0) << "," << c.correlation << ","
        << c.rms_difference << "\n";
  }
  io::write_text(a.output, csv.str(), "compare");
  std::fprintf(stderr, "fowtsim compare: %zu channel(s) -> %s\n", names.size(), a.output.empty() ? "stdout" : a.output.c_str());
  if (unit_mismatch > 0)
    std::fprintf(stderr, "fowtsim compare: warning: %d channel(s) with different units in the two files (unit_ref, unit_run)\n",
                 unit_mismatch);
  return 0;
}

}  // namespace

Action add_compare(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("compare", "a run against a reference record, channel by channel (docs/postprocessing.md)");
  auto a = std::make_shared<CompareArgs>();
  cmd->add_option("reference", a->reference, "the reference: a text .out or binary .outb (e.g. an OpenFAST baseline)")
      ->required()
      ->type_name("REF.outb");
  cmd->add_option("run", a->run, "the run compared with it: a text .out or binary .outb")->required()->type_name("RUN.out");
  add_repeatable(*cmd, "-c,--channels", a->channels, "CH,..",
                 "channels, comma-separated, names case-insensitive; repeatable (default: every channel both files hold)");
  add_number(*cmd, "--start", a->window.t_start_s, "T", "leave out the reference's samples before T [s]");
  add_number(*cmd, "--end", a->window.t_end_s, "T", "leave out the reference's samples after T [s]");
  cmd->add_option("-o,--output", a->output, "the table, a FILE (default: stdout)")->type_name("FILE.csv");
  return [a] {
    std::vector<std::string> ch;
    for (const auto& v : a->channels)
      for (auto& c : split_list(v)) ch.push_back(c);
    a->channels = ch;
    return run_compare(*a);
  };
}

}  // namespace fowt::apps
