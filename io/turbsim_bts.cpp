/// \file TurbSim .bts reader (format facts: TurbSim User's Guide v2 and InflowWind's reader).
#include "io/turbsim_bts.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/error.hpp"
#include "io/input_files.hpp"

namespace fowt::io {

namespace {

constexpr std::size_t kFixedHeader = 2 + 4 * 4 + 6 * 4 + 6 * 4 + 4;  // bytes before the description

/// Little-endian readers over a byte buffer (portable: no reinterpret of host memory).
std::uint32_t u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::int32_t i32(const unsigned char* p) {
  const std::uint32_t u = u32(p);
  std::int32_t v;
  std::memcpy(&v, &u, 4);
  return v;
}
std::int16_t i16(const unsigned char* p) {
  const std::uint16_t u = static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  std::int16_t v;
  std::memcpy(&v, &u, 2);
  return v;
}
double f32(const unsigned char* p) {
  const std::uint32_t u = u32(p);
  float v;
  std::memcpy(&v, &u, 4);
  return static_cast<double>(v);
}

/// True if `v` is finite in single precision (the field's velocities are stored as float).
bool fits_float(double v) { return std::isfinite(v) && std::abs(v) <= std::numeric_limits<float>::max(); }

/// A byte count of any size: a corrupt header's can exceed every integer type.
std::string bytes_text(double n) {
  if (n < 9.0e18) return std::to_string(static_cast<unsigned long long>(n));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", n);
  return buf;
}

}  // namespace

TurbSimFile read_turbsim_bts(const std::string& path) {
  const std::string w = path + ": TurbSim full-field file: ";
  note_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the TurbSim full-field (.bts) file");
  std::error_code ec;
  const auto size_u = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read the size of the TurbSim file: " + ec.message());
  const std::size_t size = static_cast<std::size_t>(size_u);
  if (size < kFixedHeader)
    throw InputError(w + "truncated: " + std::to_string(size) + " bytes, shorter than the " +
                     std::to_string(kFixedHeader) + "-byte header");
  std::vector<unsigned char> head(kFixedHeader);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(kFixedHeader));
  if (!in) throw InputError(w + "cannot read the header");

  TurbSimFile out;
  TurbSimHeader& h = out.header;
  const unsigned char* p = head.data();
  h.id = i16(p);
  h.nz = i32(p + 2);
  h.ny = i32(p + 6);
  h.n_tower = i32(p + 10);
  h.nt = i32(p + 14);
  h.dz_m = f32(p + 18);
  h.dy_m = f32(p + 22);
  h.dt_s = f32(p + 26);
  h.hub_speed_ms = f32(p + 30);
  h.hub_height_m = f32(p + 34);
  h.z_bottom_m = f32(p + 38);
  for (int c = 0; c < 3; ++c) {
    h.slope[c] = f32(p + 42 + 8 * c);
    h.offset[c] = f32(p + 46 + 8 * c);
  }
  const std::int32_t n_char = i32(p + 66);

  if (h.id != 7 && h.id != 8)
    throw InputError(w + "file ID " + std::to_string(h.id) +
                     ", expected 7 (not periodic) or 8 (periodic); is this a TurbSim .bts file?");
  if (h.nz < 1 || h.ny < 1 || h.nt < 1 || h.n_tower < 0)
    throw InputError(w + "grid of nz = " + std::to_string(h.nz) + ", ny = " + std::to_string(h.ny) +
                     " points, " + std::to_string(h.nt) + " time steps, " + std::to_string(h.n_tower) +
                     " tower points; expected nz, ny, nt >= 1 and tower points >= 0");
  if (!(h.dz_m > 0.0 && h.dy_m > 0.0 && h.dt_s > 0.0) || !std::isfinite(h.dz_m) || !std::isfinite(h.dy_m) ||
      !std::isfinite(h.dt_s))
    throw InputError(w + "dz = " + std::to_string(h.dz_m) + " m, dy = " + std::to_string(h.dy_m) +
                     " m, dt = " + std::to_string(h.dt_s) + " s; expected finite values > 0");
  if (!std::isfinite(h.hub_speed_ms) || !std::isfinite(h.hub_height_m) || !std::isfinite(h.z_bottom_m))
    throw InputError(w + "hub speed, hub height or grid bottom is not finite");
  for (int c = 0; c < 3; ++c)
    if (!(h.slope[c] != 0.0) || !std::isfinite(h.slope[c]) || !std::isfinite(h.offset[c]) ||
        !fits_float((32767.0 + std::abs(h.offset[c])) / std::abs(h.slope[c])))
      throw InputError(w + "scaling of component " + std::to_string(c + 1) +
                       ": slope must be finite and non-zero, offset finite, and the speeds they give finite in "
                       "single precision");
  if (n_char < 0) throw InputError(w + "description length " + std::to_string(n_char) + ", expected >= 0");
  h.header_bytes = kFixedHeader + static_cast<std::size_t>(n_char);

  // Expected size, computed in floating point first so that a corrupt header cannot overflow.
  const double values = static_cast<double>(h.nt) * (static_cast<double>(h.nz) * h.ny + h.n_tower) * 3.0;
  const double expected_d = static_cast<double>(h.header_bytes) + 2.0 * values;
  if (expected_d != static_cast<double>(size)) {
    const bool shorter = expected_d > static_cast<double>(size);
    throw InputError(w + (shorter ? "truncated: " : "longer than its header says: ") + std::to_string(size) +
                     " bytes, expected " + bytes_text(expected_d) + " (" +
                     std::to_string(h.header_bytes) + " of header + " + std::to_string(h.nt) + " steps x (" +
                     std::to_string(h.nz) + " x " + std::to_string(h.ny) + " grid + " + std::to_string(h.n_tower) +
                     " tower points) x 3 components x 2 bytes)");
  }

  h.description.resize(static_cast<std::size_t>(n_char));
  if (n_char > 0) in.read(h.description.data(), n_char);
  std::vector<unsigned char> raw(size - h.header_bytes);
  if (!raw.empty()) in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
  if (!in) throw InputError(w + "read error after the header (file changed while reading?)");

  aero::FullFieldData& f = out.field;
  f.ny = h.ny;
  f.nz = h.nz;
  f.nt = h.nt;
  f.n_tower = h.n_tower;
  f.dy_m = h.dy_m;
  f.dz_m = h.dz_m;
  f.dt_s = h.dt_s;
  f.z_bottom_m = h.z_bottom_m;
  f.hub_height_m = h.hub_height_m;
  f.mean_speed_ms = h.hub_speed_ms;
  f.periodic = h.id == 8;
  f.source = path;
  const std::size_t n_grid = static_cast<std::size_t>(h.nz) * h.ny * 3;
  const std::size_t n_twr = static_cast<std::size_t>(h.n_tower) * 3;
  f.grid.resize(n_grid * h.nt);
  f.tower.resize(n_twr * h.nt);
  const unsigned char* q = raw.data();
  for (int it = 0; it < h.nt; ++it) {
    // Grid: component fastest, then y, then z, exactly our storage order within a time step.
    float* gdst = f.grid.data() + n_grid * it;
    for (std::size_t i = 0; i < n_grid; ++i, q += 2) {
      const int c = static_cast<int>(i % 3);
      gdst[i] = static_cast<float>((i16(q) - h.offset[c]) / h.slope[c]);
    }
    float* tdst = f.tower.data() + n_twr * it;
    for (std::size_t i = 0; i < n_twr; ++i, q += 2) {
      const int c = static_cast<int>(i % 3);
      tdst[i] = static_cast<float>((i16(q) - h.offset[c]) / h.slope[c]);
    }
  }
  return out;
}

}  // namespace fowt::io
