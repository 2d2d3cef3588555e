#pragma once
/// \file The MPI work queue of `fowtsim sweep` under mpirun (docs/sweep.md, "Clusters"), built when
/// CMake found MPI (FOWT_MPI): rank 0 holds the designs in a queue and hands them out one at a time
/// to whichever rank asks (its own threads too); a worker sends back each design's result files as
/// a message (their bytes), so rank 0 alone writes the study's folder and no shared file system is
/// needed. The queue knows nothing of sweeps: what a design is, is in the hooks.
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace fowt::apps {

/// A design's files (name, bytes): what travels between the ranks.
using DesignFiles = std::vector<std::pair<std::string, std::string>>;  // as apps/sweep_design.hpp

/// What running a design gave: its stage counts, its files, and an error that stops the study
/// (a file not written: a full disk), "" if none.
struct DesignOutcome {
  int computed = 0, reused = 0, failed = 0;
  double busy_s = 0.0;  ///< wall time spent on it
  DesignFiles files;
  std::string error;
};

struct QueueHooks {
  std::function<DesignOutcome(std::size_t)> run_local;                        ///< rank 0's threads run design i
  std::function<DesignFiles(std::size_t)> cached;                             ///< rank 0: its files of design i, sent along
  std::function<void(std::size_t, const DesignOutcome&)> store;               ///< rank 0: a worker's result
  std::function<DesignOutcome(std::size_t, const DesignFiles&)> run_remote;  ///< a worker runs design i
};

/// Totals over the ranks (on rank 0; a worker's own on the others) and each rank's busy time.
struct QueueTotals {
  int computed = 0, reused = 0, failed = 0;
  std::vector<double> busy_s;      ///< per rank (rank 0: filled for every rank)
  std::vector<int> designs;        ///< per rank, how many designs it ran
  std::string error;
};

/// True when this fowtsim was built with MPI.
bool mpi_built();

/// True when this process was started by mpirun/mpiexec/srun with a process manager MPI can talk
/// to (PMIx, PMI): OMPI_COMM_WORLD_SIZE alone, as a test sets it by hand, is not enough.
bool mpi_launched();

/// MPI_Init on construction (asking for MPI_THREAD_SERIALIZED), MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool serialized() const { return serialized_; }  ///< several threads of a worker may talk to rank 0
  /// True on every rank when `ok` is on every rank (collective: every rank calls it).
  bool agree(bool ok) const;

 private:
  int rank_ = 0, size_ = 1;
  bool serialized_ = false;
};

/// Runs the queue: on rank 0, `order` is handed out (each rank asking for the next when it has
/// finished one) to the other ranks and to `threads` threads of rank 0; the other ranks run
/// `threads` threads asking for work. Returns when every design is done (or, after an error, when
/// every rank has stopped).
QueueTotals run_work_queue(const MpiSession& mpi, const std::vector<std::size_t>& order, int threads, const QueueHooks& hooks);

}  // namespace fowt::apps
