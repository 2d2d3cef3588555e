#pragma once
/// \file The lock of a sweep's output folder (docs/sweep.md, "Locks"): two sweeps writing the same
/// designs into one folder are refused. A process takes OUTPUT/sweep.lock (the whole study) or, as
/// one share of a static split, OUTPUT/sweep.lock.task-K-of-N / sweep.lock.rank-K-of-N, each file
/// holding its PID and host. Locks conflict when one is the whole study's, when they are the same
/// share, or when they split the study differently (another N). A conflicting lock of a process
/// that is gone (its PID dead, or a zombie, on this host) is stale: it is taken over and a line says so; one of
/// another host is refused with its path, to be removed by hand when that process is known gone.
#include <filesystem>
#include <string>

namespace fowt::apps {

class SweepLock {
 public:
  /// Takes the lock `share` ("" for the whole study, else "task-K-of-N" or "rank-K-of-N") of
  /// folder `dir`; throws InputError (exit 2) naming the holder when a live conflicting lock exists.
  SweepLock(const std::filesystem::path& dir, const std::string& share);
  ~SweepLock();  ///< removes the file (if it is still this process's)
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::string text_;
};

}  // namespace fowt::apps
