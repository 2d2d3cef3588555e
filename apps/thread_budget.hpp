#pragma once
/// \file How many threads a subcommand may use. The budget is the caller's: `run --threads N`, or
/// for a sweep its `--threads` per process (the designs run in parallel, each on one thread).

namespace fowt::apps {

/// The budget when the caller gives none: what OpenMP would use (OMP_NUM_THREADS, else every
/// core), or every core in a build without OpenMP. At least 1.
int default_threads();

}  // namespace fowt::apps
