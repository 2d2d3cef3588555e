#pragma once
/// \file `fowtsim run --checkpoint-every T` and `--restart FILE.chk`: when a checkpoint is due,
/// writing it, and on a restart, finding the rows written up to it (the .out, or the .part a
/// killed run left) to continue from (docs: README "Checkpoint and restart").
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "analysis/simulation.hpp"
#include "io/checkpoint_file.hpp"
#include "io/openfast_out.hpp"

namespace fowt::apps {

/// Copies the first `info.out_bytes` bytes of the first of info.out_path, info.out_part_path
/// whose FNV-1a 64 over them is info.out_fnv1a to `dest`; returns the file used. InputError when
/// none holds them (removed, changed, or cut before the checkpoint's row), naming both.
std::string continue_rows(const io::CheckpointInfo& info, const std::string& dest, const std::string& chk_path);

/// Writes DIR/<stem>.chk every `every_s` of simulated time, on the first row at or after each
/// multiple of it (rows are where a checkpoint can be: the .out is whole up to one).
class CheckpointWriter {
 public:
  CheckpointWriter(std::string path, double every_s, io::CheckpointInfo base, double t_now_s, double dt_s);
  /// After a row: writes a checkpoint when one is due (the writer flushed first).
  void after_row(analysis::Simulation& sim, io::OpenFastOutWriter& out);

  int written() const { return n_; }
  std::uint64_t last_bytes() const { return bytes_; }
  double last_time_s() const { return last_t_; }
  double wall_s() const { return wall_s_; }  ///< all of them, states and file
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  double every_s_, next_s_, eps_s_;
  io::CheckpointInfo base_;
  int n_ = 0;
  std::uint64_t bytes_ = 0;
  double last_t_ = 0.0, wall_s_ = 0.0;
};

}  // namespace fowt::apps
