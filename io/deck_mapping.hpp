#pragma once
/// \file The pieces the OpenFAST-deck import's per-module mappings share (io/deck_*.cpp): the
/// import's state (what is refused, approximated, noted, the files read), the path of a data file
/// as the case names it, and the YAML lines with their provenance comments.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/openfast_deck.hpp"
#include "io/openfast_text.hpp"

namespace fowt::io::deck {

/// Shortest text that reads back as exactly `x`.
std::string num(double x);
/// A value computed from the deck's decimals (94.4 / 100, 87.6 - 10): 15 significant digits, so
/// that 0.9440000000000001 is written 0.944, as the deck's author meant.
std::string numc(double x);
/// `s` in lower case (ASCII): OpenFAST's key words and switches are case-insensitive.
std::string lower(std::string s);
/// Column `col` of a table row (line, tokens) of `f` as a finite number; InputError at the row's
/// line naming `what` otherwise (a short row, or not a number).
double row_number(const DeckFile& f, const std::pair<int, std::vector<std::string>>& row, std::size_t col, const char* what);

/// " # FILE:LINE KEY" for the comment beside a key.
std::string src(const DeckValue& v);
std::string src(const DeckFile& f, int line, const std::string& what);

/// The case being built, section by section: each line already indented inside its section.
struct Case {
  std::map<std::string, std::vector<std::string>> sections;
  void add(const std::string& section, const std::string& line) { sections[section].push_back(line); }
};

struct Context {
  DeckImportOptions opt;
  std::filesystem::path case_dir;  ///< where the case lives: data paths are relative to it
  std::vector<std::string> refused, approximations, notes, files;
  Case out;
  /// SeaState's WvHiCOffD [rad/s] (the difference-frequency cut-off of the second-order loads);
  /// negative when the deck has no SeaState file or the key.
  double diff_cutoff_rads = -1.0;
  std::string diff_cutoff_where;  ///< its "FILE:LINE WvHiCOffD"
  double t_end_s = 0.0;           ///< the .fst's TMax
  bool rotor = false;             ///< the case has a rotor (CompAero 2)
  long wave_mod = 0;              ///< SeaState's WaveMod (0: still water, or no SeaState)
  /// ServoDyn's generator on the grid when there is no rotor (CompAero 0): "FILE:LINE GenModel = N ...".
  std::string generator_without_rotor;

  /// A data file as the case names it (relative to case_dir, '/' separators).
  std::string rel(const std::filesystem::path& file) const;
  /// A file named in `from` (relative to its folder, as OpenFAST resolves it).
  std::filesystem::path resolve(const DeckFile& from, const std::string& name) const;
  /// The module file named by `key` in `from`, read (missing: InputError naming from's line and key).
  DeckFile open(const DeckFile& from, const std::string& key, const std::string& what);
  /// A data file named by `key` in `from` that must exist (InputError naming the line otherwise).
  std::filesystem::path data_file(const DeckFile& from, const std::string& key, int index = 0);
  void refuse(const DeckValue& v, const std::string& why);
  /// An approximation allowed only with `--allow name`; else refused with the flag named.
  void approximate(const std::string& name, const DeckValue& v, const std::string& what);
  /// Throws one InputError listing every refused setting, if any.
  void throw_if_refused() const;
};

// One mapping per OpenFAST module (io/deck_<module>.cpp).
void map_elastodyn(const DeckFile& fst, const DeckFile& ed, Context& c);
void map_aerodyn(const DeckFile& fst, const DeckFile& ad, const DeckFile& ed, Context& c);
void map_inflowwind(const DeckFile& ifw, Context& c);
void map_servodyn(const DeckFile& sd, const DeckFile& ed, Context& c);
void map_seastate(const DeckFile& ss, Context& c);
void map_hydrodyn(const DeckFile& fst, const DeckFile& hd, Context& c);
void map_moordyn(const DeckFile& fst, const DeckFile& md, Context& c);
void map_map(const DeckFile& fst, const DeckFile& mp, Context& c);

/// fowtsim's channel name for an OpenFAST one (any case), or "" if fowtsim does not compute it.
std::string fowtsim_channel(const std::string& openfast_name);

}  // namespace fowt::io::deck
