// The OpenFAST r-test decks 5MW_OC4Semi_Linear and 5MW_OC3Spar_Linear (data/openfast_r_test/, copied
// byte for byte from OpenFAST/r-test dev @ cc0bb3b) through the deck import: ServoDyn's generator
// without a torque controller (VSContrl 0, GenModel 1 / 2) as `rotor.generator`, HydroDyn's
// ExctnDisp and WaveDisp, MAP++'s line flags as outputs, the rotor of a deck without aerodynamics;
// and bad decks of these keys (each an InputError naming file, line and key).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/openfast_deck.hpp"
#include "support/deck_edit.hpp"

using namespace fowt;
namespace fs = std::filesystem;

using fowt::test::edit_line;
using fowt::test::line_with;

namespace {

const fs::path kDir = fs::path(FOWT_REFERENCE_DIR) / "openfast_r_test";
const fs::path kSemi = kDir / "5MW_OC4Semi_Linear" / "5MW_OC4Semi_Linear.fst";
const fs::path kSpar = kDir / "5MW_OC3Spar_Linear" / "5MW_OC3Spar_Linear.fst";
const std::string kSD = "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat";
const std::string kHD = "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat";

io::DeckImportOptions allow(std::initializer_list<const char*> extra = {}) {
  io::DeckImportOptions o;
  o.allow = {"rigid_blades", "rigid_drivetrain", "fixed_yaw", "rotor_as_mass"};
  for (const char* e : extra) o.allow.insert(e);
  return o;
}

std::string import_error(const fs::path& fst, const io::DeckImportOptions& o) {
  try {
    io::import_deck(fst.string(), fst.parent_path().string(), o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// A copy of the deck folder `deck` with 5MW_Baseline beside it; returns its .fst.
fs::path copy_deck(const std::string& deck, const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("fowt_lindeck_" + tag + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  for (const std::string& sub : {deck, std::string("5MW_Baseline")}) fs::copy(kDir / sub, d / sub, fs::copy_options::recursive);
  for (auto& e : fs::recursive_directory_iterator(d)) fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  return d / deck / (deck + ".fst");
}

}  // namespace

// The OC4 semi linearisation deck: CompAero 0 (.fst:18), so fowtsim has no rotor: the RNA is a rigid
// mass and the rotor's spin (ElastoDyn.dat:33 RotSpeed 12 rpm) and ServoDyn's generator
// (ServoDyn.dat:20 GenModel 2) are left out, an approximation named rotor_as_mass; still water
// (SeaState.dat:16 WaveMod 0): HydroDyn does not use ExctnDisp 1 (HydroDyn.dat:7) nor WaveDisp 1
// (:54); MAP++'s tension_fair / tension_anch flags (MAP.dat:13) give FAIRTEN1-3, ANCHTEN1-3.
TEST(OpenFastLinearDeck, Oc4SemiImports) {
  io::DeckImportOptions without = allow();
  without.allow.erase("rotor_as_mass");
  const std::string e = import_error(kSemi, without);
  EXPECT_NE(e.find("5MW_OC4Semi_Linear.fst:18 CompAero = 0"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow rotor_as_mass"), std::string::npos) << e;
  EXPECT_NE(e.find("NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat:33 RotSpeed = 12 rpm"), std::string::npos) << e;
  EXPECT_NE(e.find(kSD + ":20 GenModel = 2"), std::string::npos) << e;

  const io::DeckImport d = io::import_deck(kSemi.string(), kSemi.parent_path().string(), allow());
  EXPECT_EQ(d.yaml.find("\nrotor:"), std::string::npos);
  EXPECT_EQ(d.yaml.find("generator:"), std::string::npos);
  bool exctn = false, wavedisp = false;
  for (const std::string& n : d.notes) {
    exctn = exctn || n.find(kHD + ":7 ExctnDisp = 1: not used") != std::string::npos;
    wavedisp = wavedisp || n.find(kHD + ":54 WaveDisp = 1: not used in still water") != std::string::npos;
  }
  EXPECT_TRUE(exctn);
  EXPECT_TRUE(wavedisp);
  const std::string ch = line_with(d.yaml, "  channels: [");
  for (const char* n : {"FAIRTEN1", "FAIRTEN2", "FAIRTEN3", "ANCHTEN1", "ANCHTEN3", "PtfmPitch", "TTDspFA", "Wave1Elev"})
    EXPECT_NE(ch.find(n), std::string::npos) << n << " in " << ch;
  const YAML::Node y = YAML::Load(d.yaml);
  EXPECT_EQ(y["platform"]["hull"]["model"].as<std::string>(), "potential_flow");
  EXPECT_EQ(y["mooring"]["model"].as<std::string>(), "quasi_static");
  EXPECT_DOUBLE_EQ(y["simulation"]["t_end"].as<double>(), 5.0);  // .fst:6 TMax 5
  EXPECT_NO_THROW(io::load_case_text(d.yaml, kSemi.string() + " (imported)", {}));
}

// The OC3 spar linearisation deck: CompServo 0, CompAero 0 (RotSpeed 12.1 rpm: rotor_as_mass), the
// spar's WAMIT data without excitation (ExctnMod 0) or radiation memory (RdtnMod 0), MAP++ lines.
TEST(OpenFastLinearDeck, Oc3SparImports) {
  const io::DeckImport d = io::import_deck(kSpar.string(), kSpar.parent_path().string(), allow());
  EXPECT_EQ(d.yaml.find("\nrotor:"), std::string::npos);
  bool spin = false;
  for (const std::string& a : d.approximations) spin = spin || a.find("RotSpeed = 12.1 rpm") != std::string::npos;
  EXPECT_TRUE(spin);
  EXPECT_NE(line_with(d.yaml, "  channels: [").find("FAIRTEN3"), std::string::npos);
  EXPECT_NO_THROW(io::load_case_text(d.yaml, kSpar.string() + " (imported)", {}));
}

// VSContrl 0 and PCMode 0 with a rotor (the WavesWN deck's ServoDyn edited: GenModel 1, SIG_SlPc 1 %,
// SIG_SySp 1173.7 rpm, SIG_RtTq 43094 N m, SIG_PORt 2): `rotor.generator` with the deck's numbers,
// no controller (the blades held at BlPitch).
TEST(OpenFastLinearDeck, GeneratorWithARotor) {
  const fs::path fst = copy_deck("5MW_OC4Semi_WSt_WavesWN", "gen1");
  const fs::path sd = fst.parent_path() / kSD;
  edit_line(sd, " PCMode ", "          0   PCMode       - x");
  edit_line(sd, " VSContrl ", "          0   VSContrl     - x");
  edit_line(sd, " GenModel ", "          1   GenModel     - x");
  edit_line(sd, " SIG_SlPc ", "        1.0   SIG_SlPc     - x");
  edit_line(sd, " SIG_SySp ", "     1173.7   SIG_SySp     - x");
  edit_line(sd, " SIG_RtTq ", "      43094   SIG_RtTq     - x");
  edit_line(sd, " SIG_PORt ", "          2   SIG_PORt     - x");
  io::DeckImportOptions o = allow({"quasi_steady_airfoils", "excitation_state_space", "first_order_waves"});
  const std::string y = io::import_deck(fst.string(), fst.parent_path().string(), o).yaml;
  const std::string l = line_with(y, "generator:");
  EXPECT_NE(l.find("{type: simple_induction, synchronous_speed_rpm: 1173.7, rated_slip_percent: 1, rated_torque: 43094, pullout_ratio: 2}"),
            std::string::npos) << l;
  EXPECT_NE(l.find(kSD + ":20 GenModel 1 (VSContrl 0); SIG_SlPc, SIG_SySp, SIG_RtTq, SIG_PORt lines 33-36"), std::string::npos) << l;
  EXPECT_EQ(y.find("controller:"), std::string::npos);
  EXPECT_NO_THROW(io::load_case_text(y, fst.string() + " (imported)", {}));
  // GenModel 2 with the deck's Thevenin values (ServoDyn.dat:38-45).
  edit_line(sd, " GenModel ", "          2   GenModel     - x");
  const std::string l2 = line_with(io::import_deck(fst.string(), fst.parent_path().string(), o).yaml, "generator:");
  EXPECT_NE(l2.find("{type: thevenin, line_frequency_hz: 9999.9, poles: 9998, stator_resistance: 9999.9"), std::string::npos) << l2;
  fs::remove_all(fst.parent_path().parent_path());
}

// With waves, ExctnDisp 1 and WaveDisp 1 change HydroDyn's loads: approximations fowtsim names
// (undisplaced_excitation, undisplaced_wave_kinematics), refused without their flags.
TEST(OpenFastLinearDeck, DisplacedPositionsWithWaves) {
  const fs::path fst = copy_deck("5MW_OC4Semi_Linear", "waves");
  edit_line(fst.parent_path() / "SeaState.dat", "   WaveMod ", "             2   WaveMod   - x");
  const std::string e = import_error(fst, allow());
  EXPECT_NE(e.find(kHD + ":7 ExctnDisp = 1: HydroDyn computes the wave excitation at the body's displaced (x, y) position"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow undisplaced_excitation"), std::string::npos) << e;
  EXPECT_NE(e.find(kHD + ":54 WaveDisp = 1"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow undisplaced_wave_kinematics"), std::string::npos) << e;
  const io::DeckImport d = io::import_deck(fst.string(), fst.parent_path().string(),
                                           allow({"undisplaced_excitation", "undisplaced_wave_kinematics"}));
  EXPECT_NE(d.yaml.find("# approximated: undisplaced_excitation: " + kHD + ":7 ExctnDisp = 1"), std::string::npos);
  fs::remove_all(fst.parent_path().parent_path());
}

// SeaState WaveDirMod 1 (SeaState.dat:26) on a JONSWAP sea: fowtsim's cos2s spreading with
// WaveDirSpread s (:27), WaveNDir bins (:28) over WaveDir +- WaveDirRange / 2 (:29), an
// approximation named directional_bins (SeaState's equal-energy directions, one per frequency).
TEST(OpenFastLinearDeck, Spreading) {
  const fs::path fst = copy_deck("5MW_OC4Semi_Linear", "spread");
  const fs::path ss = fst.parent_path() / "SeaState.dat";
  edit_line(ss, "   WaveMod ", "             2   WaveMod   - x");
  edit_line(ss, "   WaveDirMod ", "             1   WaveDirMod     - x");
  edit_line(ss, "   WaveDirSpread ", "             2   WaveDirSpread  - x");
  edit_line(ss, "   WaveNDir ", "             5   WaveNDir       - x");
  edit_line(ss, "   WaveDirRange ", "            90   WaveDirRange   - x");
  const io::DeckImportOptions o = allow({"undisplaced_excitation", "undisplaced_wave_kinematics", "directional_bins"});
  const std::string l = line_with(io::import_deck(fst.string(), fst.parent_path().string(), o).yaml, "type: jonswap");
  EXPECT_NE(l.find("spreading: {type: cos2s, s: 2, n_directions: 5, max_deg: 45}}"), std::string::npos) << l;
  const std::string e = import_error(fst, allow({"undisplaced_excitation", "undisplaced_wave_kinematics"}));
  EXPECT_NE(e.find("SeaState.dat:26 WaveDirMod = 1"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow directional_bins"), std::string::npos) << e;
  edit_line(ss, "   WaveNDir ", "             4   WaveNDir       - x");
  EXPECT_NE(import_error(fst, o).find("SeaState.dat:28: WaveNDir: expected an odd number from 1 to 721, got 4"), std::string::npos);
  fs::remove_all(fst.parent_path().parent_path());
}

// SeaState CurrMod 1 (SeaState.dat:48 of the OC4 Linear deck): the sub-surface current CurrSSV0
// (:49) alone is fowtsim's 1/7 power law, its heading CurrSSDir "DEFAULT" (:50) that of the waves
// (WaveDir 0, :25); the depth-independent CurrDIV (:54) alone is a uniform current at CurrDIDir (:55).
TEST(OpenFastLinearDeck, Current) {
  const fs::path fst = copy_deck("5MW_OC4Semi_Linear", "current");
  const fs::path ss = fst.parent_path() / "SeaState.dat";
  edit_line(ss, "   CurrMod ", "             1   CurrMod        - x");
  edit_line(ss, "   CurrSSV0 ", "           0.5   CurrSSV0       - x");
  std::string l = line_with(io::import_deck(fst.string(), fst.parent_path().string(), allow()).yaml, "current:");
  EXPECT_NE(l.find("current: {type: power_law, speed: 0.5, direction_deg: 0}  # SeaState.dat:48 CurrMod 1; CurrSSV0 :49, CurrSSDir :50"),
            std::string::npos) << l;
  edit_line(ss, "   CurrSSV0 ", "             0   CurrSSV0       - x");
  edit_line(ss, "   CurrDIV ", "           0.3   CurrDIV        - x");
  edit_line(ss, "   CurrDIDir ", "            30   CurrDIDir      - x");
  l = line_with(io::import_deck(fst.string(), fst.parent_path().string(), allow()).yaml, "current:");
  EXPECT_NE(l.find("current: {type: uniform, speed: 0.3, direction_deg: 30}"), std::string::npos) << l;
  edit_line(ss, "   CurrNSV0 ", "           0.2   CurrNSV0       - x");
  const std::string e = import_error(fst, allow());
  EXPECT_NE(e.find("SeaState.dat:52 CurrNSV0 = 0.2: the near-surface current"), std::string::npos) << e;
  fs::remove_all(fst.parent_path().parent_path());
}

struct BadKey {
  const char* name;
  const char* file;
  std::vector<std::pair<const char*, const char*>> edits;  // (find, the whole new line)
  std::vector<std::string> expect;
};
class OpenFastLinearBadDeck : public ::testing::TestWithParam<BadKey> {};
TEST_P(OpenFastLinearBadDeck, NamesFileLineKey) {
  const BadKey& b = GetParam();
  const fs::path fst = copy_deck("5MW_OC4Semi_Linear", b.name);
  for (const auto& [find, repl] : b.edits) edit_line(fst.parent_path() / b.file, find, repl);
  const std::string e = import_error(fst, allow());
  for (const std::string& x : b.expect) EXPECT_NE(e.find(x), std::string::npos) << "'" << x << "' not in:\n" << e;
  fs::remove_all(fst.parent_path().parent_path());
}
INSTANTIATE_TEST_SUITE_P(
    Decks, OpenFastLinearBadDeck,
    ::testing::Values(
        BadKey{"npol", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat", {{" TEC_NPol ", "       9997   TEC_NPol     - x"}},
               {kSD + ":39: TEC_NPol: expected an even number > 0, got 9997"}},
        BadKey{"vll_nan", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat", {{" TEC_VLL ", "        NaN   TEC_VLL      - x"}},
               {kSD + ":42: TEC_VLL: expected a finite number, got 'NaN'"}},
        BadKey{"port", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat",
               {{" GenModel ", "          1   GenModel     - x"}, {" SIG_PORt ", "        0.5   SIG_PORt     - x"}},
               {kSD + ":36: SIG_PORt: expected >= 1 (the pull-out over the rated torque), got 0.5"}},
        BadKey{"sysp", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat",
               {{" GenModel ", "          1   GenModel     - x"}, {" SIG_SySp ", "          0   SIG_SySp     - x"}},
               {kSD + ":34: SIG_SySp: expected > 0 (GenModel 1), got 0"}},
        BadKey{"genmodel", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat", {{" GenModel ", "          7   GenModel     - x"}},
               {kSD + ":20: GenModel: expected 1 (simple induction), 2 (Thevenin) or 3 (user-defined), got 7"}},
        BadKey{"usergen", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat", {{" GenModel ", "          3   GenModel     - x"}},
               {kSD + ":20 GenModel = 3: a user-defined generator"}},
        BadKey{"timgenon", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat", {{" TimGenOn ", "          2   TimGenOn     - x"}},
               {kSD + ":25 TimGenOn = 2: a generator put on line after the start"}},
        BadKey{"currmod", "SeaState.dat", {{"   CurrMod ", "             7   CurrMod        - x"}},
               {"SeaState.dat:48: CurrMod: expected 0 (none), 1 (standard) or 2 (user-defined), got 7"}},
        BadKey{"currspeed", "SeaState.dat", {{"   CurrMod ", "             1   CurrMod        - x"}, {"   CurrSSV0 ", "          -0.5   CurrSSV0       - x"}},
               {"SeaState.dat:49: CurrSSV0: expected >= 0 m/s"}},
        BadKey{"exctndisp", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", {{" ExctnDisp ", "             5   ExctnDisp      - x"}},
               {kHD + ":7: ExctnDisp: expected 0 (undisplaced), 1 (displaced) or 2 (filtered displaced position), got 5"}}),
    [](const ::testing::TestParamInfo<BadKey>& i) { return std::string(i.param.name); });
