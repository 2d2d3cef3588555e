#pragma once
/// \file OpenFAST decks as fowtsim cases (docs/openfast_import.md): the reader of OpenFAST's
/// "value key - description" text files by key name (as OpenFAST's own readers find them, so that the
/// v3.5 to v5 layouts, where keys moved, read alike), and `import_deck`, which maps a `.fst` and the
/// module files it names to a case's YAML with a comment naming the OpenFAST file and line of each
/// value. Every problem is an InputError naming file, line and key.
#include <set>
#include <string>
#include <vector>

#include "io/case_file.hpp"

namespace fowt::io {

/// One value of a deck file and where it came from.
struct DeckValue {
  std::vector<std::string> values;  ///< the value tokens (unquoted; commas split)
  std::string file;                 ///< the file's name (as the comments and messages show it)
  std::string key;
  int line = 0;                     ///< 1-based
  std::string where() const;        ///< "FILE:LINE KEY"
};

/// An OpenFAST text input file read whole; values looked up by key name.
class DeckFile {
 public:
  /// Reads `path`; `what` names the module in messages ("ElastoDyn file"). Missing: InputError.
  static DeckFile read(const std::string& path, const std::string& what);
  const std::string& path() const { return path_; }
  const std::string& name() const { return name_; }
  const std::string& what() const { return what_; }
  const std::vector<std::string>& lines() const { return lines_; }

  bool has(const std::string& key) const;
  /// The line holding `key` (after its value tokens); InputError "FILE: key KEY not found" if none.
  DeckValue get(const std::string& key) const;
  double number(const std::string& key) const;  ///< finite number, else InputError at its line
  /// A number, or `fallback` when the value is "default" (any case).
  double number_or_default(const std::string& key, double fallback) const;
  long integer(const std::string& key) const;
  bool flag(const std::string& key) const;       ///< True/False/T/F (any case)
  std::string text(const std::string& key) const;  ///< the first value token, unquoted
  /// `n` table rows starting `skip` lines after the line of `key` (headers), each as tokens with
  /// its 1-based line; blank lines are not rows. Too few rows: InputError naming the key.
  std::vector<std::pair<int, std::vector<std::string>>> rows(const std::string& key, long n, int skip) const;
  /// The rows after a section header line containing `title` (MoorDyn), skipping `skip` lines, up
  /// to the next line starting with "---" or "END".
  std::vector<std::pair<int, std::vector<std::string>>> section(const std::string& title, int skip) const;
  /// The names listed after the line of `key` (an OutList) up to a line starting with END.
  std::vector<std::string> out_list(const std::string& key) const;
  /// "FILE:LINE: KEY: msg" as an InputError.
  [[noreturn]] void fail(int line, const std::string& key, const std::string& msg) const;

 private:
  std::string path_, name_, what_;
  std::vector<std::string> lines_;
  int find(const std::string& key) const;  ///< 0-based line index, or -1
};

/// What a user lets the import do.
struct DeckImportOptions {
  /// Approximations allowed (`--allow NAME`): rigid_blades, rigid_drivetrain, fixed_yaw,
  /// quasi_steady_airfoils, excitation_state_space, first_order_waves, generated_wind, spectral_amplitudes,
  /// rotor_as_mass, undisplaced_excitation, undisplaced_wave_kinematics, directional_bins.
  std::set<std::string> allow;
  bool hydro_strip = false;  ///< `--hydro strip`: a PotMod 1 deck with strip theory
};

struct DeckImport {
  std::string yaml;                         ///< the case
  std::vector<std::string> approximations;  ///< what was approximated (allowed), for the summary
  std::vector<std::string> notes;           ///< what is worth saying (channels not computed, ...)
  std::vector<std::string> files;           ///< the deck files read
};

/// Maps the deck `fst_path` to a case whose data-file paths are relative to the folder `case_dir`
/// (where the case will live). Unsupported settings: one InputError listing each.
DeckImport import_deck(const std::string& fst_path, const std::string& case_dir, const DeckImportOptions& opt);

/// A `.fst` (any case) is imported in memory (its data files relative to the deck), else load_case.
LoadedCase load_any_case(const std::string& path, const std::vector<std::string>& overrides = {},
                         const DeckImportOptions& opt = {});
/// The same without the models' validating build (io::read_case): for a caller that builds them.
LoadedCase read_any_case(const std::string& path, const std::vector<std::string>& overrides = {},
                         const DeckImportOptions& opt = {});

/// True if `path` ends in .fst (any case).
bool is_openfast_deck(const std::string& path);

}  // namespace fowt::io
