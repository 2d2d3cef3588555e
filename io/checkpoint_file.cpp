#include "io/checkpoint_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "core/error.hpp"
#include "core/state_archive.hpp"
#include "io/case_file.hpp"
#include "io/input_files.hpp"
#include "io/output_file.hpp"

namespace fowt::io {

namespace {
constexpr char kMagic[8] = {'F', 'O', 'W', 'T', 'C', 'H', 'K', '\n'};
constexpr std::uint32_t kByteOrder = 0x01020304u;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8;

void checkpoint(StateArchive& a, CheckpointInfo& i) {
  a.section("checkpoint");
  a.io(i.fowtsim_version);
  a.io(i.model_hash);
  a.io(i.case_path);
  a.io(i.overrides);
  a.io(i.allow);
  a.io(i.hydro);
  a.io(i.out_path);
  a.io(i.out_part_path);
  a.io(i.out_bytes);
  a.io(i.out_fnv1a);
  a.io(i.checkpoint_every_s);
  a.io(i.time_s);
  a.io(i.steps);
}
}  // namespace

std::uint64_t fnv1a_continue(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::string checkpoint_model_hash(const LoadedCase& c) {
  return fnv1a_hex(c.content_hash + "|files " + hash_files(c.input_files) + "|fowtsim " FOWT_VERSION);
}

std::uint64_t write_checkpoint(const std::string& path, const Checkpoint& c) {
  StateArchive a;
  CheckpointInfo info = c.info;
  checkpoint(a, info);
  std::vector<unsigned char> state = c.state;
  a.io(state);
  const std::vector<unsigned char>& payload = a.bytes();
  const std::uint64_t size = payload.size(), sum = fnv1a_continue(kFnv1aOffset, payload.data(), payload.size());
  StagedOutput staged(path, "checkpoint");
  std::ofstream f = open_output(staged.write_path(), "checkpoint");
  f.write(kMagic, sizeof kMagic);
  f.write(reinterpret_cast<const char*>(&kCheckpointFormat), sizeof kCheckpointFormat);
  f.write(reinterpret_cast<const char*>(&kByteOrder), sizeof kByteOrder);
  f.write(reinterpret_cast<const char*>(&size), sizeof size);
  f.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  f.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  close_output(f, path);
  staged.commit();
  return kHeaderBytes + size;
}

Checkpoint read_checkpoint(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": a folder, not a checkpoint file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open the checkpoint: " + std::strerror(errno));
  note_input_file(path);
  char magic[8] = {};
  std::uint32_t format = 0, order = 0;
  std::uint64_t size = 0, sum = 0;
  f.read(magic, sizeof magic);
  if (!f || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw InputError(path + ": not a fowtsim checkpoint (it does not start with FOWTCHK)");
  f.read(reinterpret_cast<char*>(&format), sizeof format);
  f.read(reinterpret_cast<char*>(&order), sizeof order);
  f.read(reinterpret_cast<char*>(&size), sizeof size);
  f.read(reinterpret_cast<char*>(&sum), sizeof sum);
  if (!f) throw InputError(path + ": checkpoint truncated in its header");
  if (order != kByteOrder)
    throw InputError(path + ": checkpoint written on a machine of another byte order (not readable here)");
  if (format != kCheckpointFormat)
    throw InputError(path + ": checkpoint format version " + std::to_string(format) + ", this fowtsim (" FOWT_VERSION
                     ") reads version " + std::to_string(kCheckpointFormat));
  const auto file_size = std::filesystem::file_size(path, ec);
  if (ec || file_size < kHeaderBytes || file_size - kHeaderBytes != size)
    throw InputError(path + ": checkpoint truncated or extended: its header announces " + std::to_string(size) +
                     " bytes of states, the file holds " +
                     std::to_string(ec || file_size < kHeaderBytes ? 0 : file_size - kHeaderBytes));
  std::vector<unsigned char> payload(static_cast<std::size_t>(size));
  f.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(size));
  if (!f) throw InputError(path + ": checkpoint truncated (read failed)");
  if (fnv1a_continue(kFnv1aOffset, payload.data(), payload.size()) != sum)
    throw InputError(path + ": checkpoint corrupt: its checksum does not match its contents");
  StateArchive a(std::move(payload), path);
  Checkpoint c;
  checkpoint(a, c.info);
  a.io(c.state);
  a.expect_end();
  if (c.info.fowtsim_version != FOWT_VERSION)
    throw InputError(path + ": checkpoint written by fowtsim " + c.info.fowtsim_version + ", this is fowtsim " FOWT_VERSION
                     ": a restart needs the same version (the states of another may differ)");
  return c;
}

}  // namespace fowt::io
