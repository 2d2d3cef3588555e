// The OpenFAST-deck import (io/openfast_deck.hpp) on the r-test deck 5MW_OC4Semi_WSt_WavesWN
// (data/openfast_r_test/, copied byte for byte from OpenFAST/r-test dev @ cc0bb3b): the case's
// values against the deck's numbers (written here with their file:line), the hand-written case
// cases/oc4_5mw/openfast_rtest_white_noise_8mps.yaml where it uses the deck's values, the import
// time, and bad decks (each an InputError naming file, line and key).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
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

const fs::path kDeckDir = fs::path(FOWT_REFERENCE_DIR) / "openfast_r_test";
const fs::path kFst = kDeckDir / "5MW_OC4Semi_WSt_WavesWN" / "5MW_OC4Semi_WSt_WavesWN.fst";
const std::string kED = "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat";
const std::string kHD = "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat";

io::DeckImportOptions allow_all() {
  io::DeckImportOptions o;
  o.allow = {"rigid_blades", "rigid_drivetrain", "fixed_yaw", "quasi_steady_airfoils", "excitation_state_space", "first_order_waves"};
  return o;
}

std::string import_yaml() { return io::import_deck(kFst.string(), kFst.parent_path().string(), allow_all()).yaml; }

/// A copy of the deck (with 5MW_Baseline beside it) in a fresh folder; returns the .fst's path.
fs::path copy_deck(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("fowt_deck_" + tag + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  // The OC4 deck, the shared files and the elevation records (not the other decks and baselines).
  for (const char* sub : {"5MW_OC4Semi_WSt_WavesWN", "5MW_Baseline"}) fs::copy(kDeckDir / sub, d / sub, fs::copy_options::recursive);
  for (const auto& e : fs::directory_iterator(kDeckDir))
    if (e.path().extension() == ".Elev") fs::copy(e.path(), d / e.path().filename());
  for (auto& e : fs::recursive_directory_iterator(d)) fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  return d / "5MW_OC4Semi_WSt_WavesWN" / "5MW_OC4Semi_WSt_WavesWN.fst";
}

std::string import_error(const fs::path& fst, const io::DeckImportOptions& o) {
  try {
    io::import_deck(fst.string(), fst.parent_path().string(), o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(OpenFastDeck, ReaderFindsKeysWithTheirLines) {
  const io::DeckFile ed = io::DeckFile::read((kFst.parent_path() / kED).string(), "ElastoDyn file");
  // ElastoDyn.dat:80 "3852180   PtfmMass", :64 "87.6 TowerHt", :33 "9 RotSpeed"
  EXPECT_EQ(ed.get("PtfmMass").line, 80);
  EXPECT_DOUBLE_EQ(ed.number("PtfmMass"), 3852180.0);
  EXPECT_DOUBLE_EQ(ed.number("TowerHt"), 87.6);
  EXPECT_EQ(ed.get("RotSpeed").line, 33);  // not the OutList's "RotSpeed" line
  EXPECT_TRUE(ed.flag("FlapDOF1"));
  EXPECT_EQ(ed.text("TwrFile"), "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn_Tower.dat");
}

TEST(OpenFastDeck, ImportedValuesAreTheDecks) {
  const std::string y = import_yaml();
  // .fst:6 TMax 60, :7 DT 0.0125, :34 WtrDpth 200
  EXPECT_NE(line_with(y, "t_end: 60").find("5MW_OC4Semi_WSt_WavesWN.fst:6 TMax"), std::string::npos) << y;
  EXPECT_NE(line_with(y, "dt: 0.0125").find(".fst:7 DT"), std::string::npos);
  EXPECT_NE(line_with(y, "water_depth: 200").find(".fst:34 WtrDpth"), std::string::npos);
  // ElastoDyn.dat:80 PtfmMass 3852180 at PtfmCMzt -8.6588, inertias 2.56193E+09 / 4.24265E+09
  EXPECT_NE(line_with(y, "mass: 3852180, cog: [0, 0, -8.6588], inertia: [2561930000, 2561930000, 4242650000]").find(kED + ":80 PtfmMass"),
            std::string::npos);
  // ElastoDyn.dat:41 PtfmPitch 1.9, surge 5; :33 RotSpeed 9 rpm; :108 GBRatio 97
  EXPECT_NE(line_with(y, "pitch_deg: 1.9").find(kED + ":41 PtfmPitch"), std::string::npos);
  EXPECT_NE(line_with(y, "rotor_speed_rpm: 9").find(kED + ":33 RotSpeed"), std::string::npos);
  EXPECT_NE(line_with(y, "gearbox_ratio: 97").find(kED + ":108 GBRatio"), std::string::npos);
  // tower height TowerHt 87.6 - TowerBsHt 10 = 77.6 (the hand-written tower_oc4.yaml's 77.6)
  EXPECT_NE(line_with(y, "height: 77.6").find(kED + ":64 TowerHt"), std::string::npos);
  // ServoDyn.dat:21 GenEff 94.4 % -> 0.944 (hand-written case: generator_efficiency 0.944)
  EXPECT_NE(line_with(y, "generator_efficiency: 0.944  #").find("ServoDyn.dat:21 GenEff"), std::string::npos);
  // InflowWind:14 HWindSpeed 8 (hand-written: speed_mps 8)
  EXPECT_NE(line_with(y, "speed_mps: 8").find("InflowWind_Steady8mps.dat:14 HWindSpeed"), std::string::npos);
  // SeaState.dat:20 WaveHs 1.788414471, :18 WaveTMax 600; band 0.314159 / 2 pi .. 1.570796 / 2 pi Hz
  EXPECT_NE(line_with(y, "white_noise, hs: 1.788414471").find("band_hz: [0.0499999577668068, 0.249999947988977]"), std::string::npos);
  EXPECT_NE(line_with(y, "wave_repeat_period: 600").find("SeaState.dat:18 WaveTMax"), std::string::npos);
  // HydroDyn.dat:5 PotMod 1 -> potential flow, :20 PtfmVol0 13917
  EXPECT_NE(line_with(y, "model: potential_flow").find(kHD + ":5 PotMod"), std::string::npos);
  EXPECT_NE(line_with(y, "displaced_volume: 13917").find(kHD + ":20 PtfmVol0"), std::string::npos);
  // HydroDyn.dat:166 member 23 from joint 9 (:74, JointAxID 2) whose AxCd (:61) is 9.6 in
  // HydroDyn's 1/4 rho AxCd A |w| w: 4.8 in fowtsim's 1/2 convention (hand calculation:
  // 1/4 x 9.6 = 1/2 x 4.8), as the hand-written oc4_wamit_platform.yaml's axial_a cd 4.8.
  const std::string cap = line_with(y, "Base column cap 1");
  EXPECT_NE(cap.find("end_a: [14.43375, 25, -20]"), std::string::npos) << cap;
  EXPECT_NE(cap.find("axial_a: {cd: 4.8}"), std::string::npos) << cap;
  EXPECT_NE(cap.find(kHD + ":166 member 23"), std::string::npos) << cap;
  // Main column (member 1, MemberCd1 0.56 at :130): drag only under PropPot TRUE
  EXPECT_NE(line_with(y, "\"Main Column\"").find("diameter: 6.5, cd: 0.56, strip_length: 1}"), std::string::npos);
  // MoorDyn.dat:7 line type main: D 0.0766, 113.35 kg/m, EA 7.536E8, Cd 2, Ca 0.8, CdAx 0.4, CaAx 0.25
  EXPECT_NE(line_with(y, "name: main").find("diameter: 0.0766, mass_per_length: 113.35, ea: 753600000, cd: 2, ca: 0.8, cd_axial: 0.4, ca_axial: 0.25"),
            std::string::npos);
  // MoorDyn.dat:20 line 1: point 1 (418.8, 725.383, -200) to point 4 (20.434, 35.393, -14), 835.35 m, 20 segments
  EXPECT_NE(line_with(y, "name: line1").find("anchor: [418.8, 725.383, -200], fairlead: [20.434, 35.393, -14], segments: [{type: main, length: 835.35, n_elements: 20}]"),
            std::string::npos);
}

TEST(OpenFastDeck, BallastOfTheFilledMembers) {
  // HydroDyn.dat FILLED MEMBERS: members 2-4 (D 12, t 0.06) to -6.17 m from -14 m, and 5-7 (D 24,
  // t 0.06) to -14.89 m from -19.94 m, water 1025 kg/m^3. Hand calculation: 1025 pi 5.94^2 7.83 =
  // 889,628 kg and 1025 pi 11.94^2 5.05 = 2,318,322 kg; the three of each 9,623,850 kg, with the
  // steel 3,852,180 kg: 13,476,030 kg (Robertson et al. 2014 Table 3-1: 1.3473e7 kg, the
  // hand-written case's platform mass).
  const io::LoadedCase c = io::load_case_text(import_yaml(), (kFst.parent_path() / "x.yaml").string());
  double m = 0;
  for (const auto& r : c.system.masses) m += r.mass_kg;
  EXPECT_NEAR(m, 13476030.0, 1.0);
  EXPECT_NEAR(m, 1.3473e7, 0.001 * 1.3473e7);
}

TEST(OpenFastDeck, ApproximationsNeedTheirFlag) {
  const std::string e = import_error(kFst, {});
  for (const char* k : {"DrTrDOF", "--allow rigid_drivetrain", "YawDOF", "ExctnMod", "--allow excitation_state_space", "SumQTF"})
    EXPECT_NE(e.find(k), std::string::npos) << k << " in\n" << e;
  // The deck's UA_Mod 3 is no approximation since fowtsim has the Beddoes-Leishman model (it imports
  // as bem.dynamic_stall: beddoes_leishman; tests/io/beddoes_leishman_io_test.cpp), nor are its
  // blade DOFs since it has the elastic blades (below).
  EXPECT_EQ(e.find("UA_Mod"), std::string::npos) << e;
  EXPECT_EQ(e.find("FlapDOF1"), std::string::npos) << e;
}

TEST(OpenFastDeck, BladeDofsImportAsElasticBlades) {
  // ElastoDyn's FlapDOF1, FlapDOF2, EdgeDOF all True -> rotor.blades: {model: elastic, n_nodes:
  // BldNodes}, the blade file from tower.rna.elastodyn; `--allow rigid_blades` keeps them rigid.
  io::DeckImportOptions o = allow_all();
  o.allow.erase("rigid_blades");
  const std::string y = io::import_deck(kFst.string(), kFst.parent_path().string(), o).yaml;
  EXPECT_NE(line_with(y, "model: elastic").find(kED + ":8 FlapDOF1, FlapDOF2, EdgeDOF"), std::string::npos) << y;
  EXPECT_NE(line_with(y, "n_nodes: 17").find(kED + ":88 BldNodes"), std::string::npos) << y;
  const io::LoadedCase c = io::load_case_text(y, (kFst.parent_path() / "x.yaml").string());
  ASSERT_TRUE(c.system.rotor && c.system.rotor->elastic_blades);
  EXPECT_EQ(c.system.rotor->elastic_blades->modal.n_nodes, 17);
  EXPECT_DOUBLE_EQ(c.system.rotor->elastic_blades->modal.tip_radius_m, 63.0);  // TipRad
  EXPECT_DOUBLE_EQ(c.system.rotor->elastic_blades->modal.hub_radius_m, 1.5);   // HubRad
  const std::string rigid = io::import_deck(kFst.string(), kFst.parent_path().string(), allow_all()).yaml;
  EXPECT_EQ(rigid.find("model: elastic"), std::string::npos);
}

TEST(OpenFastDeck, HydroStripForcesStripTheory) {
  io::DeckImportOptions o = allow_all();
  o.hydro_strip = true;
  const std::string y = io::import_deck(kFst.string(), kFst.parent_path().string(), o).yaml;
  EXPECT_NE(line_with(y, "model: strip").find(kHD + ":5 PotMod"), std::string::npos);
  EXPECT_EQ(y.find("wamit:"), std::string::npos);
}

// HydroDyn DiffQTF 12 (NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat:26) with the WAMIT file
// marin_semi.12d beside the deck's PotFile: the full difference-frequency QTF, cut at SeaState's
// WvHiCOffD 1.256637 rad/s (SeaState.dat:38); SumQTF 12 (:27) has no fowtsim model: an approximation.
TEST(OpenFastDeck, DifferenceFrequencyQtfIsTheFullQtf) {
  const std::string y = import_yaml();
  const std::string l = line_with(y, "wave_drift:");
  EXPECT_NE(l.find("qtf: ../5MW_Baseline/HydroData/marin_semi.12d"), std::string::npos) << l;
  EXPECT_NE(l.find("method: full, max_difference: 1.256637}"), std::string::npos) << l;
  EXPECT_NE(l.find(kHD + ":26 DiffQTF"), std::string::npos) << l;
  EXPECT_NE(l.find("SeaState.dat:38 WvHiCOffD"), std::string::npos) << l;
  EXPECT_NE(y.find("# approximated: first_order_waves: " + kHD + ":27 SumQTF = 12: the sum-frequency wave loads are left out"),
            std::string::npos);
}

// NewmanApp 12 instead of DiffQTF: Newman's approximation on the same file's diagonal; the QTF file
// absent: the second-order loads left out, an approximation (refused without --allow first_order_waves).
TEST(OpenFastDeck, NewmanAndAbsentQtf) {
  {
    const fs::path fst = copy_deck("newman");
    edit_line(fst.parent_path() / kHD, "   DiffQTF        -", "   0   DiffQTF   - x");
    edit_line(fst.parent_path() / kHD, "   NewmanApp      -", "   12   NewmanApp   - x");
    const std::string l = line_with(io::import_deck(fst.string(), fst.parent_path().string(), allow_all()).yaml, "wave_drift:");
    EXPECT_NE(l.find("method: newman}"), std::string::npos) << l;
    EXPECT_NE(l.find(kHD + ":25 NewmanApp"), std::string::npos) << l;
    fs::remove_all(fst.parent_path().parent_path());
  }
  {
    const fs::path fst = copy_deck("noqtf");
    fs::remove(fst.parent_path().parent_path() / "5MW_Baseline" / "HydroData" / "marin_semi.12d");
    const std::string y = io::import_deck(fst.string(), fst.parent_path().string(), allow_all()).yaml;
    EXPECT_EQ(y.find("wave_drift:"), std::string::npos);
    EXPECT_NE(y.find(kHD + ":26 DiffQTF = 12: needs"), std::string::npos);
    io::DeckImportOptions o = allow_all();
    o.allow.erase("first_order_waves");
    const std::string e = import_error(fst, o);
    EXPECT_NE(e.find("DiffQTF = 12"), std::string::npos) << e;
    EXPECT_NE(e.find("--allow first_order_waves"), std::string::npos) << e;
    fs::remove_all(fst.parent_path().parent_path());
  }
}

// SeaState WaveMod 5 (SeaState_Wave1Elev.dat:16, derived from the r-test's SeaState.dat: WvKinFile
// "../OC4Semi_WSt_WavesWN_Wave1Elev" at :33, WvLowCOff 0 and WvHiCOff 1.570796 rad/s at :23-24): the
// record ROOT.Elev as an elevation_series sea with the cut-offs in Hz; a missing record is exit 2.
TEST(OpenFastDeck, ElevationRecordWaveMod5) {
  const fs::path fst = kDeckDir / "5MW_OC4Semi_WSt_WavesWN" / "5MW_OC4Semi_WSt_WavesWN_Wave1Elev.fst";
  const io::DeckImport d = io::import_deck(fst.string(), fst.parent_path().string(), allow_all());
  const std::string l = line_with(d.yaml, "type: elevation_series");
  EXPECT_NE(l.find("file: ../OC4Semi_WSt_WavesWN_Wave1Elev.Elev, direction_deg: 0, cutoff_hz: [0, 0.249999947988977]}"), std::string::npos) << l;  // 1.570796 / 2 pi
  EXPECT_NE(line_with(d.yaml, "  waves:").find("SeaState_Wave1Elev.dat:16 WaveMod 5; WvKinFile :33"), std::string::npos);
  EXPECT_EQ(d.yaml.find("wave_repeat_period"), std::string::npos);  // the record's own length is its period
  EXPECT_NE(std::find_if(d.files.begin(), d.files.end(), [](const std::string& f) { return f.find("Wave1Elev.Elev") != std::string::npos; }),
            d.files.end());

  const fs::path copy = copy_deck("wavemod5");
  const fs::path fst2 = copy.parent_path() / "5MW_OC4Semi_WSt_WavesWN_Wave1Elev.fst";
  fs::remove(copy.parent_path().parent_path() / "OC4Semi_WSt_WavesWN_Wave1Elev.Elev");
  const std::string e = import_error(fst2, allow_all());
  EXPECT_NE(e.find("SeaState_Wave1Elev.dat:33: WvKinFile: WaveMod 5 reads"), std::string::npos) << e;
  EXPECT_NE(e.find("OC4Semi_WSt_WavesWN_Wave1Elev.Elev, which does not exist"), std::string::npos) << e;
  fs::remove_all(copy.parent_path().parent_path());
}

struct BadDeck {
  const char* name;
  const char* file;   // in the case folder, or ../5MW_Baseline/...
  const char* find;   // the line to replace
  const char* repl;
  std::vector<std::string> expect;  // substrings of the message
};

class OpenFastBadDeck : public ::testing::TestWithParam<BadDeck> {};

TEST_P(OpenFastBadDeck, NamesFileLineKey) {
  const BadDeck& b = GetParam();
  const fs::path fst = copy_deck(b.name);
  const fs::path f = fst.parent_path() / b.file;
  if (std::string(b.repl) == "<delete>") fs::remove(f);
  else edit_line(f, b.find, b.repl);
  const std::string e = import_error(fst, allow_all());
  for (const std::string& s : b.expect) EXPECT_NE(e.find(s), std::string::npos) << "'" << s << "' not in:\n" << e;
  fs::remove_all(fst.parent_path().parent_path());
}

INSTANTIATE_TEST_SUITE_P(
    Decks, OpenFastBadDeck,
    ::testing::Values(
        BadDeck{"missing_ed", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat", "", "<delete>", {".fst:37: EDFile", "does not exist"}},
        BadDeck{"missing_key", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat", " PtfmMass ", "", {"ElastoDyn.dat: PtfmMass: not found"}},
        BadDeck{"nan", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat", " PtfmMass ", "   NaN   PtfmMass    - Platform mass (kg)", {"ElastoDyn.dat:80: PtfmMass: expected a finite number, got 'NaN'"}},
        BadDeck{"beamdyn", "5MW_OC4Semi_WSt_WavesWN.fst", " CompElast ", "   2   CompElast       - x", {".fst:16 CompElast = 2", "BeamDyn"}},
        BadDeck{"subdyn", "5MW_OC4Semi_WSt_WavesWN.fst", " CompSub ", "   1   CompSub         - x", {".fst:22 CompSub = 1", "SubDyn"}},
        BadDeck{"feamooring", "5MW_OC4Semi_WSt_WavesWN.fst", " CompMooring ", "   2   CompMooring     - x", {".fst:23 CompMooring = 2", "MAP++ (1) or MoorDyn (3)"}},
        BadDeck{"olaf", "NRELOffshrBsline5MW_OC3Hywind_AeroDyn.dat", " Wake_Mod ", "3   Wake_Mod   - x", {"AeroDyn.dat:6 Wake_Mod = 3", "OLAF"}},
        BadDeck{"wavemod", "SeaState.dat", "WaveMod        - Incident", "   9   WaveMod   - x", {"SeaState.dat:16: WaveMod: expected 0 to 7, got 9"}},
        BadDeck{"wavemod4", "SeaState.dat", "WaveMod        - Incident", "   4   WaveMod   - x", {"SeaState.dat:16 WaveMod = 4", "are supported"}},
        BadDeck{"wavemod6", "SeaState.dat", "WaveMod        - Incident", "   6   WaveMod   - x", {"SeaState.dat:16 WaveMod = 6"}},
        BadDeck{"wavemod5_no_root", "SeaState.dat", "WaveMod        - Incident", "   5   WaveMod   - x", {"SeaState.dat:33: WvKinFile", "ROOT.Elev"}},
        BadDeck{"spreading", "SeaState.dat", " WaveDirMod ", "   1   WaveDirMod   - x", {"SeaState.dat:26 WaveDirMod = 1", "spreading"}},
        BadDeck{"current", "SeaState.dat", " CurrMod ", "   2   CurrMod   - x", {"SeaState.dat:48 CurrMod = 2", "user-defined current"}},
        BadDeck{"cutoffs", "SeaState.dat", " WvHiCOff ", "   0.1   WvHiCOff   - x", {"SeaState.dat:24: WvHiCOff: expected above WvLowCOff"}},
        BadDeck{"wavehs_nan", "SeaState.dat", " WaveHs ", "   NaN   WaveHs   - x", {"SeaState.dat:20: WaveHs: expected a finite number, got 'NaN'"}},
        BadDeck{"towerfile", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn_Tower.dat", "", "<delete>", {"ElastoDyn.dat:116", "TwrFile", "does not exist"}},
        BadDeck{"diffqtf", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", "   DiffQTF        -", "   9   DiffQTF   - x", {"HydroDyn.dat:26: DiffQTF: expected 0 or 10, 11 or 12, got 9"}},
        BadDeck{"newmanapp", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", "   NewmanApp      -", "   13   NewmanApp   - x", {"HydroDyn.dat:25: NewmanApp: expected 0 or 7 to 12, got 13"}},
        BadDeck{"potmod", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", " PotMod ", "   2   PotMod   - x", {"HydroDyn.dat:5 PotMod = 2", "FIT"}},
        BadDeck{"exctnmod", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", " ExctnMod ", "   3   ExctnMod   - x", {"HydroDyn.dat:6: ExctnMod: expected 0, 1 or 2, got 3"}},
        BadDeck{"joint", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", "   23         9         42", "   23        99         42           3            3         1.0000      3          1       TRUE",
                {"HydroDyn.dat:166: MJointID: member 23 names joint 99"}},
        BadDeck{"propset", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", "   23         9         42", "   23         9         42           7            3         1.0000      3          1       TRUE",
                {"HydroDyn.dat:166: MPropSetID: member 23 names property set 7"}},
        BadDeck{"wamit", "../5MW_Baseline/HydroData/marin_semi.hst", "", "<delete>", {"HydroDyn.dat:14: PotFile", "marin_semi.hst, which does not exist", "--hydro strip"}},
        BadDeck{"fewjoints", "NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", " NJoints ", "            50   NJoints        - x", {"HydroDyn.dat", "NJoints: expected 50 table rows"}},
        BadDeck{"stc", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat", " NumTStC ", "          1   NumTStC      - x", {"ServoDyn.dat", "NumTStC = 1", "StC"}},
        BadDeck{"linetype", "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat", "1         main", "1         chain       1         4        835.35      20          -",
                {"MoorDyn.dat:20: LineType: no line type 'chain'"}},
        BadDeck{"point", "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat", "1         main", "1         main       9         4        835.35      20          -",
                {"MoorDyn.dat:20: AttachA: no point '9'"}},
        BadDeck{"flag", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat", " GenDOF ", "Maybe         GenDOF      - x", {"ElastoDyn.dat:13: GenDOF: expected True or False, got 'Maybe'"}},
        BadDeck{"airfoil", "../5MW_Baseline/Airfoils/DU21_A17.dat", "", "<delete>", {"AeroDyn.dat:", "AFNames: the airfoil file '../5MW_Baseline/Airfoils/DU21_A17.dat' does not exist"}},
        BadDeck{"tower", "NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat", " TowerHt ", "       5   TowerHt     - x", {"ElastoDyn.dat:64: TowerHt: expected above TowerBsHt"}},
        BadDeck{"windtype", "../5MW_Baseline/NRELOffshrBsline5MW_InflowWind_Steady8mps.dat", " WindType ", "          2   WindType       - x", {"InflowWind_Steady8mps.dat:5 WindType = 2"}}),
    [](const ::testing::TestParamInfo<BadDeck>& i) { return std::string(i.param.name); });

// The same OC4 model in OpenFAST v5.0.0's layout (data/oc4semi_deck: HydroDyn's NPropSetsCyl,
// SIMPLE CYLINDRICAL-MEMBER, NCoefMembersCyl, MSecGeom; ElastoDyn's PitchDOF, ...) imports to the
// case the v4 r-test deck gives: every value equal, the comments (file:line) and paths aside.
TEST(OpenFastDeck, VersionFiveLayoutGivesTheSameCase) {
  const fs::path v5 = fs::path(FOWT_REFERENCE_DIR) / "oc4semi_deck" / "5MW_OC4Semi_WSt_WavesWN" / "5MW_OC4Semi_WSt_WavesWN.fst";
  auto values = [](const std::string& yaml) {
    std::istringstream is(yaml);
    std::string out;
    for (std::string l; std::getline(is, l);) {
      if (l.rfind("#", 0) == 0 || l.rfind("title:", 0) == 0) continue;
      const std::size_t c = l.find("  # ");
      if (c != std::string::npos) l.resize(c);
      // a data file's path: its name only (the two decks lie in different folders)
      for (const char* k : {"wamit: ", "table: ", "blade_file: ", "blade: ", "    - ", "qtf: "}) {
        const std::size_t p = l.find(k);
        if (p == std::string::npos) continue;
        const std::size_t s = l.rfind('/');
        if (s != std::string::npos && s > p) l = l.substr(0, p + std::string(k).size()) + l.substr(s + 1);
      }
      out += l + "\n";
    }
    return out;
  };
  io::DeckImportOptions o = allow_all();
  o.hydro_strip = true;
  const std::string a = values(io::import_deck(kFst.string(), kFst.parent_path().string(), o).yaml);
  const std::string b = values(io::import_deck(v5.string(), v5.parent_path().string(), o).yaml);
  EXPECT_EQ(a, b);
  EXPECT_NE(b.find("Base column cap 3"), std::string::npos);  // the members were read
}

// MAP++ (data/oc4semi_deck/.../NRELOffshrBsline5MW_OC4DeepCwindSemi_MAP.dat, the deck's
// 5MW_OC4Semi_WSt_WavesWN_MAP.fst): the line dictionary (:4 Diam 0.0766, MassDenInAir 113.35, EA
// 7.536E8, CB 1.0), line 1 from node 1 (fix, 418.8, 725.383, depth) to node 2 (Vessel, 20.434,
// 35.393, -14), length 835.35 (:13), and `repeat 240 120` (:17): three lines, the copies turned
// about z, whose anchors are cases/oc4/oc4_mooring.yaml's (418.8, -725.383) and (-837.6, 0) to the
// rounding of the source's coordinates (2e-4 m).
namespace {
const fs::path kMapDeck = fs::path(FOWT_REFERENCE_DIR) / "oc4semi_deck" / "5MW_OC4Semi_WSt_WavesWN" / "5MW_OC4Semi_WSt_WavesWN_MAP.fst";
const std::string kMap = "NRELOffshrBsline5MW_OC4DeepCwindSemi_MAP.dat";

fs::path copy_map_deck(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("fowt_mapdeck_" + tag + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  fs::copy(kMapDeck.parent_path().parent_path(), d, fs::copy_options::recursive);
  for (auto& e : fs::recursive_directory_iterator(d)) fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  return d / "5MW_OC4Semi_WSt_WavesWN" / kMapDeck.filename();
}
}  // namespace

TEST(OpenFastDeck, MapLinesAndRepeat) {
  const std::string y = io::import_deck(kMapDeck.string(), kMapDeck.parent_path().string(), allow_all()).yaml;
  EXPECT_NE(line_with(y, "model: quasi_static").find(kMap), std::string::npos);
  EXPECT_NE(line_with(y, "name: Material, diameter: 0.0766, mass_per_length: 113.35, ea: 753600000}").find(kMap + ":4 line type Material"), std::string::npos);
  EXPECT_NE(line_with(y, "seabed_friction: 1").find(kMap + ":4 CB"), std::string::npos);
  const YAML::Node m = YAML::Load(y)["mooring"]["lines"];
  ASSERT_EQ(m.size(), 3u);
  // line1, repeat 240, repeat 120, each turned clockwise (MAP's own numbering, as the r-test baseline
  // 5MW_OC4Semi_Linear.outb shows: its T[2] is the line anchored at 180 deg; tests/apps/rtest_linear_baseline_test.cpp)
  const double expect[3][2] = {{418.8, 725.383}, {-837.6, 0.0}, {418.8, -725.383}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(m[i]["anchor"][0].as<double>(), expect[i][0], 2e-4) << i;
    EXPECT_NEAR(m[i]["anchor"][1].as<double>(), expect[i][1], 2e-4) << i;
    EXPECT_DOUBLE_EQ(m[i]["anchor"][2].as<double>(), -200.0);  // "depth": the .fst's WtrDpth
    EXPECT_DOUBLE_EQ(m[i]["fairlead"][2].as<double>(), -14.0);
    EXPECT_DOUBLE_EQ(m[i]["length"].as<double>(), 835.35);
  }
  EXPECT_NE(line_with(y, "name: line3").find("turned 120 deg clockwise by repeat :17"), std::string::npos);
}

struct BadMap {
  const char* name;
  const char* find;
  const char* repl;
  std::vector<std::string> expect;
};
class OpenFastBadMap : public ::testing::TestWithParam<BadMap> {};
TEST_P(OpenFastBadMap, NamesFileLineKey) {
  const BadMap& b = GetParam();
  const fs::path fst = copy_map_deck(b.name);
  edit_line(fst.parent_path() / kMap, b.find, b.repl);
  const std::string e = import_error(fst, allow_all());
  for (const std::string& x : b.expect) EXPECT_NE(e.find(x), std::string::npos) << "'" << x << "' not in:\n" << e;
  fs::remove_all(fst.parent_path().parent_path());
}
INSTANTIATE_TEST_SUITE_P(
    Decks, OpenFastBadMap,
    ::testing::Values(BadMap{"option", "repeat 240 120", "solve_faster 1", {kMap + ":17: SOLVER OPTIONS: unknown MAP++ option 'solve_faster'"}},
                      BadMap{"node", "1       Material", "1       Material   835.35        7         2        tension_fair", {kMap + ":13: NodeAnch: no node '7'"}},
                      BadMap{"linetype", "1       Material", "1       Chain   835.35        1         2        tension_fair", {kMap + ":13: LineType: no line type 'Chain'"}},
                      BadMap{"connect", "2    Vessel", "2    connect   20.434   35.393    -14.0   0     0     #     #     #", {kMap + ":13 line = 1", "connect"}},
                      BadMap{"clump", "2    Vessel", "2    Vessel   20.434   35.393    -14.0   5000     0     #     #     #", {kMap + ":9 M/B = 5000", "clump"}},
                      BadMap{"ea", "Material     0.0766", "Material     0.0766    113.35      -7.536E8      1.0    0        0    0    0", {kMap + ":4: EA: expected > 0 N"}},
                      BadMap{"nodetype", "1    fix", "1    fixed     418.8    725.383    depth   0     0     #     #     #", {kMap + ":8: Type: expected fix, vessel or connect, got 'fixed'"}},
                      BadMap{"lm", "repeat 240 120", "lm_model", {kMap + ":17 lm_model", "lumped-mass"}}),
    [](const ::testing::TestParamInfo<BadMap>& i) { return std::string(i.param.name); });

// The OC3 spar deck as the r-test has it (data/openfast_r_test/5MW_OC3Spar_DLL_WTurb_WavesIrr):
// WindType 3 names Wind/90m_12mps_twr.bts, absent, with its TurbSim input beside it: the field is
// generated from 90m_12mps_twr.inp (URef 12 m/s at RefHt 90 m, IECturbc B, NTM: sigma_1 =
// 0.14 (0.75 x 12 + 5.6) = 2.044 m/s, TurbSim's summary's 17.033 %; RandSeed1 13428), an
// approximation named generated_wind; WaveNDAmp TRUE (SeaState.dat:32) is spectral_amplitudes; the
// tapered member 2 (HydroDyn.dat:92, PropD 9.4 -> 6.5 m over 8 m) is 16 pieces of MDivSize 0.5 m,
// the first at 9.4 - 2.9/32 = 9.309375 m; WvHiCOff 500 rad/s is cut at pi / WaveDT (0.25 s): 2 Hz.
TEST(OpenFastDeck, Oc3SparDeck) {
  const fs::path fst = kDeckDir / "5MW_OC3Spar_DLL_WTurb_WavesIrr" / "5MW_OC3Spar_DLL_WTurb_WavesIrr.fst";
  const std::string e = import_error(fst, allow_all());
  EXPECT_NE(e.find("--allow generated_wind"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow spectral_amplitudes"), std::string::npos) << e;
  io::DeckImportOptions o = allow_all();
  o.allow.insert("generated_wind");
  o.allow.insert("spectral_amplitudes");
  const io::DeckImport d = io::import_deck(fst.string(), fst.parent_path().string(), o);
  const YAML::Node y = YAML::Load(d.yaml);
  EXPECT_EQ(y["wind"]["type"].as<std::string>(), "turbulent");
  EXPECT_DOUBLE_EQ(y["wind"]["speed_mps"].as<double>(), 12.0);
  EXPECT_NEAR(y["wind"]["ti"].as<double>(), 0.170333, 1e-6);
  EXPECT_EQ(y["wind"]["seed"].as<long>(), 13428);
  EXPECT_EQ(y["wind"]["grid"]["ny"].as<int>(), 31);
  const YAML::Node m = y["platform"]["hull"]["members"];
  ASSERT_EQ(m.size(), 18u);  // 1 + 16 pieces + 1
  EXPECT_DOUBLE_EQ(m[1]["diameter"].as<double>(), 9.309375);
  EXPECT_DOUBLE_EQ(m[16]["diameter"].as<double>(), 6.590625);
  EXPECT_DOUBLE_EQ(m[16]["end_b"][2].as<double>(), -4.0);
  EXPECT_NE(d.yaml.find("cutoff_hz: [0, 2]"), std::string::npos);
  EXPECT_EQ(y["mooring"]["model"].as<std::string>(), "quasi_static");
  EXPECT_EQ(y["mooring"]["lines"].size(), 3u);
}

// A deck without aerodynamics (CompAero 0 and CompServo 0 in the .fst, as OpenFAST's OC3 spar
// linearisation deck): no rotor in the case, and ElastoDyn's rotor channels (RotSpeed, GenSpeed,
// RotThrust, RotTorq, ...) are left out of the outputs instead of failing the case as unknown.
TEST(OpenFastDeck, NoAerodynamicsNoRotorChannels) {
  const fs::path fst = copy_deck("noaero");
  edit_line(fst, " CompAero ", "          0   CompAero        - x");
  edit_line(fst, " CompServo ", "          0   CompServo       - x");
  // The deck's rotor turns (ElastoDyn RotSpeed 9 rpm): without aerodynamics fowtsim has no rotor to
  // spin, an approximation named rotor_as_mass (tests/io/openfast_linear_deck_test.cpp).
  EXPECT_NE(import_error(fst, allow_all()).find("--allow rotor_as_mass"), std::string::npos);
  io::DeckImportOptions o = allow_all();
  o.allow.insert("rotor_as_mass");
  const std::string y = io::import_deck(fst.string(), fst.parent_path().string(), o).yaml;
  EXPECT_EQ(y.find("\nrotor:"), std::string::npos);
  const std::string ch = line_with(y, "  channels: [");
  for (const char* n : {"RotSpeed", "GenSpeed", "GenPwr", "RotTorq"}) EXPECT_EQ(ch.find(std::string(" ") + n + ","), std::string::npos) << n;
  EXPECT_NE(ch.find("PtfmPitch"), std::string::npos);
  EXPECT_NO_THROW(io::load_case_text(y, fst.string() + " (imported)", {}));  // a valid case
  fs::remove_all(fst.parent_path().parent_path());
}
