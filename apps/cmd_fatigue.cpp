// fowtsim fatigue RUN.out... [-c CH,..] [--m 3,4,10] [--start T] [--end T] [--neq N | --feq HZ]
//                [--weights W1,W2,.. [--life-years Y]] [-o FILE.csv]
// Rainflow counting (ASTM E1049-85, post/rainflow.hpp) and damage-equivalent loads (MLife's
// definitions, post/fatigue.hpp) of each channel of each record; with --weights, the lifetime DEL
// over the records. One CSV row a (record, channel, m); docs/postprocessing.md.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "apps/post_channels.hpp"
#include "core/error.hpp"
#include "io/output_table.hpp"
#include "io/output_file.hpp"
#include "post/fatigue.hpp"
#include "post/rainflow.hpp"
#include "post/statistics.hpp"

namespace fowt::apps {
namespace fs = std::filesystem;
namespace {

constexpr double kYear_s = 365.25 * 86400.0;

struct FatigueArgs {
  std::vector<std::string> runs;
  std::vector<std::string> channels;
  std::vector<std::string> m_text{"3,4,10"};
  post::TimeWindow window;
  double n_eq = 0.0;       ///< 0: f_eq times each record's duration
  double f_eq_hz = 1.0;
  bool n_eq_given = false, f_eq_given = false;
  std::vector<std::string> weights_text;
  double life_years = 20.0;
  bool life_given = false;
  std::string output;  ///< a CSV file; "" = stdout
};

std::vector<double> parse_list(const std::vector<std::string>& texts, const std::string& opt) {
  std::vector<double> v;
  for (const auto& t : texts)
    for (const auto& item : split_list(t)) v.push_back(parse_number("fatigue", opt, item));
  return v;
}

struct Record {
  std::string path;
  double duration_s = 0.0;
  struct Channel {
    std::string name, unit;
    std::vector<post::Cycle> cycles;
  };
  std::vector<Channel> channels;
};

Record count_record(const std::string& path, const FatigueArgs& a) {
  const io::OutTable t = io::read_output_table(path);  // text .out or binary .outb, by content
  if (t.columns.empty() || t.columns[0].size() < 2) throw InputError("fatigue: " + path + " has fewer than 2 data rows");
  const std::vector<std::size_t> ch = channel_list(t, a.channels, "fatigue", path);
  const std::vector<double>& time = t.columns[0];
  const post::IndexRange r = post::window_indices(time, a.window);
  if (r.size() < 2) throw InputError("fatigue: " + path + ": fewer than 2 samples in the time window");
  post::sample_interval(std::span<const double>(time).subspan(r.first, r.size()));  // uniform sampling
  Record rec;
  rec.path = path;
  rec.duration_s = time[r.last - 1] - time[r.first];
  for (const std::size_t i : ch) {
    const std::span<const double> x = std::span<const double>(t.columns[i]).subspan(r.first, r.size());
    for (std::size_t k = 0; k < x.size(); ++k)
      if (!std::isfinite(x[k]))
        throw InputError("fatigue: " + path + ": channel " + t.names[i] + " is not finite at t = " +
                         std::to_string(time[r.first + k]) + " s");
    rec.channels.push_back({t.names[i], t.units[i], post::rainflow(x)});
  }
  return rec;
}

int run_fatigue(const FatigueArgs& a) {
  const std::vector<double> ms = parse_list(a.m_text, "--m");
  if (ms.empty()) throw InputError("fatigue: --m needs at least one Wöhler exponent");
  for (double m : ms)
    if (!(m > 0.0)) throw InputError("fatigue: --m: every Wöhler exponent must be > 0");
  if (a.n_eq_given && a.f_eq_given) throw InputError("fatigue: give --neq or --feq, not both");
  const std::vector<double> w = parse_list(a.weights_text, "--weights");
  if (!w.empty() && w.size() != a.runs.size())
    throw InputError("fatigue: --weights has " + std::to_string(w.size()) + " value(s) for " +
                     std::to_string(a.runs.size()) + " record(s): give one fraction of the design life per record");
  for (double x : w)
    if (!(x >= 0.0)) throw InputError("fatigue: --weights: every weight must be >= 0");
  if (a.life_given && w.empty()) throw InputError("fatigue: --life-years goes with --weights");
  if (!(a.life_years > 0.0)) throw InputError("fatigue: --life-years must be > 0");
  if (!(a.window.t_start_s <= a.window.t_end_s)) throw InputError("fatigue: --start is after --end");

  std::vector<Record> recs;
  for (const auto& p : a.runs) recs.push_back(count_record(p, a));
  for (std::size_t j = 1; j < recs.size(); ++j) {
    bool same = recs[j].channels.size() == recs[0].channels.size();
    for (std::size_t c = 0; same && c < recs[0].channels.size(); ++c) same = recs[j].channels[c].name == recs[0].channels[c].name;
    if (!same && !w.empty())
      throw InputError("fatigue: " + recs[j].path + " does not have the channels of " + recs[0].path +
                       " (a lifetime sum needs the same channels in every record: select them with -c)");
  }

  std::ostringstream csv;
  csv << std::setprecision(10);
  csv << "# fowtsim " << FOWT_VERSION << " fatigue; rainflow ASTM E1049-85 5.4.4 with half cycles (count 0.5); "
      << "DEL = (sum n S^m / n_eq)^(1/m), no mean correction; ";
  if (a.n_eq_given) csv << "n_eq " << a.n_eq;
  else csv << "n_eq = " << a.f_eq_hz << " Hz x duration";
  csv << "; window [" << a.window.t_start_s << ", " << a.window.t_end_s << "] s\n";
  csv << "record,channel,unit,m,duration_s,cycles,n_eq,del\n";
  for (const Record& r : recs) {
    const double n_eq = a.n_eq_given ? a.n_eq : a.f_eq_hz * r.duration_s;
    for (const auto& c : r.channels) {
      double n = 0.0;
      for (const auto& k : c.cycles) n += k.count;
      for (double m : ms)
        csv << r.path << "," << c.name << "," << c.unit << "," << m << "," << r.duration_s << "," << n << "," << n_eq
            << "," << post::damage_equivalent_load(c.cycles, m, n_eq) << "\n";
    }
  }
  if (!w.empty()) {
    const double life_s = a.life_years * kYear_s;
    const double n_eq_life = a.n_eq_given ? a.n_eq : a.f_eq_hz * life_s;
    for (std::size_t c = 0; c < recs[0].channels.size(); ++c)
      for (double m : ms) {
        std::vector<post::LifetimeShare> shares;
        for (std::size_t j = 0; j < recs.size(); ++j)
          shares.push_back({post::range_moment(recs[j].channels[c].cycles, m), recs[j].duration_s, w[j]});
        csv << "lifetime," << recs[0].channels[c].name << "," << recs[0].channels[c].unit << "," << m << "," << life_s
            << ",," << n_eq_life << "," << post::lifetime_del(shares, m, life_s, n_eq_life) << "\n";
      }
  }

  io::write_text(a.output, csv.str(), "fatigue");
  std::fprintf(stderr, "fowtsim fatigue: %zu record(s), %zu channel(s), m =", recs.size(), recs[0].channels.size());
  for (double m : ms) std::fprintf(stderr, " %g", m);
  std::fprintf(stderr, "%s -> %s\n", w.empty() ? "" : ", lifetime DEL", a.output.empty() ? "stdout" : a.output.c_str());
  return 0;
}

}  // namespace

Action add_fatigue(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("fatigue", "rainflow counts and damage-equivalent loads of .out channels (docs/postprocessing.md)");
  auto a = std::make_shared<FatigueArgs>();
  cmd->add_option("runs", a->runs, "OpenFAST-style text .out or binary .outb time series (ours or OpenFAST's), one or more")
      ->required()
      ->type_name("RUN.out...");
  add_repeatable(*cmd, "-c,--channels", a->channels, "CH,..",
                 "channels, comma-separated, names case-insensitive; repeatable (default: every one but Time)");
  cmd->add_option("--m", a->m_text, "Wöhler exponents, comma-separated (default 3,4,10: welded steel 3-5, composites 10)")
      ->type_name("M1,M2,..")
      ->take_last();
  add_number(*cmd, "--start", a->window.t_start_s, "T", "leave out the samples before T [s] (a start-up transient)");
  add_number(*cmd, "--end", a->window.t_end_s, "T", "leave out the samples after T [s]");
  cmd->add_option_function<std::string>(
         "--neq",
         [a](const std::string& v) {
           a->n_eq = parse_number("fatigue", "--neq", v);
           a->n_eq_given = true;
           if (!(a->n_eq > 0.0)) throw InputError("fatigue: --neq must be > 0");
         },
         "equivalent cycles of every DEL (default: --feq times the record's duration, as MLife)")
      ->type_name("N");
  cmd->add_option_function<std::string>(
         "--feq",
         [a](const std::string& v) {
           a->f_eq_hz = parse_number("fatigue", "--feq", v);
           a->f_eq_given = true;
           if (!(a->f_eq_hz > 0.0)) throw InputError("fatigue: --feq must be > 0 Hz");
         },
         "the DEL's equivalent frequency [Hz] (default 1)")
      ->type_name("HZ");
  add_repeatable(*cmd, "--weights", a->weights_text, "W1,W2,..",
                 "the fraction of the design life each record stands for (e.g. a wind bin's probability over "
                 "its seeds): adds the lifetime DEL of each channel over --life-years");
  cmd->add_option_function<std::string>(
         "--life-years",
         [a](const std::string& v) {
           a->life_years = parse_number("fatigue", "--life-years", v);
           a->life_given = true;
         },
         "the design life of the lifetime DEL [years of 365.25 days] (default 20)")
      ->type_name("Y");
  cmd->add_option("-o,--output", a->output, "the table, a FILE (default: stdout)")->type_name("FILE.csv");
  return [a] {
    std::vector<std::string> ch;
    for (const auto& v : a->channels)
      for (auto& c : split_list(v)) ch.push_back(c);
    a->channels = ch;
    return run_fatigue(*a);
  };
}

}  // namespace fowt::apps
