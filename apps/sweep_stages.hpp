#pragma once
/// \file The two stages of a design in a study (docs/sweep.md): the linear screening's metrics and
/// the time-domain run's statistics, spectral peaks, short-term extremes, first harmonics (one
/// regular wave) and damage-equivalent loads, as the named numbers of a summary row.
#include "apps/sweep_study.hpp"
#include "apps/sweep_summary.hpp"
#include "coupling/system_definition.hpp"

namespace fowt::apps {

/// Natural periods, damping, RAO peaks, significant responses, the equilibrium (analysis/linear_screening.hpp).
StageResult linear_stage(const coupling::SystemDefinition& sys);

/// Design `design`'s case run for the study's `stages.time_domain` (one thread; t_end its DLC's,
/// else the stage's: design_t_end), its channels' metrics; the run's .out written to `keep_out`
/// when not empty.
StageResult time_domain_stage(coupling::SystemDefinition sys, const StudyDefinition& st, std::size_t design,
                              const std::string& keep_out);

}  // namespace fowt::apps
