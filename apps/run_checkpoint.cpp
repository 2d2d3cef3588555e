#include "apps/run_checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/error.hpp"
#include "core/state_archive.hpp"
#include "io/output_file.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

/// Copies the first n bytes of src to dest if their FNV-1a 64 is `fnv`; false (dest removed) if
/// src is missing, shorter, or its bytes differ.
bool copy_prefix(const std::string& src, const std::string& dest, std::uint64_t n, std::uint64_t fnv) {
  std::error_code ec;
  if (src.empty() || !fs::is_regular_file(src, ec) || fs::file_size(src, ec) < n || ec) return false;
  std::ifstream in(src, std::ios::binary);
  if (!in) return false;
  std::ofstream out = io::open_output(dest, "run");
  std::vector<char> buf(1 << 20);
  std::uint64_t left = n, h = io::kFnv1aOffset;
  while (left > 0) {
    const std::size_t k = static_cast<std::size_t>(std::min<std::uint64_t>(left, buf.size()));
    in.read(buf.data(), static_cast<std::streamsize>(k));
    if (!in) break;
    h = io::fnv1a_continue(h, buf.data(), k);
    out.write(buf.data(), static_cast<std::streamsize>(k));
    left -= k;
  }
  io::close_output(out, dest);
  if (left == 0 && h == fnv) return true;
  fs::remove(dest, ec);
  return false;
}

}  // namespace

std::string continue_rows(const io::CheckpointInfo& info, const std::string& dest, const std::string& chk_path) {
  for (const std::string& src : {info.out_path, info.out_part_path})
    if (copy_prefix(src, dest, info.out_bytes, info.out_fnv1a)) return src;
  char t[64];
  std::snprintf(t, sizeof t, "%g", info.time_s);
  throw InputError("run --restart " + chk_path + ": neither " + info.out_path + " nor " + info.out_part_path +
                   " holds the rows written up to the checkpoint (t = " + t + " s, the first " +
                   std::to_string(info.out_bytes) +
                   " bytes): the time series was removed, changed or cut before that row; run the case from the start");
}

CheckpointWriter::CheckpointWriter(std::string path, double every_s, io::CheckpointInfo base, double t_now_s, double dt_s)
    : path_(std::move(path)), every_s_(every_s), eps_s_(1e-9 * dt_s), base_(std::move(base)) {
  base_.checkpoint_every_s = every_s;
  next_s_ = (std::floor((t_now_s + eps_s_) / every_s_) + 1.0) * every_s_;
}

void CheckpointWriter::after_row(analysis::Simulation& sim, io::OpenFastOutWriter& out) {
  const double t = sim.time_s();
  if (t + eps_s_ < next_s_) return;
  const auto t0 = std::chrono::steady_clock::now();
  out.flush();  // the .out whole up to this row: its length is where a restart continues
  io::Checkpoint c;
  c.info = base_;
  c.info.out_bytes = out.bytes_written();
  c.info.out_fnv1a = out.fnv1a_written();
  c.info.time_s = t;
  c.info.steps = sim.steps_taken();
  StateArchive a;
  sim.save_state(a);
  c.state = a.bytes();
  bytes_ = io::write_checkpoint(path_, c);
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  last_t_ = t;
  ++n_;
  while (next_s_ <= t + eps_s_) next_s_ += every_s_;
}

}  // namespace fowt::apps
