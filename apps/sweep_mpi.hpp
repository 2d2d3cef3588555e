#pragma once
/// \file `fowtsim sweep` under mpirun with the MPI work queue (docs/sweep.md, "Clusters"; built with
/// FOWT_MPI): rank 0 hands the designs out, largest expected cost first (apps/sweep_queue.hpp), and
/// alone writes OUTPUT; a worker keeps its files (and .out files) in its own folder and sends every
/// design's files to rank 0. CLI only (Python's fowtsim.sweep runs apps/sweep_run.hpp's run_study).
#include <string>

#include "apps/sweep_run.hpp"

namespace fowt::apps {

/// Runs study `st` on every rank (o.output_dir, o.threads, o.hdf5, o.isolated, o.on_line as
/// run_study's); `rank_dir` a worker's folder ("" : OUTPUT on its node; %r the rank). On rank 0 `run`
/// is complete with its summary written; on a worker it is not. Returns the exit status: 0, or 2
/// when another rank's set-up failed (that rank says why; this one's own failure is thrown).
int run_study_mpi(const StudyDefinition& st, const SweepRunOptions& o, const std::string& rank_dir, SweepRun& run);

}  // namespace fowt::apps
