// The OC4 DeepCwind deck in OpenFAST v5.0.0's layout (data/oc4semi_deck/, byte-for-byte copies of
// data/oc4semi and data/nrel5mw) run as a deck with --hydro strip, against fowtsim's hand-written
// case cases/oc4_5mw/free_decay_*.yaml: the free-decay natural period within 1 % and damping ratio
// within 10 % (issue #23's criterion) in heave, pitch, surge and yaw, once each uses the other's
// coefficients where the two differ on purpose (README, "The OC4 deck against the hand-written case"):
// - the deck's Ca = 0 (HydroDyn takes the added mass from WAMIT): the deck run gets the hand-written
//   case's strip added-mass coefficients (Ca 1 on columns and pontoons, 0.355 on the base columns,
//   axial Ca 1.273 under the heave plates: cases/oc4/oc4_platform.yaml, which says why);
// - the hand-written case's platform is Robertson et al. 2014's lumped 1.3473e7 kg with the ballast
//   in it, its mooring MAP++'s quasi-static chains: it gets the deck's steel + filled-member ballast
//   and MoorDyn lumped-mass lines, as the import maps them (tests/io/openfast_deck_test.cpp).
// Both then run parked (blades at 90 deg, no wind), still water, dt 0.05 s, HHT alpha -0.05, from the
// same absolute initial offset (not from the static equilibrium: with lumped-mass lines fowtsim's
// equilibrium search does not converge yet, issue #25). What is left differs in how the deck states
// it: ElastoDyn's tower, RNA and rotor as the import maps them against turbines/nrel5mw/, and the
// deck's 25 members (base columns and their 0.06 m caps apart) against the case's 22.
// The deck's MAP++ variant (data/oc4semi_deck/.../5MW_OC4Semi_WSt_WavesWN_MAP.fst) against the case with
// its own lines (cases/oc4/oc4_mooring.yaml, transcribed from that MAP++ file), from the static
// equilibrium. Measured: periods equal to 0.01 %, damping ratios to 0.3 %.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/openfast_deck.hpp"
#include "io/output_table.hpp"
#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;

const fs::path kDeck = fs::path(FOWT_REFERENCE_DIR) / "oc4semi_deck" / "5MW_OC4Semi_WSt_WavesWN" / "5MW_OC4Semi_WSt_WavesWN.fst";
const fs::path kCases = fs::path(FOWT_REFERENCE_DIR).parent_path() / "cases" / "oc4_5mw";
const char* kAllow = "rigid_blades,rigid_drivetrain,fixed_yaw,quasi_steady_airfoils,excitation_state_space,first_order_waves";

std::string flow(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

std::string arg(const std::string& s) { return "'" + s + "'"; }  // no single quote in what is passed

struct Decay {
  double period_s = NAN, zeta = NAN;
};

/// Period: the mean interval of the first three zero up-crossings of the channel about its mean over
/// the last fifth; damping ratio: the mean of the logarithmic decrements of its first three positive
/// peaks, zeta = d / sqrt(4 pi^2 + d^2).
Decay decay(const fs::path& out, const std::string& ch) {
  const fowt::io::OutTable t = fowt::io::read_output_table(out.string());
  const std::vector<double>& time = t.columns[0];
  const std::vector<double>& raw = t.columns[static_cast<std::size_t>(t.index(ch))];
  const std::size_t n = raw.size();
  double mean = 0;
  for (std::size_t i = n - n / 5; i < n; ++i) mean += raw[i] / static_cast<double>(n / 5);
  std::vector<double> x(n), up, peaks;
  for (std::size_t i = 0; i < n; ++i) x[i] = raw[i] - mean;
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (x[i] < 0 && x[i + 1] >= 0) up.push_back(time[i] - x[i] * (time[i + 1] - time[i]) / (x[i + 1] - x[i]));
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (x[i] > 0 && x[i] > x[i - 1] && x[i] >= x[i + 1]) peaks.push_back(x[i]);
  Decay d;
  if (up.size() >= 3) d.period_s = (up[2] - up[0]) / 2.0;
  if (peaks.size() >= 3) {
    double z = 0;
    for (int k = 0; k < 2; ++k) {
      const double dl = std::log(peaks[static_cast<std::size_t>(k)] / peaks[static_cast<std::size_t>(k) + 1]);
      z += dl / std::sqrt(4.0 * M_PI * M_PI + dl * dl) / 2.0;
    }
    d.zeta = z;
  }
  return d;
}

struct Dof {
  const char* name;     // the test's name
  const char* dof;      // cases/oc4_5mw/free_decay_<dof>.yaml
  const char* initial;  // simulation.initial
  double t_end;
  const char* channel;
  bool map = false;     // the deck's MAP++ variant (..._MAP.fst): the case keeps its own MAP-derived lines
};

class Oc4DeckDecay : public ::testing::TestWithParam<Dof> {};

TEST_P(Oc4DeckDecay, DeckMatchesTheHandWrittenCase) {
  // The sanitizer build runs the heave decay of the deck (its readers and build); the other DOFs
  // are the same code over longer runs (CI's 40 minutes).
  if (std::getenv("FOWT_SANITIZED") && std::string(GetParam().dof) != "heave") GTEST_SKIP() << "long runs: Release build only";
  const Dof& p = GetParam();
  fowt::io::DeckImportOptions o;
  o.hydro_strip = true;
  for (const char* a : {"rigid_blades", "rigid_drivetrain", "fixed_yaw", "quasi_steady_airfoils", "excitation_state_space", "first_order_waves"})
    o.allow.insert(a);
  const fs::path fst = p.map ? kDeck.parent_path() / "5MW_OC4Semi_WSt_WavesWN_MAP.fst" : kDeck;
  const YAML::Node imported = YAML::Load(fowt::io::import_deck(fst.string(), fst.parent_path().string(), o).yaml);
  const std::string masses = flow(imported["platform"]["masses"]), mooring = flow(imported["mooring"]);
  const fs::path dir = fowt::test::fresh_temp_dir(std::string("fowt_oc4deck_") + p.name);
  fs::create_directories(dir);
  const std::string common = " --set " + arg(std::string("simulation.initial={") + p.initial + "}") + " --set simulation.t_end=" +
                             std::to_string(p.t_end);

  // The deck, with the hand-written case's strip added mass (members in the deck's order: 0 main
  // column, 1-3 upper columns, 4-6 base columns, 7-9 their caps with the heave-plate axial terms,
  // 10-24 pontoons and braces).
  std::string ca;
  for (int i = 0; i < 25; ++i)
    ca += " --set platform.hull.members." + std::to_string(i) + ".ca=" + (i >= 4 && i <= 9 ? "0.355" : "1.0");
  for (int i = 7; i <= 9; ++i) ca += " --set platform.hull.members." + std::to_string(i) + ".axial_a.ca=1.273";
  const std::string deck_log = (dir / "deck.log").string();
  ASSERT_EQ(fowt::test::run_cli("run " + fst.string() + " --hydro strip --allow " + kAllow + ca + " --set 'environment.waves=[]'" +
                                    " --set wind.speed_mps=0 --set 'rotor.controller={type: parked, pitch_deg: 90}'" +
                                    " --set simulation.dt=0.05 --set 'simulation.integrator={type: hht, alpha: -0.05}'" + common + " -o " +
                                    (dir / "deck").string(),
                                "", deck_log),
            0)
      << fowt::test::slurp(deck_log);
  // The hand-written case, with the deck's platform masses and mooring lines.
  const std::string hand_log = (dir / "hand.log").string();
  ASSERT_EQ(fowt::test::run_cli("run " + (kCases / (std::string("free_decay_") + p.dof + ".yaml")).string() + common + " --set " +
                                    arg("platform.masses=" + masses) + (p.map ? std::string() : " --set " + arg("mooring=" + mooring)) + " -o " +
                                    (dir / "hand").string(),
                                "", hand_log),
            0)
      << fowt::test::slurp(hand_log);

  const Decay deck = decay(dir / "deck" / (fst.stem().string() + ".out"), p.channel);
  const Decay hand = decay(dir / "hand" / (std::string("free_decay_") + p.dof + ".out"), p.channel);
  std::printf("%s: period deck %.3f s, case %.3f s; damping ratio deck %.4f, case %.4f\n", p.name, deck.period_s, hand.period_s,
              deck.zeta, hand.zeta);
  EXPECT_NEAR(deck.period_s / hand.period_s, 1.0, 0.01) << p.name;  // issue #23: within 1 % in period
  EXPECT_NEAR(deck.zeta / hand.zeta, 1.0, 0.10) << p.name;          // and 10 % in damping ratio
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Decays, Oc4DeckDecay,
                         ::testing::Values(Dof{"heave", "heave", "heave: 3.0", 100, "PtfmHeave"}, Dof{"pitch", "pitch", "pitch_deg: 5.0", 150, "PtfmPitch"},
                                           Dof{"surge", "surge", "surge: 10.0", 400, "PtfmSurge"}, Dof{"yaw", "yaw", "yaw_deg: 5.0", 250, "PtfmYaw"},
                                           // MAP++: the case's own quasi-static lines, from the static equilibrium as the case has it
                                           Dof{"heave_map", "heave", "equilibrium: true, heave: 3.0", 100, "PtfmHeave", true},
                                           Dof{"surge_map", "surge", "equilibrium: true, surge: 10.0", 400, "PtfmSurge", true}),
                         [](const ::testing::TestParamInfo<Dof>& i) { return std::string(i.param.name); });

}  // namespace
