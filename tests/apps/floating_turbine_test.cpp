// The NREL 5 MW on the OC4 DeepCwind semi, fully coupled (cases/oc4_5mw/), through the real CLI.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/openfast_out.hpp"
#include "support/linear_modes_csv.hpp"
#include "support/out_stats.hpp"
#include "support/oc4_reference.hpp"

namespace {

namespace fs = std::filesystem;

using fowt::test::mean_after;

}  // namespace

// Rated wind in still water (issue #6): mean generator power 5 MW +- 2 % (TP-500-38060 Table 1-1,
// rated power 5 MW). The platform pitches back about 3.5 deg under the mean thrust, which turns the
// rotor out of the wind and costs a little power (the floating controller holds constant torque;
// below rated speed it follows the region-2.5 line), so this is a real check of the coupling, not
// of the controller alone. The mean offsets are printed for the README.
TEST(FloatingTurbine, Oc4RatedWindStillWaterMeanPower) {
  const fs::path dir = fs::temp_directory_path() / ("fowt_oc4_5mw_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Under the sanitizers the same coupled path runs for 20 s (memory errors show at once; the
  // physics below needs the 100 s of settling, in the Release build).
  const bool sanitized = std::getenv("FOWT_SANITIZED") != nullptr;
  const std::string cmd = std::string(FOWT_CLI) + " run " + FOWT_SOURCE_DIR +
                          "/cases/oc4_5mw/rated_still_water.yaml -o " + dir.string() + " --quiet" +
                          (sanitized ? " --set simulation.t_end=20" : "");
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  if (sanitized) GTEST_SKIP() << "sanitizer build: the 20 s run completed; the power check needs the Release build's 100 s";
  const auto t = fowt::io::read_openfast_out((dir / "rated_still_water.out").string());
  const double P = mean_after(t, "GenPwr", 100.0);
  std::printf("OC4 + NREL 5 MW, 11.4 m/s, still water: GenPwr %.1f kW, RotSpeed %.3f rpm, PtfmSurge %.2f m, "
              "PtfmPitch %.2f deg, RotThrust %.1f kN, TTDspFA %.3f m\n",
              P, mean_after(t, "RotSpeed", 100.0), mean_after(t, "PtfmSurge", 100.0), mean_after(t, "PtfmPitch", 100.0),
              mean_after(t, "RotThrust", 100.0), mean_after(t, "TTDspFA", 100.0));
  EXPECT_NEAR(P, 5000.0, 0.02 * 5000.0);
  // The static offsets the thrust causes: surge downwind, pitch back (positive about y).
  EXPECT_GT(mean_after(t, "PtfmSurge", 100.0), 0.0);
  EXPECT_GT(mean_after(t, "PtfmPitch", 100.0), 0.0);
}

// Step-size study and HHT-vs-SUNDIALS cross-check on one coupled case (issue #6): the rated-wind
// JONSWAP case over 120 s (statistics after 30 s) at dt 0.025 s and 0.05 s (HHT) and with ARKODE's
// adaptive explicit RK (rtol 1e-6): means within 2 % of the std (or of the mean), stds within 2 %.
// The full 600 s study (0.0125-0.05 s, bench/step_size_study.sh) is in docs/coupling.md.
TEST(FloatingTurbine, StepSizeAndIntegratorGiveTheSameStatistics) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build covers these code paths in shorter tests)";
  const fs::path dir = fs::temp_directory_path() / ("fowt_oc4_5mw_dt_" + std::to_string(::getpid()));
  const std::string kase = std::string(FOWT_SOURCE_DIR) + "/cases/oc4_5mw/rated_jonswap.yaml";
  struct Run {
    const char* name;
    std::string set;
  };
  const Run runs[] = {{"dt0025", "--set simulation.dt=0.025"},
                      {"dt005", "--set simulation.dt=0.05"},
                      {"arkode", "--set simulation.dt=0.025 --set 'simulation.integrator={type: arkode, rtol: 1e-6, atol: 1e-8}'"}};
  std::vector<fowt::io::OutTable> t;
  for (const Run& r : runs) {
    const fs::path d = dir / r.name;
    const std::string cmd = std::string(FOWT_CLI) + " run " + kase + " -o " + d.string() +
                            " --quiet --set simulation.t_end=120 " + r.set;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    t.push_back(fowt::io::read_openfast_out((d / "rated_jonswap.out").string()));
  }
  auto stats = [](const fowt::io::OutTable& tab, const std::string& c, double& mean, double& sd) {
    const auto& time = tab.columns[0];
    const auto& x = tab.columns[static_cast<std::size_t>(tab.index(c))];
    double s = 0, s2 = 0;
    int n = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (time[k] >= 30.0) {
        s += x[k];
        s2 += x[k] * x[k];
        ++n;
      }
    mean = s / n;
    sd = std::sqrt(std::max(0.0, s2 / n - mean * mean));
  };
  for (const char* c : {"PtfmSurge", "PtfmHeave", "PtfmPitch", "GenPwr", "RotSpeed", "RotThrust", "TwrBsMyt", "FAIRTEN2"}) {
    double m0, s0;
    stats(t[0], c, m0, s0);
    for (std::size_t k = 1; k < t.size(); ++k) {
      double m, s;
      stats(t[k], c, m, s);
      std::printf("%-9s %-7s mean %12.5g (%+.2f%% of std)  std %11.5g (%+.2f%%)\n", c, runs[k].name, m,
                  100 * (m - m0) / s0, s, 100 * (s - s0) / s0);
      EXPECT_NEAR(m, m0, 0.02 * std::max(s0, 0.05 * std::abs(m0))) << c << " " << runs[k].name;
      EXPECT_NEAR(s, s0, 0.02 * s0) << c << " " << runs[k].name;
    }
  }
  fs::remove_all(dir);
}

// Free decays of the full system (issue #6): platform, mooring, flexible tower, RNA and the rotor
// DOF idling with the blades feathered, no wind, still water, released about the static
// equilibrium (cases/oc4_5mw/free_decay_*.yaml). Natural periods from the zero up-crossings,
// damping ratios from the logarithmic decrement of the first peaks (printed for the README).
// References: heave 17.3 s from OC4 Phase II (FAST, within 3 %); surge, sway, roll, pitch and yaw
// from the linear models of the published data (tests/support/oc4_reference.hpp; roll = pitch and
// sway = surge by the platform's symmetry), because the OC4 Phase II surge 107 s, pitch/roll
// 26.8/26.7 s and yaw 82 s are not reproduced by the published inputs themselves (README); the
// Phase II values are printed beside.
TEST(FloatingTurbine, FullSystemFreeDecayPeriods) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build covers these code paths in shorter tests)";
  const fs::path dir = fs::temp_directory_path() / ("fowt_oc4_5mw_fd_" + std::to_string(::getpid()));
  const auto [T_surge_ref, T_pitch_ref] = fowt::test::oc4_surge_pitch_periods();
  struct Decay {
    const char *name, *channel;
    double ref, phase2;
  };
  for (const Decay& d : {Decay{"surge", "PtfmSurge", T_surge_ref, 107.0}, Decay{"sway", "PtfmSway", T_surge_ref, 113.0},
                         Decay{"heave", "PtfmHeave", 17.3, 17.3}, Decay{"roll", "PtfmRoll", T_pitch_ref, 26.7},
                         Decay{"pitch", "PtfmPitch", T_pitch_ref, 26.8}, Decay{"yaw", "PtfmYaw", fowt::test::oc4_yaw_period(), 82.0}}) {
    const std::string name = std::string("free_decay_") + d.name;
    const std::string cmd = std::string(FOWT_CLI) + " run " + FOWT_SOURCE_DIR + "/cases/oc4_5mw/" + name +
                            ".yaml -o " + dir.string() + " --quiet";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const auto t = fowt::io::read_openfast_out((dir / (name + ".out")).string());
    const double T = fowt::test::period(t, d.channel);
    // Damping ratio from the first two positive peaks about the final mean.
    const auto& x = t.columns[static_cast<std::size_t>(t.index(d.channel))];
    double mean = 0.0;
    for (std::size_t i = x.size() - x.size() / 5; i < x.size(); ++i) mean += x[i] / static_cast<double>(x.size() / 5);
    std::vector<double> peaks;
    for (std::size_t i = 1; i + 1 < x.size(); ++i)
      if (x[i] - mean > 0.0 && x[i] > x[i - 1] && x[i] >= x[i + 1]) peaks.push_back(x[i] - mean);
    const double delta = peaks.size() >= 2 ? std::log(peaks[0] / peaks[1]) : NAN;
    const double zeta = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
    std::printf("full system %-5s period %7.2f s (reference %.2f s, OC4 Phase II %.1f s), damping ratio %.1f %%\n",
                d.name, T, d.ref, d.phase2, 100 * zeta);
    EXPECT_NEAR(T, d.ref, 0.03 * d.ref) << d.name;
  }
  fs::remove_all(dir);
}

namespace {

// Damping ratios between successive positive peaks of channel c about its final mean.
std::vector<double> peak_damping(const fowt::io::OutTable& t, const std::string& c) {
  const auto& x = t.columns[static_cast<std::size_t>(t.index(c))];
  double mean = 0.0;
  for (std::size_t i = x.size() - x.size() / 4; i < x.size(); ++i) mean += x[i] / static_cast<double>(x.size() / 4);
  std::vector<double> pk, z;
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] - mean > 0.0 && x[i] > x[i - 1] && x[i] >= x[i + 1]) pk.push_back(x[i] - mean);
  for (std::size_t i = 1; i < pk.size(); ++i) {
    const double d = std::log(pk[i - 1] / pk[i]);
    z.push_back(d / std::sqrt(4 * M_PI * M_PI + d * d));
  }
  return z;
}

// The pitch-dominated mode's damping ratio from `fowtsim linear`'s modes CSV.
double linear_pitch_damping(const fs::path& csv) {
  const auto modes = fowt::test::read_linear_modes(csv);
  if (!modes.count("pitch")) ADD_FAILURE() << "no pitch mode in " << csv;
  return modes.count("pitch") ? modes.at("pitch").damping_ratio : NAN;
}

}  // namespace

// Aerodynamic pitch damping, operational vs parked (issue #7): the operating rotor at 8 m/s adds
// damping to the platform's pitch mode, the feathered rotor almost none. The time domain's share
// (pitch decays of 1.5 deg about the equilibrium, cases/oc4_5mw/pitch_decay_{operating,parked}_8mps:
// the operating decay's first three cycles minus the parked decay's at the nearest amplitudes, which
// removes the hull's drag damping common to both) against the linear model's (operating minus
// parked pitch-mode damping ratio of `fowtsim linear` on the same files), within 25 %.
TEST(FloatingTurbine, LinearModelShowsTheTimeDomainAerodynamicPitchDamping) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long runs: Release build only (the sanitizer build covers these code paths in shorter tests)";
  const fs::path dir = fs::temp_directory_path() / ("fowt_oc4_5mw_aero_" + std::to_string(::getpid()));
  double td[2], lin[2];
  const char* modes[2] = {"operating", "parked"};
  for (int k = 0; k < 2; ++k) {
    const std::string name = std::string("pitch_decay_") + modes[k] + "_8mps";
    const std::string kase = std::string(FOWT_SOURCE_DIR) + "/cases/oc4_5mw/" + name + ".yaml";
    ASSERT_EQ(std::system((std::string(FOWT_CLI) + " run " + kase + " -o " + dir.string() +
                           " --quiet --set simulation.initial.pitch_deg=1.5 --set simulation.t_end=170").c_str()),
              0);
    ASSERT_EQ(std::system((std::string(FOWT_CLI) + " linear " + kase + " -o " + dir.string() + " > /dev/null").c_str()), 0);
    const auto z = peak_damping(fowt::io::read_openfast_out((dir / (name + ".out")).string()), "PtfmPitch");
    ASSERT_GE(z.size(), 5u) << name;
    const std::size_t first = k == 0 ? 0 : 2;  // parked: cycles at the operating decay's amplitudes
    td[k] = (z[first] + z[first + 1] + z[first + 2]) / 3.0;
    lin[k] = linear_pitch_damping(dir / (name + "_linear_modes.csv"));
  }
  const double aero_td = td[0] - td[1], aero_lin = lin[0] - lin[1];
  std::printf("pitch damping ratio: time domain operating %.2f %%, parked %.2f %% (aero %.2f %%); linear operating "
              "%.2f %%, parked %.2f %% (aero %.2f %%)\n",
              100 * td[0], 100 * td[1], 100 * aero_td, 100 * lin[0], 100 * lin[1], 100 * aero_lin);
  EXPECT_GT(aero_lin, 0.03);  // clearly damped by the operating rotor
  EXPECT_NEAR(aero_lin, aero_td, 0.25 * aero_td);
  fs::remove_all(dir);
}

namespace {

// Magnitude column `channel` of a `fowtsim rao` table: {frequency, |H|}.
std::pair<std::vector<double>, std::vector<double>> rao_column(const fs::path& csv, const std::string& channel) {
  std::ifstream f(csv);
  std::vector<double> fr, mag;
  int col = -1;
  for (std::string line; std::getline(f, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (col < 0) {
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i].rfind(channel + "_mag_", 0) == 0) col = static_cast<int>(i);
      if (col < 0) ADD_FAILURE() << "no " << channel << " in " << csv;
      if (col < 0) break;
      continue;
    }
    fr.push_back(std::stod(cells[0]));
    mag.push_back(std::stod(cells[static_cast<std::size_t>(col)]));
  }
  return {fr, mag};
}

}  // namespace

// Operational vs parked in the same white-noise sea (issue #6): the operating rotor's aerodynamic
// damping lowers the platform-pitch RAO peak clearly, while surge and heave barely change
// (docs/img/oc4_5mw_operating_vs_parked_rao.png from the full 2200 s cases). 1200 s runs here. Long
// coupled runs: skipped in the sanitizer build (FOWT_SANITIZED), whose purpose is memory errors; the
// same code paths run there in the shorter coupled tests.
TEST(FloatingTurbine, OperatingRotorLowersThePitchRaoPeakNotSurgeOrHeave) {
  if (std::getenv("FOWT_SANITIZED")) GTEST_SKIP() << "long coupled runs: Release build only";
  const fs::path dir = fs::temp_directory_path() / ("fowt_oc4_5mw_wn_" + std::to_string(::getpid()));
  const char* modes[2] = {"operating", "parked"};
  fs::path rao[2];
  for (int k = 0; k < 2; ++k) {
    const std::string name = std::string("white_noise_") + modes[k] + "_10p5mps";
    const std::string run = std::string(FOWT_CLI) + " run " + FOWT_SOURCE_DIR + "/cases/oc4_5mw/" + name + ".yaml -o " +
                            dir.string() + " --quiet --set simulation.t_end=1200";
    ASSERT_EQ(std::system(run.c_str()), 0) << run;
    const std::string r = std::string(FOWT_CLI) + " rao " + (dir / (name + ".out")).string() +
                          " --start 200 --segment 300 -c PtfmSurge,PtfmHeave,PtfmPitch -o " + dir.string() + " 2>/dev/null";
    ASSERT_EQ(std::system(r.c_str()), 0) << r;
    rao[k] = dir / (name + "_rao.csv");
  }
  auto peak = [](const std::vector<double>& f, const std::vector<double>& m, double lo, double hi) {
    double p = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f[i] >= lo && f[i] <= hi) p = std::max(p, m[i]);
    return p;
  };
  const auto po = rao_column(rao[0], "PtfmPitch"), pp = rao_column(rao[1], "PtfmPitch");
  const auto ho = rao_column(rao[0], "PtfmHeave"), hp = rao_column(rao[1], "PtfmHeave");
  const auto so = rao_column(rao[0], "PtfmSurge"), sp = rao_column(rao[1], "PtfmSurge");
  // Resonances from the free decays: pitch 0.039 Hz, heave 0.058 Hz.
  const double pitch_o = peak(po.first, po.second, 0.03, 0.05), pitch_p = peak(pp.first, pp.second, 0.03, 0.05);
  const double heave_o = peak(ho.first, ho.second, 0.05, 0.065), heave_p = peak(hp.first, hp.second, 0.05, 0.065);
  double s_ratio = 0;
  int n = 0;
  for (std::size_t i = 0; i < so.first.size() && i < sp.first.size(); ++i)
    if (so.first[i] >= 0.05 && so.first[i] <= 0.2) {
      s_ratio += so.second[i] / sp.second[i];
      ++n;
    }
  s_ratio /= std::max(1, n);
  std::printf("white noise 10.5 m/s: pitch RAO peak operating %.3f deg/m, parked %.3f (ratio %.2f); heave peak %.3f vs "
              "%.3f; surge RAO 0.05-0.2 Hz operating/parked %.3f on average\n",
              pitch_o, pitch_p, pitch_o / pitch_p, heave_o, heave_p, s_ratio);
  EXPECT_LT(pitch_o, 0.7 * pitch_p);
  EXPECT_NEAR(heave_o, heave_p, 0.10 * heave_p);
  EXPECT_NEAR(s_ratio, 1.0, 0.10);
  fs::remove_all(dir);
}
