#pragma once
/// \file Which designs of a sweep this process runs (docs/sweep.md, "Clusters"): all of them; a
/// Slurm job-array task's share (`--task K --tasks N`, else SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN
/// of SLURM_ARRAY_TASK_COUNT); or, for processes started by mpirun in a fowtsim built without MPI, a
/// rank's (OMPI_COMM_WORLD_RANK/SIZE, PMI_RANK/SIZE). Both static splits give design i to share
/// i mod N. The order the MPI work queue hands designs out in (largest expected cost first) is here too.
#include <cstddef>
#include <string>
#include <vector>

#include "apps/sweep_study.hpp"

namespace fowt::apps {

struct SweepShare {
  enum class Kind { all, task, rank } kind = Kind::all;
  int index = 0, count = 1;          ///< task or rank K of N (0-based)
  std::vector<std::size_t> designs;  ///< this process's, in design order
  /// "task 2 of 3", "rank 1 of 2", "rank 0 of 1" (all of them): for the log.
  std::string label() const;
};

/// `task`/`tasks` are the command line's (-1: not given); SLURM_ARRAY_TASK_* are read when
/// `use_array_env` (the CLI's; Python's fowtsim.sweep runs every design, as before). Throws
/// InputError (exit 2) for a task out of range, only one of the two options, or an array
/// environment that does not parse.
SweepShare sweep_share(std::size_t n_designs, int task, int tasks, bool use_rank_env, bool use_array_env = true);

/// The size of the mpirun job from its environment (OpenMPI, MPICH, PMIx), 1 when not under mpirun.
int launcher_size();

/// Design indices by expected cost, largest first (ties and unknown costs in design order): the
/// cost is the time-domain run's t_end (its DLC's `t_end_s`, the stage's, else a design's
/// `simulation.t_end` override) over its `simulation.dt` override when one is given; without any,
/// design order.
std::vector<std::size_t> cost_order(const StudyDefinition& st, const std::vector<std::size_t>& designs);

}  // namespace fowt::apps
