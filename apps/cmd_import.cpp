// fowtsim import DECK.fst -o CASE.yaml [--allow NAME ...] [--hydro strip]: an OpenFAST deck as a
// fowtsim case (docs/openfast_import.md), each key's comment naming the OpenFAST file and line.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "apps/cli_options.hpp"
#include "apps/commands.hpp"
#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/openfast_deck.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

void add_deck_options(CLI::App& cmd, std::vector<std::string>& allow, std::string& hydro) {
  cmd.add_option("--allow", allow,
                 "accept an approximation of an OpenFAST deck (repeatable or comma-separated): rigid_blades, "
                 "rigid_drivetrain, fixed_yaw, quasi_steady_airfoils, excitation_state_space, first_order_waves, generated_wind, spectral_amplitudes, "
                 "rotor_as_mass, undisplaced_excitation, undisplaced_wave_kinematics, directional_bins (docs/openfast_import.md)")
      ->type_name("NAME")
      ->delimiter(',');
  cmd.add_option("--hydro", hydro, "strip: an OpenFAST deck's PotMod 1 hull with strip theory (no WAMIT data)")
      ->type_name("strip");
}

io::DeckImportOptions deck_options(const std::string& cmd, const std::vector<std::string>& allow, const std::string& hydro) {
  static const char* const known[] = {"rigid_blades", "rigid_drivetrain", "fixed_yaw", "quasi_steady_airfoils",
                                      "excitation_state_space", "first_order_waves", "generated_wind", "spectral_amplitudes",
                                      "rotor_as_mass", "undisplaced_excitation", "undisplaced_wave_kinematics", "directional_bins"};
  io::DeckImportOptions o;
  for (const std::string& a : allow) {
    bool ok = false;
    for (const char* k : known) ok = ok || a == k;
    if (!ok)
      throw InputError(cmd + ": --allow " + a + ": unknown approximation (expected rigid_blades, rigid_drivetrain, fixed_yaw, "
                             "quasi_steady_airfoils, excitation_state_space, first_order_waves, generated_wind, spectral_amplitudes, "
                             "rotor_as_mass, undisplaced_excitation, undisplaced_wave_kinematics or directional_bins)");
    o.allow.insert(a);
  }
  if (!hydro.empty() && hydro != "strip") throw InputError(cmd + ": --hydro expects 'strip', got '" + hydro + "'");
  o.hydro_strip = hydro == "strip";
  return o;
}

Action add_import(CLI::App& cli) {
  CLI::App* cmd = cli.add_subcommand("import", "an OpenFAST deck (.fst) as a fowtsim case (YAML with each value's source)");
  struct Args {
    std::string deck, out, hydro;
    std::vector<std::string> allow;
  };
  auto a = std::make_shared<Args>();
  add_input_file(*cmd, a->deck, "DECK.fst", "the OpenFAST glue-code file; the module files it names are read too");
  cmd->add_option("-o,--output", a->out, "the case file to write (default: <deck>.yaml in the current folder)")->type_name("CASE.yaml");
  add_deck_options(*cmd, a->allow, a->hydro);
  return [a] {
    if (!io::is_openfast_deck(a->deck)) throw InputError("import: " + a->deck + ": expected an OpenFAST .fst file");
    const std::string out = a->out.empty() ? fs::path(a->deck).stem().string() + ".yaml" : a->out;
    if (fs::is_directory(out)) throw InputError("import: -o " + out + ": is a folder; give the case file's name");
    std::string dir = fs::path(out).parent_path().string();
    if (dir.empty()) dir = ".";
    if (!fs::is_directory(dir)) throw InputError("import: -o " + out + ": the folder " + dir + " does not exist");
    const io::DeckImport d = io::import_deck(a->deck, dir, deck_options("import", a->allow, a->hydro));
    // Validated before it is written: what `run CASE.yaml` would refuse, import refuses.
    io::load_case_text(d.yaml, out);
    io::StagedOutput staged(out, "import");
    std::ofstream f = io::open_output(staged.write_path(), "import");
    f << d.yaml;
    io::close_output(f, out);
    staged.commit();
    for (const std::string& n : d.notes) std::fprintf(stderr, "fowtsim: note: %s\n", n.c_str());
    for (const std::string& n : d.approximations) std::fprintf(stderr, "fowtsim: approximated: %s\n", n.c_str());
    std::printf("%s -> %s (%zu deck files read)\n", a->deck.c_str(), out.c_str(), d.files.size());
    return 0;
  };
}

}  // namespace fowt::apps
