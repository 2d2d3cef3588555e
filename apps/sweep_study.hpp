#pragma once
/// \file A design study (`fowtsim sweep STUDY.yaml`, docs/sweep.md): a base case, parameters that
/// set keys of it (as `--set` does), the designs (grid or table), the stages and where results go.
#include <string>
#include <vector>

#include "apps/load_cases.hpp"

namespace fowt::apps {

/// One parameter: a name, the case keys it sets (none: a label column of a load-case table) (key paths, `--set` syntax: sequence indices as
/// numbers, e.g. platform.hull.members.3.diameter), and its values (YAML text, usually numbers).
struct StudyParameter {
  std::string name;
  std::vector<std::string> keys;
  std::vector<std::string> values;
};

/// `fatigue:` of a study: short-term DELs of the time-domain stage's channels (post/fatigue.hpp,
/// MLife's conventions) and, with `load_cases`, the lifetime sums of OUTPUT/fatigue.csv.
struct StudySnCurve {
  std::string channel;
  double m = 3.0, s_ref = 1.0, n_ref = 1e6;
};
struct StudyFatigue {
  bool enabled = false;
  std::vector<double> m;             ///< Wöhler exponents
  std::vector<std::string> channels; ///< default: the time-domain stage's channels
  double f_eq_hz = 1.0;              ///< N_eq = f_eq T of each record and of the lifetime
  std::vector<StudySnCurve> sn;      ///< Miner damage of these channels
};

/// `extremes:` of a study with `load_cases`: OUTPUT/extremes.csv.
struct StudyExtremes {
  std::vector<std::string> channels;  ///< default: the fatigue channels, else the stage's
  bool gumbel = false;
  double quantile = 0.5;              ///< of the Gumbel fit
};

/// A filter on a linear-stage metric: "metric op value", op one of < <= > >=.
struct StudyFilter {
  std::string metric, op;
  double value = 0.0;
  std::string text;
  bool passes(double x) const;
};

struct StudyDefinition {
  std::string path;                   ///< the study file
  std::string title;
  std::string base_case;              ///< resolved against the study file's folder
  std::vector<StudyParameter> parameters;
  /// One entry per design: the parameter values' indices into StudyParameter::values (grid) or the
  /// table row (values stored per design in `design_values`).
  std::vector<std::vector<std::string>> design_values;
  bool linear = false;
  bool time_domain = false;
  double td_t_end_s = 0.0;            ///< 0: the base case's
  double td_start_s = 0.0;            ///< statistics after this time [s]
  std::vector<std::string> td_channels;
  std::vector<StudyFilter> filters;   ///< all must pass for a design's time-domain stage to run
  bool td_keep_outputs = false;       ///< write each run's .out to OUTPUT/designs/dNNNN.out
  std::string output_dir;
  bool hdf5 = false;                  ///< `output: {hdf5: true}`: also OUTPUT/summary.h5
  int threads = 0;                    ///< 0: OpenMP's default (OMP_NUM_THREADS or the cores)
  std::string text_hash;              ///< FNV-1a of the study file's text
  /// `load_cases:` (apps/load_cases.hpp): its label columns are parameters without keys, its
  /// designs' overrides below.
  bool has_load_cases = false;
  LoadCaseTable load_cases;
  StudyFatigue fatigue;
  StudyExtremes extremes;
};

/// Reads and checks a study file (InputError with file, line, key path; all problems at once).
StudyDefinition read_study(const std::string& path);

/// The `--set` overrides of design i.
std::vector<std::string> design_overrides(const StudyDefinition& s, std::size_t i);

/// Design i's time-domain run length: its DLC's `t_end_s`, else the stage's `t_end`, else NaN
/// (the case's own, or a parameter's `simulation.t_end`).
double design_t_end(const StudyDefinition& s, std::size_t i);

}  // namespace fowt::apps
