#include "analysis/run_estimate.hpp"

#include <cmath>
#include <cstdio>

#include <unistd.h>

#include <variant>

#include "aero/full_field_wind.hpp"
#include "hydro/sea_state.hpp"

namespace fowt::analysis {

RunEstimate estimate_run(const coupling::SystemDefinition& sys, std::size_t channels) {
  RunEstimate e;
  const double dt = sys.sim.dt_s, t_end = sys.sim.t_end_s;
  e.steps = dt > 0.0 && t_end > 0.0 ? std::round(t_end / dt) : 0.0;
  e.rows = std::floor(e.steps / std::max(1, sys.out.decimation)) + 1.0;
  e.channels = channels;
  // Text: "%10.4f" for the time then "\t%14.7E" per channel and a newline (io/openfast_out.cpp);
  // binary: float64 (FileID 3) or int16 (FileID 2) per value.
  const double per_row = sys.out.format == coupling::OutputFormat::text
                             ? 10.0 + 15.0 * static_cast<double>(channels > 0 ? channels - 1 : 0) + 1.0
                             : (sys.out.format == coupling::OutputFormat::binary ? 8.0 : 2.0) * static_cast<double>(channels);
  e.output_bytes = e.rows * per_row;
  e.wave_components = hydro::discretise(sys.waves, sys.sea, sys.wave_discretisation).size();
  if (sys.out.format != coupling::OutputFormat::text) e.memory_bytes += e.rows * 8.0 * static_cast<double>(channels);
  if (const auto* ff = std::get_if<aero::FullFieldWindDefinition>(&sys.wind); ff && ff->data)
    e.memory_bytes += 4.0 * static_cast<double>(ff->data->grid.size() + ff->data->tower.size());
  return e;
}

std::string byte_text(double b) {
  char s[64];
  if (b >= 1e15) std::snprintf(s, sizeof s, "%.3g PB", b / 1e15);
  else if (b >= 1e12) std::snprintf(s, sizeof s, "%.3g TB", b / 1e12);
  else if (b >= 1e9) std::snprintf(s, sizeof s, "%.3g GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(s, sizeof s, "%.3g MB", b / 1e6);
  else std::snprintf(s, sizeof s, "%.3g kB", b / 1e3);
  return s;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

namespace {
/// What holds the memory and what to change.
std::string memory_text(const RunEstimate& e) {
  return byte_text(e.memory_bytes) + " of memory (a binary output's rows are held until its end, " +
         std::to_string(e.channels) + " channels; a full-field wind's grid): outputs.format: text writes the rows as "
         "they come, or raise outputs.decimation, choose fewer channels, shorten simulation.t_end";
}
}  // namespace

std::string memory_refusal(const RunEstimate& e, double physical) {
  if (!(physical > 0.0) || !(e.memory_bytes > physical)) return "";
  return "the run would need about " + memory_text(e) + "; this machine has " + byte_text(physical);
}

std::vector<std::string> estimate_warnings(const RunEstimate& e, double physical) {
  std::vector<std::string> w;
  char s[400];
  if (e.steps > 1e8) {
    // At the demo case's 250-300 us a step (README "Speed"): days.
    std::snprintf(s, sizeof s, "%.3g time steps (simulation.t_end / dt): about %.3g h of computing at 300 us a step",
                  e.steps, e.steps * 300e-6 / 3600.0);
    w.push_back(s);
  }
  if (e.output_bytes > 10e9)
    w.push_back(byte_text(e.output_bytes) + " of output (" + std::to_string(e.channels) +
                " channels): raise outputs.decimation, choose fewer channels, or outputs.format: binary_int16");
  if (e.wave_components > 50000) {
    std::snprintf(s, sizeof s,
                  "%zu wave components: the kinematics set-up grows with them (minutes past 1e5); narrow the "
                  "cut-offs (cutoff_hz) or shorten environment.wave_repeat_period",
                  e.wave_components);
    w.push_back(s);
  }
  if (physical > 0.0 && e.memory_bytes > 0.25 * physical && e.memory_bytes <= physical)
    w.push_back("about " + memory_text(e) + " (this machine has " + byte_text(physical) + ")");
  return w;
}

}  // namespace fowt::analysis
