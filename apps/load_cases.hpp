#pragma once
/// \file A study's `load_cases:` section (docs/load_cases.md): an IEC 61400-1 / 61400-3-1 design
/// load case table (DLC 1.2, 1.6, 2.1, 6.1 and a mooring-line failure) expanded into the sweep's
/// designs. Each design is the base case plus `--set` overrides (its wind, sea, seeds, controller
/// or line failure), and carries label columns (dlc, wind_mps, hs_m, tp_s, seed, probability, ...)
/// into summary.csv; the sweep then runs it as any other design (threads, ranks, resume).
#include <map>
#include <string>
#include <vector>

namespace fowt::io {
class Node;
}

namespace fowt::apps {

/// One DLC of the table, as the load-case report needs it.
struct LoadCaseDlc {
  std::string id;             ///< "1.2", "1.6", "2.1", "6.1", "line_failure"
  double safety_factor = 1.0; ///< partial safety factor of the extremes (IEC 61400-1 ed. 3 table 3)
  bool fatigue = false;       ///< its designs carry a probability: in the lifetime sums
};

/// The expanded table: the label columns, one row of them and one list of overrides per design.
struct LoadCaseTable {
  std::vector<std::string> columns;                 ///< dlc, wind_mps, hs_m, tp_s, seed, probability, ...
  std::vector<std::vector<std::string>> rows;       ///< per design, the columns' values ("" = none)
  std::vector<std::vector<std::string>> overrides;  ///< per design, "key.path=YAML"
  std::vector<double> t_end_s;                      ///< per design, its DLC's `t_end_s` (NaN: the stage's)
  std::vector<LoadCaseDlc> dlcs;                    ///< in the table's order
  double design_life_years = 20.0;
  double availability = 1.0;
};

/// Reads `node` (the study's `load_cases` mapping) and expands it; problems go to the node's error
/// list (file:line: load_cases.dlcs.2.seeds: ...).
LoadCaseTable expand_load_cases(const io::Node& node);

}  // namespace fowt::apps
