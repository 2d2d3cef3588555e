#pragma once
/// \file The options several subcommands share, registered on their CLI11 subcommand with one
/// name and one wording everywhere (`-o/--output` is an output folder wherever it appears, except
/// `stats -o FILE.csv` and `turbulence -o FILE.bts`, whose help says so), and the value conversions whose errors name the
/// subcommand and the option (InputError: exit status 2).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fowt::apps {

/// The one input file, a required positional: `name` as the help shows it (CASE.yaml, RUN.out).
void add_input_file(CLI::App& cmd, std::string& path, const std::string& name, const std::string& help);

/// -o, --output DIR: the folder the subcommand writes `what` into, created if missing (default:
/// the current folder).
void add_output_dir(CLI::App& cmd, std::string& dir, const std::string& what);

/// --set KEY.PATH=VALUE, repeatable: changes one value of the case before it is read.
void add_case_overrides(CLI::App& cmd, std::vector<std::string>& overrides);

/// --plot: also draw `what` ("the RAOs into <case>_rao.png"), with scripts/plot_post.py.
void add_plot(CLI::App& cmd, bool& plot, const std::string& what);

/// An option taking one value at each use, repeatable (`names` as CLI11 spells them: "-c,--channels").
CLI::Option* add_repeatable(CLI::App& cmd, const std::string& names, std::vector<std::string>& values,
                            const std::string& value_name, const std::string& help);

/// A number option (`name`: its one long name): the value must be a whole finite number, else
/// InputError "<subcommand>: <name> expects a number, got '<value>'".
CLI::Option* add_number(CLI::App& cmd, const std::string& name, double& x, const std::string& value_name,
                        const std::string& help);

/// --threads N: an integer >= 1 (else InputError "<subcommand>: --threads must be an integer >= 1").
CLI::Option* add_threads(CLI::App& cmd, int& n, const std::string& help);

/// `v` as a whole finite number, else InputError naming `cmd` and `opt`.
double parse_number(const std::string& cmd, const std::string& opt, const std::string& v);

}  // namespace fowt::apps
