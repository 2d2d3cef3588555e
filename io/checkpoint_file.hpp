#pragma once
/// \file Checkpoint files (`fowtsim run --checkpoint-every T`, `--restart FILE.chk`): the whole
/// state of a run between two steps (analysis::Simulation::save_state), with what a restart needs
/// to find the case and continue the .out. Layout (native byte order, a marker checks it):
///   "FOWTCHK\n"  u32 format version  u32 0x01020304  u64 payload bytes  u64 FNV-1a 64 of the payload
///   payload: a StateArchive (core/state_archive.hpp) of the CheckpointInfo fields, then the
///   run's state as one byte string.
/// Written under DIR/<stem>.chk.<pid>.part and renamed, so that a run killed while writing one
/// leaves the previous checkpoint whole. Reading checks everything before anything is restored:
/// a file that is not a checkpoint, truncated, corrupt (checksum), of another format version or
/// fowtsim version is an InputError naming the file and what is wrong (exit 2).
#include <cstdint>
#include <string>
#include <vector>

namespace fowt::io {

struct LoadedCase;

/// The format version of the files this build writes and reads.
inline constexpr std::uint32_t kCheckpointFormat = 1;

/// What a restart needs besides the states.
struct CheckpointInfo {
  std::string fowtsim_version;           ///< FOWT_VERSION of the writer
  std::string model_hash;                ///< checkpoint_model_hash() of the case it ran
  std::string case_path;                 ///< the case file, absolute
  std::vector<std::string> overrides;    ///< its --set values, in order
  std::vector<std::string> allow;        ///< a deck's --allow approximations
  std::string hydro;                     ///< a deck's --hydro
  std::string out_path;                  ///< the time series' name (DIR/<stem>.out)
  std::string out_part_path;             ///< where its rows were being written (DIR/<stem>.out.<pid>.part)
  std::uint64_t out_bytes = 0;           ///< bytes of the .out up to the row of the checkpoint's time
  std::uint64_t out_fnv1a = 0;           ///< FNV-1a 64 of those bytes
  double checkpoint_every_s = 0.0;       ///< the run's --checkpoint-every (a restart keeps it)
  double time_s = 0.0;                   ///< the simulated time reached
  std::int64_t steps = 0;                ///< steps taken
};

struct Checkpoint {
  CheckpointInfo info;
  std::vector<unsigned char> state;  ///< Simulation::save_state's archive
};

/// The model's identity for restarts: the case's YAML (case and section files, with the --set
/// values), every data file it reads and the fowtsim version (as a sweep's cache key).
std::string checkpoint_model_hash(const LoadedCase& c);

/// Writes `path` whole (temporary name, then renamed). OutputError naming the path and the OS
/// error if a write fails; returns the file's size [bytes].
std::uint64_t write_checkpoint(const std::string& path, const Checkpoint& c);

/// Reads and checks `path` (InputError: not a checkpoint, truncated, corrupt, another format or
/// fowtsim version). The model hash is the caller's to compare (it needs the case loaded).
Checkpoint read_checkpoint(const std::string& path);

/// FNV-1a 64, continued over `n` more bytes from `h` (start with kFnv1aOffset).
inline constexpr std::uint64_t kFnv1aOffset = 14695981039346656037ull;
std::uint64_t fnv1a_continue(std::uint64_t h, const void* data, std::size_t n);

}  // namespace fowt::io
