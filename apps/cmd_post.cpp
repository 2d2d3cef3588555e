// Post-processing of a time series written as an OpenFAST-style text .out or an OpenFAST binary
// .outb (ours or OpenFAST's; io::read_output_table tells them apart by content):
//   fowtsim stats RUN.out [--start T] [--end T] [-c CH1,CH2] [-o FILE.csv] [--exceedance [--duration S]] [--plot]
//   fowtsim psd   RUN.out [-c CH1,..] [--segment S] [--start T] [--end T] [-o DIR] [--plot]
//   fowtsim rao   RUN.out [--wave CH] [-c CH1,..] [--band F1:F2] [--segment S] [--start T] [--end T] [-o DIR] [--plot]
// Tables are CSV with the units in the header names (docs/postprocessing.md); --plot runs
// scripts/plot_post.py with /usr/bin/python3 after the CSVs are written.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "core/error.hpp"
#include "core/suggest.hpp"
#include "io/output_table.hpp"
#include "io/output_file.hpp"
#include "post/peaks.hpp"
#include "apps/plot_runner.hpp"
#include "apps/post_channels.hpp"
#include "post/statistics.hpp"
#include "post/transfer_function.hpp"
#include "post/welch.hpp"

extern char** environ;

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

struct PostArgs {
  std::string cmd;
  std::string run_path;
  post::TimeWindow window;
  std::vector<std::string> channels;
  std::string output;  ///< stats: a CSV file ("" = stdout); psd, rao: a directory
  bool exceedance = false;
  double duration_s = 10800.0;
  bool duration_given = false;
  bool plot = false;
  double segment_s = 0.0;
  std::string wave = "Wave1Elev";
  std::optional<post::FrequencyBand> band;
  std::vector<std::string> compare;  ///< rao --compare: other RAO tables overlaid on the plot
};

/// RUN.out and the options every post-processing command takes: the time window and the channels
/// (`default_channels`: which ones without -c, for the help).
std::shared_ptr<PostArgs> add_post_options(CLI::App& cmd, const std::string& default_channels) {
  auto a = std::make_shared<PostArgs>();
  a->cmd = cmd.get_name();
  add_input_file(cmd, a->run_path, "RUN.out", "an OpenFAST-style text .out or binary .outb time series (ours or OpenFAST's)");
  add_number(cmd, "--start", a->window.t_start_s, "T", "leave out the samples before T [s] (default: the first)");
  add_number(cmd, "--end", a->window.t_end_s, "T", "leave out the samples after T [s] (default: the last)");
  add_repeatable(cmd, "-c,--channels", a->channels, "CH,..",
                 "channels, comma-separated, names case-insensitive; repeatable (default: " + default_channels + ")");
  return a;
}

/// --segment S: the Welch segment length (psd, rao).
void add_segment(CLI::App& cmd, const std::shared_ptr<PostArgs>& a) {
  cmd.add_option_function<std::string>(
         "--segment",
         [a](const std::string& v) {
           a->segment_s = parse_number(a->cmd, "--segment", v);
           if (!(a->segment_s > 0.0)) throw InputError(a->cmd + ": --segment must be > 0 s");
         },
         "Welch segment length [s] (default: 8 segments in the window, 50 % overlap)")
      ->type_name("S");
}

/// The checks of values alone (before the .out is read): the channels split, the window ordered.
void check_post_args(PostArgs& a) {
  std::vector<std::string> channels;
  for (const auto& v : a.channels)
    for (auto& c : split_list(v)) channels.push_back(c);
  a.channels = channels;
  if (a.duration_given && !a.exceedance) throw InputError(a.cmd + ": --duration goes with --exceedance");
  if (!(a.window.t_start_s <= a.window.t_end_s)) throw InputError(a.cmd + ": --start is after --end");
  for (const auto& c : a.compare)
    if (!fs::exists(c)) throw InputError(a.cmd + ": --compare: no file " + c);
  if (!a.compare.empty()) a.plot = true;
}

std::size_t channel_index(const io::OutTable& t, const std::string& name, const PostArgs& a) {
  return apps::channel_index(t, name, a.cmd, a.run_path);
}

std::vector<std::size_t> channel_list(const io::OutTable& t, const std::vector<std::string>& names,
                                      const PostArgs& a) {
  return apps::channel_list(t, names, a.cmd, a.run_path);
}

/// A unit as a factor of a compound unit: "m" stays, "m/s" becomes "(m/s)", dimensionless becomes "1".
std::string unit_factor(const std::string& u) {
  if (u.empty() || u == "-") return "1";
  const bool simple = std::all_of(u.begin(), u.end(), [](unsigned char c) { return std::isalnum(c) || c == '%'; });
  return simple ? u : "(" + u + ")";
}
std::string unit_squared(const std::string& u) {
  if (u.empty() || u == "-") return "1";
  return unit_factor(u) + "2";
}
std::string unit_ratio(const std::string& num, const std::string& den) {
  const std::string n = (num.empty() || num == "-") ? "1" : (num.find('/') != std::string::npos ? "(" + num + ")" : num);
  return n + "/" + unit_factor(den);
}

std::ofstream open_csv(const fs::path& p, const PostArgs& a, const std::string& what) {
  std::ofstream f = io::open_output(p.string(), a.cmd);
  f << "# fowtsim " << FOWT_VERSION << " " << a.cmd << "; " << what << "; from " << a.run_path << "\n";
  f << std::setprecision(10);
  return f;
}

fs::path output_dir(const PostArgs& a) {
  const fs::path d = a.output.empty() ? fs::path(".") : fs::path(a.output);
  io::require_output_dir(d.string(), a.cmd);
  return d;
}

std::string window_text(const post::TimeWindow& w) {
  std::ostringstream s;
  s << "window [" << w.t_start_s << ", " << w.t_end_s << "] s";
  return s.str();
}

/// --plot: scripts/plot_post.py through apps/plot_runner.hpp.
void run_plot(const PostArgs& a, const std::vector<std::string>& script_args, const std::vector<fs::path>& written) {
  run_plot_script(a.cmd, script_args, written);
}

std::string num(double x) {
  std::ostringstream s;
  s << std::setprecision(10) << x;
  return s.str();
}

std::string join_names(const io::OutTable& t, const std::vector<std::size_t>& idx) {
  std::string s;
  for (auto i : idx) s += (s.empty() ? "" : ",") + t.names[i];
  return s;
}

/// The uniformly sampled window of a table: first index, count, and dt.
struct Sampled {
  post::IndexRange r;
  double dt_s = 0.0;
};
Sampled sampled_window(const io::OutTable& t, const PostArgs& a) {
  const auto& time = t.columns[0];
  Sampled s;
  s.r = post::window_indices(time, a.window);
  s.dt_s = post::sample_interval(std::span<const double>(time).subspan(s.r.first, s.r.size()));
  return s;
}

std::span<const double> slice(const std::vector<double>& c, const post::IndexRange& r) {
  return std::span<const double>(c).subspan(r.first, r.size());
}

io::OutTable read_table(const PostArgs& a) {
  io::OutTable t = io::read_output_table(a.run_path);  // text .out or binary .outb, by content
  if (t.columns.empty() || t.columns[0].empty()) throw InputError(a.cmd + ": " + a.run_path + " has no data rows");
  return t;
}

// ----------------------------------------------------------------------------------------------

int run_stats(const PostArgs& a) {
  const io::OutTable t = read_table(a);
  const std::vector<std::size_t> ch = channel_list(t, a.channels, a);
  const auto& time = t.columns[0];

  std::ostringstream csv;
  csv << std::setprecision(10);
  csv << "# fowtsim " << FOWT_VERSION << " stats; " << window_text(a.window) << "; population moments, kurtosis "
      << "not excess (Gaussian 3); from " << a.run_path << "\n";
  csv << "channel,unit,n,t_first_s,t_last_s,mean,std,min,max,t_min_s,t_max_s,skewness,kurtosis";
  if (a.exceedance) csv << ",Tz_s,n_peaks,duration_s,mpm_amplitude,mpm_max,mpm_min";
  csv << "\n";

  std::ostringstream exc;
  exc << std::setprecision(10);
  if (a.exceedance) {
    exc << "# fowtsim " << FOWT_VERSION << " stats --exceedance; peaks of x - mean between zero up-crossings; "
        << "empirical P = rank/(n+1); Rayleigh exp(-a^2/(2 std^2)); " << window_text(a.window) << "; from "
        << a.run_path << "\n";
    exc << "channel,unit,peak_above_mean,exceedance_empirical,exceedance_rayleigh\n";
  }
  for (const std::size_t i : ch) {
    const post::ChannelStats s = post::statistics(time, t.columns[i], a.window);
    csv << t.names[i] << "," << t.units[i] << "," << s.n << "," << s.t_first_s << "," << s.t_last_s << "," << s.mean
        << "," << s.std << "," << s.min << "," << s.max << "," << s.t_min_s << "," << s.t_max_s << "," << s.skewness
        << "," << s.kurtosis;
    if (a.exceedance) {
      const post::PeakAnalysis p = post::crossing_peaks(time, t.columns[i], a.window);
      double amp = std::nan("");
      if (!std::isfinite(p.Tz_s))
        std::fprintf(stderr, "fowtsim stats: %s: fewer than 2 zero up-crossings in the window; no Tz, no MPM\n",
                     t.names[i].c_str());
      else if (a.duration_s / p.Tz_s <= 1.0)
        std::fprintf(stderr, "fowtsim stats: %s: --duration %g s is not longer than Tz = %g s; no MPM\n",
                     t.names[i].c_str(), a.duration_s, p.Tz_s);
      else
        amp = post::most_probable_maximum(p.std, p.Tz_s, a.duration_s);
      csv << "," << p.Tz_s << "," << p.peaks.size() << "," << a.duration_s << "," << amp << "," << s.mean + amp << ","
          << s.mean - amp;
      const post::ExceedanceCurve c = post::exceedance(p.peaks, p.std);
      for (std::size_t k = 0; k < c.level.size(); ++k)
        exc << t.names[i] << "," << t.units[i] << "," << c.level[k] << "," << c.empirical[k] << "," << c.rayleigh[k]
            << "\n";
    }
    csv << "\n";
  }

  // Where the files go: -o FILE.csv, or stdout (and ./<run> for the extra files).
  std::vector<fs::path> written;
  fs::path base;
  io::write_text(a.output, csv.str(), "stats");
  if (a.output.empty()) {
    base = fs::path(".") / fs::path(a.run_path).stem();
  } else {
    const fs::path p(a.output);
    written.push_back(p);
    base = p.parent_path() / p.stem();
  }
  fs::path exc_path;
  if (a.exceedance) {
    exc_path = base.string() + "_exceedance.csv";
    std::ofstream f = io::open_output(exc_path.string(), "stats");
    f << exc.str();
    io::close_output(f, exc_path.string());
    written.push_back(exc_path);
  }
  std::fprintf(stderr, "fowtsim stats: %zu channel(s), %s -> %s%s%s\n", ch.size(), window_text(a.window).c_str(),
               a.output.empty() ? "stdout" : a.output.c_str(), a.exceedance ? ", " : "",
               a.exceedance ? exc_path.string().c_str() : "");
  if (a.plot) {
    const fs::path png = base.string() + "_timeseries.png";
    run_plot(a,
             {"timeseries", "--out", png.string(), "--start=" + num(a.window.t_start_s), "--end=" + num(a.window.t_end_s),
              a.run_path, join_names(t, ch)},
             written);
    std::fprintf(stderr, "fowtsim stats: plot -> %s\n", png.string().c_str());
    if (a.exceedance) {
      const fs::path epng = base.string() + "_exceedance.png";
      run_plot(a, {"exceedance", "--out", epng.string(), exc_path.string()}, written);
      std::fprintf(stderr, "fowtsim stats: plot -> %s\n", epng.string().c_str());
    }
  }
  return 0;
}

int run_psd(const PostArgs& a) {
  const io::OutTable t = read_table(a);
  const std::vector<std::size_t> ch = channel_list(t, a.channels, a);
  const Sampled w = sampled_window(t, a);
  post::WelchOptions opt;
  opt.segment_s = a.segment_s;

  std::vector<post::Spectrum> s;
  for (const std::size_t i : ch) s.push_back(post::welch_psd(slice(t.columns[i], w.r), w.dt_s, opt));
  const fs::path dir = output_dir(a);
  const fs::path p = dir / (fs::path(a.run_path).stem().string() + "_psd.csv");
  {
    std::ostringstream what;
    what << "one-sided Welch PSD, Hann window, 50 % overlap, mean removed per segment; segment "
         << s[0].segment_samples << " samples (" << s[0].segment_samples * w.dt_s << " s), " << s[0].n_segments
         << " segments, df " << s[0].df_Hz << " Hz; integral S df = variance; " << window_text(a.window);
    std::ofstream f = open_csv(p, a, what.str());
    f << "frequency_Hz";
    for (const std::size_t i : ch) f << "," << t.names[i] << "_" << unit_squared(t.units[i]) << "/Hz";
    f << "\n";
    for (std::size_t k = 0; k < s[0].frequency_Hz.size(); ++k) {
      f << s[0].frequency_Hz[k];
      for (const auto& sp : s) f << "," << sp.density[k];
      f << "\n";
    }
    io::close_output(f, p.string());
  }
  std::fprintf(stderr, "fowtsim psd: segment %zu samples (%.6g s), %zu segments, df %.6g Hz -> %s\n",
               s[0].segment_samples, s[0].segment_samples * w.dt_s, s[0].n_segments, s[0].df_Hz, p.string().c_str());
  for (std::size_t j = 0; j < ch.size(); ++j) {
    const post::ChannelStats st = post::statistics(t.columns[0], t.columns[ch[j]], a.window);
    const auto& d = s[j].density;
    const std::size_t kmax = d.size() > 1 ? static_cast<std::size_t>(std::max_element(d.begin() + 1, d.end()) - d.begin()) : 0;
    std::fprintf(stderr, "  %-12s variance %.6g (integral S df %.6g) %s2, peak at %.6g Hz (%.6g s)\n",
                 t.names[ch[j]].c_str(), st.std * st.std, s[j].integral(), unit_factor(t.units[ch[j]]).c_str(),
                 s[j].frequency_Hz[kmax], kmax ? 1.0 / s[j].frequency_Hz[kmax] : 0.0);
  }
  if (a.plot) {
    const fs::path png = dir / (fs::path(a.run_path).stem().string() + "_psd.png");
    run_plot(a, {"psd", "--out", png.string(), p.string()}, {p});
    std::fprintf(stderr, "fowtsim psd: plot -> %s\n", png.string().c_str());
  }
  return 0;
}

int run_rao(const PostArgs& a) {
  const io::OutTable t = read_table(a);
  const std::size_t iw = channel_index(t, a.wave, a);
  std::vector<std::size_t> ch;
  if (a.channels.empty()) {
    for (const char* n : {"PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw"})
      if (t.index(n) >= 0) ch.push_back(static_cast<std::size_t>(t.index(n)));
    if (ch.empty())
      throw InputError("rao: " + a.run_path + " has none of PtfmSurge..PtfmYaw; name the responses with -c CH1,CH2");
  } else {
    ch = channel_list(t, a.channels, a);
  }
  const Sampled w = sampled_window(t, a);
  post::WelchOptions opt;
  opt.segment_s = a.segment_s;
  const auto x = slice(t.columns[iw], w.r);
  const post::FrequencyBand band =
      a.band ? *a.band : post::energetic_band(post::welch_psd(x, w.dt_s, opt), 0.05);
  std::vector<post::TransferFunction> h;
  for (const std::size_t i : ch) h.push_back(post::transfer_function(x, slice(t.columns[i], w.r), w.dt_s, band, opt));

  const fs::path dir = output_dir(a);
  const fs::path p = dir / (fs::path(a.run_path).stem().string() + "_rao.csv");
  {
    std::ostringstream what;
    what << "H = S_xy/S_xx (x = " << t.names[iw] << "), phase > 0: response leads, coherence |S_xy|^2/(S_xx S_yy); "
         << "band [" << h[0].band.f_min_Hz << ", " << h[0].band.f_max_Hz << "] Hz"
         << (a.band ? "" : " (where S_xx >= 5 % of its peak)") << "; Welch segment " << h[0].segment_samples
         << " samples (" << h[0].segment_samples * w.dt_s << " s), " << h[0].n_segments << " segments, df "
         << h[0].df_Hz << " Hz; " << window_text(a.window);
    std::ofstream f = open_csv(p, a, what.str());
    f << "frequency_Hz,period_s," << t.names[iw] << "_" << unit_squared(t.units[iw]) << "/Hz";
    for (const std::size_t i : ch) {
      const std::string& n = t.names[i];
      f << "," << n << "_mag_" << unit_ratio(t.units[i], t.units[iw]) << "," << n << "_phase_deg," << n
        << "_coherence_-";
    }
    f << "\n";
    for (std::size_t k = 0; k < h[0].frequency_Hz.size(); ++k) {
      const double fr = h[0].frequency_Hz[k];
      f << fr << "," << (fr > 0.0 ? 1.0 / fr : std::numeric_limits<double>::infinity()) << "," << h[0].input_density[k];
      for (const auto& tf : h) f << "," << tf.magnitude[k] << "," << tf.phase_deg[k] << "," << tf.coherence[k];
      f << "\n";
    }
    io::close_output(f, p.string());
  }
  std::fprintf(stderr, "fowtsim rao: %s -> %s, band [%.6g, %.6g] Hz, %zu bins, segment %.6g s, %zu segments -> %s\n",
               t.names[iw].c_str(), join_names(t, ch).c_str(), h[0].band.f_min_Hz, h[0].band.f_max_Hz,
               h[0].frequency_Hz.size(), h[0].segment_samples * w.dt_s, h[0].n_segments, p.string().c_str());
  if (a.plot) {
    const fs::path png = dir / (fs::path(a.run_path).stem().string() + "_rao.png");
    if (a.compare.empty()) {
      run_plot(a, {"rao", "--out", png.string(), p.string()}, {p});
    } else {  // this run's RAOs solid, the others' dashed, per channel
      std::vector<std::string> sa = {"rao_compare", "--out", png.string(), p.string()};
      for (const auto& c : a.compare) sa.push_back(c);
      run_plot(a, sa, {p});
    }
    std::fprintf(stderr, "fowtsim rao: plot -> %s\n", png.string().c_str());
  }
  return 0;
}

}  // namespace

Action add_stats(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("stats", "statistics of the channels of a .out (docs/postprocessing.md)");
  const auto a = add_post_options(*cmd, "every one but Time");
  cmd->add_option("-o,--output", a->output,
                  "unlike the other commands a FILE, not a folder: the statistics table (default: stdout); "
                  "the exceedance table and plots go beside it as <stem>_exceedance.csv, ... (<stem>: FILE "
                  "without .csv)")
      ->type_name("FILE.csv");
  cmd->add_flag("--exceedance", a->exceedance,
                "also Tz, the most probable maximum over --duration, and the peaks' exceedance table");
  cmd->add_option_function<std::string>(
         "--duration",
         [a](const std::string& v) {
           a->duration_s = parse_number("stats", "--duration", v);
           a->duration_given = true;
           if (!(a->duration_s > 0.0)) throw InputError("stats: --duration must be > 0 s");
         },
         "the storm duration of the most probable maximum [s] (default 10800, 3 h); with --exceedance")
      ->type_name("S");
  add_plot(*cmd, a->plot, "the time series into <stem>_timeseries.png, and with --exceedance the curves into "
                           "<stem>_exceedance.png (<stem>: FILE.csv without .csv, or ./<run> without -o)");
  return [a] {
    check_post_args(*a);
    return run_stats(*a);
  };
}

Action add_psd(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("psd", "Welch power spectral densities of the channels of a .out -> DIR/<run>_psd.csv");
  const auto a = add_post_options(*cmd, "every one but Time");
  add_output_dir(*cmd, a->output, "<run>_psd.csv (and <run>_psd.png)");
  add_segment(*cmd, a);
  add_plot(*cmd, a->plot, "the spectra into <run>_psd.png");
  return [a] {
    check_post_args(*a);
    return run_psd(*a);
  };
}

Action add_rao(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand(
      "rao", "RAOs (transfer functions from the wave elevation) of the channels of a .out -> DIR/<run>_rao.csv");
  const auto a = add_post_options(*cmd, "those of PtfmSurge .. PtfmYaw in the file");
  add_output_dir(*cmd, a->output, "<run>_rao.csv (and <run>_rao.png)");
  cmd->add_option("--wave", a->wave, "the input channel, the wave elevation (default Wave1Elev)")->type_name("CH");
  cmd->add_option_function<std::string>(
         "--band",
         [a](const std::string& v) {
           const auto colon = v.find(':');
           if (colon == std::string::npos) throw InputError("rao: --band expects F1:F2 in Hz, got '" + v + "'");
           post::FrequencyBand b{parse_number("rao", "--band", v.substr(0, colon)),
                                 parse_number("rao", "--band", v.substr(colon + 1))};
           if (!(b.f_min_Hz >= 0.0 && b.f_min_Hz < b.f_max_Hz))
             throw InputError("rao: --band F1:F2 needs 0 <= F1 < F2 (Hz), got '" + v + "'");
           a->band = b;
         },
         "frequencies of the table [Hz] (default: where the wave spectrum is >= 5 % of its peak)")
      ->type_name("F1:F2");
  add_segment(*cmd, a);
  add_plot(*cmd, a->plot, "the RAOs into <run>_rao.png");
  add_repeatable(*cmd, "--compare", a->compare, "RAO.csv",
                 "another RAO table (a `rao` or `linear` CSV) overlaid dashed on the plot; implies --plot; repeatable");
  return [a] {
    check_post_args(*a);
    return run_rao(*a);
  };
}

}  // namespace fowt::apps
