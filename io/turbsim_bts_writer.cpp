/// \file TurbSim .bts writer (format and scaling: TurbSim's WrBinTURBSIM; layout: io/turbsim_bts.hpp).
#include "io/turbsim_bts_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/error.hpp"
#include "io/output_file.hpp"

namespace fowt::io {

namespace {

/// Little-endian appenders (portable: bytes, not host memory).
void put_u32(std::vector<unsigned char>& b, std::uint32_t u) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<unsigned char>((u >> (8 * i)) & 0xffu));
}
void put_i32(std::vector<unsigned char>& b, std::int32_t v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  put_u32(b, u);
}
void put_f32(std::vector<unsigned char>& b, float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  put_u32(b, u);
}
void put_i16(std::vector<unsigned char>& b, std::int16_t v) {
  std::uint16_t u;
  std::memcpy(&u, &v, 2);
  b.push_back(static_cast<unsigned char>(u & 0xffu));
  b.push_back(static_cast<unsigned char>(u >> 8));
}

}  // namespace

std::int16_t BtsScale::quantise(float v) const {
  const float x = std::clamp(static_cast<float>(slope * v + offset), -32768.0f, 32767.0f);
  return static_cast<std::int16_t>(std::lround(x));
}

BtsScale bts_scale(const aero::FullFieldData& f, int c) {
  float lo = f.grid[c], hi = f.grid[c];
  for (std::size_t i = c; i < f.grid.size(); i += 3) lo = std::min(lo, f.grid[i]), hi = std::max(hi, f.grid[i]);
  for (std::size_t i = c; i < f.tower.size(); i += 3) lo = std::min(lo, f.tower[i]), hi = std::max(hi, f.tower[i]);
  BtsScale s;
  s.slope = hi == lo ? 1.0f : 65535.0f / (hi - lo);
  s.offset = -32768.0f - s.slope * lo;
  return s;
}

void write_turbsim_bts(const std::string& path, const aero::FullFieldData& f, const std::string& description) {
  f.validate();
  const BtsScale sc[3] = {bts_scale(f, 0), bts_scale(f, 1), bts_scale(f, 2)};
  std::string desc = description.substr(0, 200);
  for (char& ch : desc)
    if (static_cast<unsigned char>(ch) > 127) ch = '?';

  std::vector<unsigned char> head;
  put_i16(head, f.periodic ? 8 : 7);
  put_i32(head, f.nz);
  put_i32(head, f.ny);
  put_i32(head, f.n_tower);
  put_i32(head, f.nt);
  for (double v : {f.dz_m, f.dy_m, f.dt_s, f.mean_speed_ms, f.hub_height_m, f.z_bottom_m}) put_f32(head, static_cast<float>(v));
  for (const BtsScale& s : sc) {
    put_f32(head, s.slope);
    put_f32(head, s.offset);
  }
  put_i32(head, static_cast<std::int32_t>(desc.size()));
  head.insert(head.end(), desc.begin(), desc.end());

  StagedOutput staged(path, "turbulence");
  std::ofstream out = open_output(staged.write_path(), "turbulence");
  out.write(reinterpret_cast<const char*>(head.data()), static_cast<std::streamsize>(head.size()));
  const std::size_t n_grid = static_cast<std::size_t>(f.nz) * f.ny * 3, n_twr = static_cast<std::size_t>(f.n_tower) * 3;
  std::vector<unsigned char> step;
  step.reserve(2 * (n_grid + n_twr));
  for (int it = 0; it < f.nt; ++it) {
    step.clear();
    const float* g = f.grid.data() + n_grid * it;
    for (std::size_t i = 0; i < n_grid; ++i) put_i16(step, sc[i % 3].quantise(g[i]));
    const float* t = f.tower.data() + n_twr * it;
    for (std::size_t i = 0; i < n_twr; ++i) put_i16(step, sc[i % 3].quantise(t[i]));
    out.write(reinterpret_cast<const char*>(step.data()), static_cast<std::streamsize>(step.size()));
    if (!out) check_written(out, path);
  }
  close_output(out, path);
  staged.commit();
}

}  // namespace fowt::io
