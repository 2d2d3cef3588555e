#include "fuzz/targets.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "core/error.hpp"
#include "io/checkpoint_file.hpp"
#include "io/aerodyn_airfoil.hpp"
#include "io/aerodyn_blade.hpp"
#include "io/case_file.hpp"
#include "io/elastodyn_blade.hpp"
#include "io/elastodyn_tower.hpp"
#include "io/hydrodyn_state_space.hpp"
#include "io/openfast_binary.hpp"
#include "io/openfast_deck.hpp"
#include "io/output_table.hpp"
#include "io/turbsim_bts.hpp"
#include "io/turbsim_input.hpp"
#include "io/wamit_first_order.hpp"
#include "io/wamit_qtf.hpp"
#include "io/wave_elevation_file.hpp"

#ifndef FOWT_SOURCE_DIR
#error "FOWT_SOURCE_DIR (the repository) is defined by fuzz/CMakeLists.txt"
#endif

namespace fowt::fuzz {
namespace {

namespace fs = std::filesystem;

/// This process's scratch folder (removed at exit; one per process, so parallel runs do not meet).
const fs::path& scratch() {
  struct Dir {
    fs::path path = fs::temp_directory_path() / ("fowtsim_fuzz_" + std::to_string(::getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir d;
  return d.path;
}

void write_file(const fs::path& p, const std::string& bytes) {
  std::error_code ec;
  fs::remove(p, ec);  // a symbolic link of the deck mirror is replaced, not written through
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f.flush()) throw std::runtime_error("fuzz: cannot write " + p.string());
}

/// `bytes` as the file `name` in the scratch folder; its path.
std::string as_file(const std::string& bytes, const std::string& name) {
  const fs::path p = scratch() / name;
  write_file(p, bytes);
  return p.string();
}

const std::string kSource = FOWT_SOURCE_DIR;

// ---- the readers of data files, as the case loader calls them ----

void airfoil(const std::string& b) { (void)io::read_aerodyn_airfoil(as_file(b, "airfoil.dat")).polar(); }
void aerodyn_blade(const std::string& b) { (void)io::read_aerodyn_blade(as_file(b, "ad_blade.dat"), 8); }
void elastodyn_tower(const std::string& b) {
  const io::ElastoDynTower t = io::read_elastodyn_tower(as_file(b, "ed_tower.dat"));
  (void)t.adjusted_mass_per_length_kgm();
  (void)t.adjusted_fa_stiffness_Nm2();
  (void)t.adjusted_ss_stiffness_Nm2();
}
void elastodyn_blade(const std::string& b) { (void)io::read_elastodyn_blade(as_file(b, "ed_blade.dat")); }
void turbsim_bts(const std::string& b) { (void)io::read_turbsim_bts(as_file(b, "wind.bts")); }
void turbsim_input(const std::string& b) { (void)io::read_turbsim_input(as_file(b, "turbsim.inp")); }
// WAMIT files with OC4's ULEN 1 m and sea water (the case loader passes the case's).
void wamit_1(const std::string& b) { (void)io::read_wamit_radiation(as_file(b, "hull.1"), 1.0, 1025.0, 9.80665); }
void wamit_3(const std::string& b) { (void)io::read_wamit_excitation(as_file(b, "hull.3"), 1.0, 1025.0, 9.80665); }
void wamit_hst(const std::string& b) { (void)io::read_wamit_hydrostatics(as_file(b, "hull.hst"), 1.0, 1025.0, 9.80665); }
void wamit_12d(const std::string& b) {
  const std::string p = as_file(b, "hull.12d");
  // newman (the mean drift) and full (the whole QTF) read the same file
  try {
    (void)io::read_wamit_mean_drift(p, 1.0, 1025.0, 9.80665);
  } catch (const InputError&) {
  }
  (void)io::read_wamit_qtf(p, 1.0, 1025.0, 9.80665);
}
void state_space(const std::string& b) { (void)io::read_state_space_radiation(as_file(b, "hull.ss")); }
void state_space_excitation(const std::string& b) {
  (void)io::read_state_space_excitation(as_file(b, "hull.ssexctn"));
}
void out_text(const std::string& b) { (void)io::read_output_table(as_file(b, "run.out")); }
// A checkpoint as a user hands it to --restart; then the same bytes as the states of a file whose
// header and checksum are right (so that the fields' reader is fuzzed too, not only the checksum).
void checkpoint(const std::string& b) {
  try {
    (void)io::read_checkpoint(as_file(b, "run.chk"));
  } catch (const InputError&) {
  }
  const std::uint32_t format = io::kCheckpointFormat, order = 0x01020304u;
  const std::uint64_t size = b.size(), sum = io::fnv1a_continue(io::kFnv1aOffset, b.data(), b.size());
  std::string f = "FOWTCHK\n";
  f.append(reinterpret_cast<const char*>(&format), sizeof format);
  f.append(reinterpret_cast<const char*>(&order), sizeof order);
  f.append(reinterpret_cast<const char*>(&size), sizeof size);
  f.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  f += b;
  (void)io::read_checkpoint(as_file(f, "wrapped.chk"));
}
void outb(const std::string& b) {
  (void)io::parse_openfast_binary("run.outb", std::vector<unsigned char>(b.begin(), b.end()));
}
void wave_elevation(const std::string& b) {
  const std::string p = as_file(b, "sea.Elev");
  try {
    (void)io::read_elevation_columns(p, 1, 2);
  } catch (const InputError&) {
  }
  (void)io::read_elevation_channel(p, "Wave1Elev");
}

// ---- the case file, through `fowtsim check` ----

/// The folder (under the repository) a case input stands in: "#@cases/oc3_spar" as its first line
/// (the seeds carry their own, so that their relative section and data paths resolve), else cases/oc4.
std::string case_folder(const std::string& b) {
  std::string dir = "cases/oc4";
  if (b.rfind("#@", 0) == 0) {
    const std::string d = b.substr(2, b.find('\n') == std::string::npos ? std::string::npos : b.find('\n') - 2);
    const bool plain = !d.empty() && d.find("..") == std::string::npos &&
                       std::all_of(d.begin(), d.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/'; });
    std::error_code ec;
    if (plain && fs::is_directory(kSource + "/" + d, ec)) dir = d;
  }
  return kSource + "/" + dir;
}

/// What `fowtsim check` reads: the case, its section and data files, validated (the models' own
/// checks included, io/case_sections.hpp validate_models). The simulation's set-up after it is left
/// out: under the sanitizers it takes seconds a case (a few executions a minute), and its cost is a
/// question of resources (issue #25 item 6), not of reading.
void case_file(const std::string& b) { (void)io::load_case_text(b, case_folder(b) + "/fuzz_input.yaml"); }

// ---- an OpenFAST deck: the .fst, or one of its module files, in a copy of the r-test deck ----

const char* const kDeck = "5MW_OC4Semi_WSt_WavesWN";
const char* const kMapDeck = "5MW_OC4Semi_Linear";  // the r-test deck with MAP++ lines

/// An r-test deck mirrored into the scratch folder: its folder and 5MW_Baseline (which it names
/// with ../) as folders of symbolic links to the files, so that one file can be replaced by an
/// input; the path of its .fst.
fs::path make_mirror(const char* deck) {
  const fs::path src = fs::path(kSource) / "data/openfast_r_test";
  const fs::path root = scratch() / (std::string("deck_") + deck);
  for (const char* dir : {deck, "5MW_Baseline"}) {
    fs::create_directories(root / dir);
    for (const auto& e : fs::directory_iterator(src / dir)) {
      if (e.is_directory()) fs::create_directory_symlink(e.path(), root / dir / e.path().filename());
      else fs::create_symlink(e.path(), root / dir / e.path().filename());
    }
  }
  return root / deck / (std::string(deck) + ".fst");
}

fs::path deck_mirror(const char* deck) {
  static const fs::path fst = make_mirror(kDeck), map_fst = make_mirror(kMapDeck);
  return std::string(deck) == kDeck ? fst : map_fst;
}

/// Imports the deck with `file` (relative to the deck's folder) replaced by `b` (the approximations
/// allowed: the refusals are not what is fuzzed); the link is put back after.
void deck_with(const std::string& file, const std::string& b, const char* deck = kDeck) {
  const fs::path fst = deck_mirror(deck);
  const fs::path target = (fst.parent_path() / file).lexically_normal();
  const fs::path original = (fs::path(kSource) / "data/openfast_r_test" / deck / file).lexically_normal();
  struct Restore {
    fs::path link, to;
    ~Restore() {
      std::error_code ec;
      fs::remove(link, ec);
      fs::create_symlink(to, link, ec);
    }
  } restore{target, original};
  write_file(target, b);
  io::DeckImportOptions opt;
  opt.allow = {"rigid_blades", "rigid_drivetrain", "fixed_yaw", "quasi_steady_airfoils", "excitation_state_space", "rotor_as_mass"};
  // The .fst: the whole path of `fowtsim check DECK.fst`, the import and the case it gives. A module
  // file: its import (the case the import writes is the case target's input; reading it too would
  // make an execution take half a second).
  if (file.size() > 4 && file.substr(file.size() - 4) == ".fst") (void)io::load_any_case(fst.string(), {}, opt);
  else (void)io::import_deck(fst.string(), fst.parent_path().parent_path().string(), opt);
}

void deck_fst(const std::string& b) { deck_with(std::string(kDeck) + ".fst", b); }
void deck_elastodyn(const std::string& b) { deck_with("NRELOffshrBsline5MW_OC4DeepCwindSemi_ElastoDyn.dat", b); }
void deck_aerodyn(const std::string& b) { deck_with("NRELOffshrBsline5MW_OC3Hywind_AeroDyn.dat", b); }
void deck_servodyn(const std::string& b) { deck_with("NRELOffshrBsline5MW_OC4DeepCwindSemi_ServoDyn.dat", b); }
void deck_hydrodyn(const std::string& b) { deck_with("NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat", b); }
void deck_moordyn(const std::string& b) { deck_with("NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat", b); }
void deck_seastate(const std::string& b) { deck_with("SeaState.dat", b); }
void deck_map(const std::string& b) { deck_with("NRELOffshrBsline5MW_OC4DeepCwindSemi_MAP.dat", b, kMapDeck); }
void deck_inflowwind(const std::string& b) {
  deck_with("../5MW_Baseline/NRELOffshrBsline5MW_InflowWind_Steady8mps.dat", b);
}

}  // namespace

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {
      {"case", "YAML case file (load_case_text: read and validated, as fowtsim check)", case_file},
      {"airfoil", "AeroDyn airfoil file (read_aerodyn_airfoil, polar)", airfoil},
      {"aerodyn_blade", "AeroDyn blade file (read_aerodyn_blade)", aerodyn_blade},
      {"elastodyn_tower", "ElastoDyn tower file (read_elastodyn_tower)", elastodyn_tower},
      {"elastodyn_blade", "ElastoDyn blade file (read_elastodyn_blade)", elastodyn_blade},
      {"turbsim_bts", "TurbSim full-field .bts (read_turbsim_bts)", turbsim_bts},
      {"turbsim_input", "TurbSim input .inp (read_turbsim_input, fowtsim turbulence)", turbsim_input},
      {"wamit_1", "WAMIT .1 added mass and damping (read_wamit_radiation)", wamit_1},
      {"wamit_3", "WAMIT .3 excitation (read_wamit_excitation)", wamit_3},
      {"wamit_hst", "WAMIT .hst hydrostatics (read_wamit_hydrostatics)", wamit_hst},
      {"wamit_12d", "WAMIT .12d difference-frequency QTF (read_wamit_mean_drift, read_wamit_qtf)", wamit_12d},
      {"state_space", "HydroDyn radiation state space .ss (read_state_space_radiation)", state_space},
      {"state_space_excitation", "HydroDyn excitation state space .ssexctn (read_state_space_excitation)",
       state_space_excitation},
      {"out", "OpenFAST text .out (read_output_table)", out_text},
      {"outb", "OpenFAST binary .outb (parse_openfast_binary)", outb},
      {"checkpoint", "checkpoint FILE.chk of run --restart (read_checkpoint)", checkpoint},
      {"wave_elevation", "wave elevation record (read_elevation_columns, read_elevation_channel)", wave_elevation},
      {"deck_fst", "OpenFAST deck: the .fst (load_any_case)", deck_fst},
      {"deck_elastodyn", "OpenFAST deck: its ElastoDyn file", deck_elastodyn},
      {"deck_aerodyn", "OpenFAST deck: its AeroDyn file", deck_aerodyn},
      {"deck_servodyn", "OpenFAST deck: its ServoDyn file", deck_servodyn},
      {"deck_hydrodyn", "OpenFAST deck: its HydroDyn file", deck_hydrodyn},
      {"deck_moordyn", "OpenFAST deck: its MoorDyn file", deck_moordyn},
      {"deck_seastate", "OpenFAST deck: its SeaState file", deck_seastate},
      {"deck_map", "OpenFAST deck: its MAP++ file (the r-test deck 5MW_OC4Semi_Linear)", deck_map},
      {"deck_inflowwind", "OpenFAST deck: its InflowWind file", deck_inflowwind},
  };
  return t;
}

const Target& target(const std::string& name) {
  for (const Target& t : targets())
    if (name == t.name) return t;
  throw std::invalid_argument("no fuzz target '" + name + "'");
}

Outcome feed(const Target& t, const std::string& bytes) {
  try {
    t.feed(bytes);
    return {true, ""};
  } catch (const InputError& e) {
    return {false, e.what()};
  } catch (const NumericalError& e) {
    if (std::string(t.name) != "case") throw;
    return {false, e.what()};
  }
}

}  // namespace fowt::fuzz
