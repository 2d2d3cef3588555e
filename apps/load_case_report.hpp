#pragma once
/// \file The load-case report of a study with `load_cases` (docs/load_cases.md), from the merged
/// per-design results alone (so the same whatever the thread or rank count, and after a resume):
///   OUTPUT/fatigue.csv  per channel and Wöhler exponent m: each fatigue bin's DEL over its seeds
///                       and the lifetime DEL over the bins' probabilities and the design life
///                       (MLife), with Miner damage where the study gives an S-N curve;
///   OUTPUT/extremes.csv per DLC and channel: the characteristic maximum and minimum (the mean of
///                       the seeds' extremes of the governing condition; optionally a Gumbel fit by
///                       the method of moments) and that times the DLC's partial safety factor.
#include <filesystem>
#include <string>
#include <vector>

#include "apps/sweep_study.hpp"
#include "apps/sweep_summary.hpp"

namespace fowt::apps {

/// Writes the report's files (whole, by rename) into `out`; returns their paths.
std::vector<std::string> write_load_case_report(const std::filesystem::path& out, const StudyDefinition& st,
                                                const SweepSummary& summary);

}  // namespace fowt::apps
