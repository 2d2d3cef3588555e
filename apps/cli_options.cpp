#include "apps/cli_options.hpp"

#include <cmath>
#include <exception>

#include "core/error.hpp"

namespace fowt::apps {

void add_input_file(CLI::App& cmd, std::string& path, const std::string& name, const std::string& help) {
  cmd.add_option(name, path, help)->required()->type_name("");
}

void add_output_dir(CLI::App& cmd, std::string& dir, const std::string& what) {
  cmd.add_option("-o,--output", dir, "output folder for " + what + "; created if missing (default: the current folder)")
      ->type_name("DIR");
}

void add_case_overrides(CLI::App& cmd, std::vector<std::string>& overrides) {
  add_repeatable(cmd, "--set", overrides, "KEY.PATH=VALUE",
                 "change one value of the case before it is read (e.g. simulation.t_end=100, "
                 "platform.hull.members.3.diameter=12: sequence indices as numbers); repeatable");
}

void add_plot(CLI::App& cmd, bool& plot, const std::string& what) {
  cmd.add_flag("--plot", plot, "also draw " + what + " (scripts/plot_post.py: Python 3 with matplotlib)");
}

CLI::Option* add_repeatable(CLI::App& cmd, const std::string& names, std::vector<std::string>& values,
                            const std::string& value_name, const std::string& help) {
  // One value per use: a vector option would otherwise also take the words after it (the input file).
  return cmd.add_option(names, values, help)
      ->type_name(value_name)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* add_number(CLI::App& cmd, const std::string& name, double& x, const std::string& value_name,
                        const std::string& help) {
  const std::string sub = cmd.get_name();
  return cmd.add_option_function<std::string>(
                name, [&x, sub, name](const std::string& v) { x = parse_number(sub, name, v); }, help)
      ->type_name(value_name);
}

CLI::Option* add_threads(CLI::App& cmd, int& n, const std::string& help) {
  const std::string sub = cmd.get_name();
  return cmd.add_option_function<std::string>(
                "--threads",
                [&n, sub](const std::string& v) {
                  std::size_t pos = 0;
                  try {
                    n = std::stoi(v, &pos);
                  } catch (const std::exception&) {
                    pos = 0;
                  }
                  if (pos == 0 || pos != v.size() || n < 1)
                    throw InputError(sub + ": --threads must be an integer >= 1, got '" + v + "'");
                },
                help)
      ->type_name("N");
}

double parse_number(const std::string& cmd, const std::string& opt, const std::string& v) {
  try {
    std::size_t pos = 0;
    const double x = std::stod(v, &pos);
    if (pos == v.size() && std::isfinite(x)) return x;
  } catch (const std::exception&) {
  }
  throw InputError(cmd + ": " + opt + " expects a number, got '" + v + "'");
}

}  // namespace fowt::apps
