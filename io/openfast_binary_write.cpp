// Writing OpenFAST binary output (.outb): the layout in io/openfast_binary.hpp, the int16 scaling
// of the NWTC Library's WrBinFAST (per channel over its range, float32 scale and offset).
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "core/format.hpp"
#include "io/openfast_binary.hpp"
#include "io/output_file.hpp"

namespace fowt::io {

namespace {

/// Bytes in little-endian order.
class ByteSink {
 public:
  template <class T>
  void put(T v) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    bytes.insert(bytes.end(), raw, raw + sizeof(T));
  }
  void text(const std::string& s, std::size_t width) {  // padded with blanks, as Fortran's CHARACTER
    for (std::size_t i = 0; i < width; ++i) bytes.push_back(i < s.size() ? static_cast<unsigned char>(s[i]) : ' ');
  }
  std::vector<unsigned char> bytes;
};

constexpr float kIntMin = -32768.0f, kIntMax = 32767.0f, kIntRng = 65535.0f;  // WrBinFAST's IntMin, IntMax, IntRng
constexpr double kInt32Min = -2147483648.0, kInt32Max = 2147483647.0, kInt32Rng = 4294967295.0;

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += (s.empty() ? "" : " ") + l;
  return s;
}

}  // namespace

OpenFastBinaryWriter::OpenFastBinaryWriter(const std::string& path, std::vector<std::string> title_lines,
                                           Compression compression, std::string shown_path)
    : description_(join(title_lines)), path_(shown_path.empty() ? path : std::move(shown_path)), compression_(compression) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("cannot write " + path_ + ": it is a folder");
  errno = 0;
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw InputError("cannot write " + path_ + ": " + os_error());
}

OpenFastBinaryWriter::~OpenFastBinaryWriter() {
  if (f_) std::fclose(f_);
}

void OpenFastBinaryWriter::fail(const std::string& why) {
  if (f_) std::fclose(f_);
  f_ = nullptr;
  throw OutputError("cannot write " + path_ + ": " + why);
}

void OpenFastBinaryWriter::begin(const std::vector<coupling::ChannelInfo>& channels) {
  if (channels.empty()) throw std::logic_error("OpenFastBinaryWriter: no channels (Time first)");
  channels_ = channels;
  times_.clear();
  values_.clear();
  rows_written_ = static_cast<std::size_t>(-1);
}

void OpenFastBinaryWriter::row(const std::vector<double>& values) {
  if (!f_) throw OutputError("cannot write " + path_ + ": the file is closed after a failed write");
  if (values.size() != channels_.size()) throw std::logic_error("OpenFastBinaryWriter: a row of the wrong length");
  times_.push_back(values[0]);
  values_.insert(values_.end(), values.begin() + 1, values.end());
}

void OpenFastBinaryWriter::flush() {
  if (!f_) return;
  if (rows_written_ != times_.size()) write_file();
}

void OpenFastBinaryWriter::close() {
  if (!f_) return;
  flush();
  std::FILE* f = f_;
  f_ = nullptr;
  errno = 0;
  if (std::fclose(f) != 0) throw OutputError("cannot write " + path_ + ": " + os_error());
}

namespace {

/// A channel's int16 scaling, as WrBinFAST: its range [lo, hi] to 65535 steps, float32 scale and
/// offset. `constant` when the range or the values are beyond float32's (written as a constant).
struct Int16Scale {
  float scl = 1.0f, off = 0.0f;
  bool constant = false;
};

Int16Scale int16_scale(double lo, double hi) {
  Int16Scale s;
  s.scl = hi == lo ? kIntRng / std::sqrt(FLT_EPSILON) : kIntRng / static_cast<float>(hi - lo);
  s.off = kIntMin - s.scl * static_cast<float>(lo);
  if (hi > lo && std::isfinite(s.off)) {
    // A channel far from zero against its range (a mooring tension of 1e6 N varying by 1e3 N):
    // the float32 offset's rounding can put its ends outside the 16 bits, where they would be
    // clipped. Then the scale is narrowed by that rounding, so that every value fits.
    const auto p = [&](double x) { return static_cast<double>(s.scl) * x + static_cast<double>(s.off); };
    if (p(hi) > kIntMax + 0.5 || p(lo) < kIntMin - 0.5) {
      const float a = std::abs(s.off);
      const double margin = static_cast<double>(std::nextafter(a, static_cast<float>(INFINITY)) - a) + 1.0;  // float32 steps
      if (2.0 * margin < kIntRng) {
        s.scl = static_cast<float>((kIntRng - 2.0 * margin) / (hi - lo));
        s.off = static_cast<float>(kIntMin + margin - static_cast<double>(s.scl) * lo);
      }
    }
  }
  if (!std::isfinite(s.scl) || !std::isfinite(s.off)) {
    s.scl = kIntRng / std::sqrt(FLT_EPSILON);
    s.off = std::isfinite(static_cast<float>(lo)) ? kIntMin - s.scl * static_cast<float>(lo) : 0.0f;
    if (!std::isfinite(s.off)) s.off = 0.0f;
    s.constant = true;
  }
  return s;
}

/// One value packed with the stored float32 scale and offset (in double, so that the readers'
/// (p - ColOff) / ColScl is off by at most half a step); NaN as the lowest value.
std::int16_t pack_int16(double x, float scl, float off) {
  const double p = std::isnan(x) ? kIntMin : std::clamp(static_cast<double>(scl) * x + static_cast<double>(off),
                                                         static_cast<double>(kIntMin), static_cast<double>(kIntMax));
  return static_cast<std::int16_t>(std::lround(p));
}

}  // namespace

OpenFastBinaryWriter::Layout OpenFastBinaryWriter::layout() {
  Layout l;
  const std::size_t nt = times_.size();
  // The names' width (FileID 4 beyond OpenFAST's 10 characters).
  std::string longest;
  for (const auto& c : channels_) {
    const std::size_t w = std::max(c.name.size(), c.unit.size() + 2);
    if (w > l.width) {
      l.width = w;
      longest = c.name.size() >= c.unit.size() + 2 ? c.name : "(" + c.unit + ")";
    }
  }
  if (l.width > 32767) fail("a channel name of " + std::to_string(l.width) + " characters (at most 32767)");
  // The time grid: uniform, or the time stored (FileID 1).
  l.t0 = nt ? times_[0] : 0.0;
  l.dt = nt >= 2 ? times_[1] - times_[0] : 0.0;
  bool uniform = nt < 2 || l.dt > 0.0;
  for (std::size_t i = 2; uniform && i < nt; ++i)
    uniform = std::abs(times_[i] - (l.t0 + l.dt * static_cast<double>(i))) <= 1e-6 * l.dt;
  l.id = compression_ == Compression::lossless ? OutbFileId::no_compress_without_time : OutbFileId::without_time;
  if (l.width > 10) {
    l.id = OutbFileId::chan_len_in;
    notes_.push_back("the channel name or unit '" + longest + "' is longer than OpenFAST's 10 characters: " + path_ +
                     " is FileID 4 (ChanLen " + std::to_string(l.width) +
                     "), OpenFAST's layout for longer names, whose values are int16-compressed (4 to 5 digits); "
                     "outputs.format: text keeps every digit");
  } else if (!uniform) {
    l.id = OutbFileId::with_time;
  }
  if (!uniform)
    notes_.push_back(std::string("the rows are not on one time grid (the last at t = ") + format_number(times_.back()) +
                     " s, a run ended between decimated outputs): " + path_ +
                     (l.id == OutbFileId::with_time
                          ? " is FileID 1, the time stored, the values int16-compressed (4 to 5 digits)"
                          : " has no time channel (FileID 4): its last row is read back at the grid's next time"));
  l.compressed = l.id != OutbFileId::no_compress_without_time;
  l.with_time = l.id == OutbFileId::with_time;
  return l;
}

void OpenFastBinaryWriter::scale(Layout& l) {
  const std::size_t nc = channels_.size() - 1, nt = times_.size();
  l.scl.assign(nc, 1.0f);
  l.off.assign(nc, 0.0f);
  if (l.compressed)
    for (std::size_t k = 0; k < nc; ++k) {
      double lo = INFINITY, hi = -INFINITY;
      for (std::size_t i = 0; i < nt; ++i) {
        const double x = values_[i * nc + k];
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
      }
      if (!(lo <= hi)) lo = hi = 0.0;
      const Int16Scale s = int16_scale(lo, hi);
      l.scl[k] = s.scl;
      l.off[k] = s.off;
      if (s.constant)
        notes_.push_back("channel " + channels_[k + 1].name + " (from " + format_number(lo) + " to " + format_number(hi) +
                         ") is beyond the float32 scale and offset of int16 compression: written as a constant");
    }
  // The time's int32 scaling (FileID 1), as WrBinFAST.
  if (l.with_time) {
    const auto [lo, hi] = std::minmax_element(times_.begin(), times_.end());
    l.t_scl = *hi == *lo ? 1.0 : kInt32Rng / (*hi - *lo);
    l.t_off = kInt32Min - l.t_scl * *lo;
  }
}

std::vector<unsigned char> OpenFastBinaryWriter::header(const Layout& l) const {
  const std::size_t nc = channels_.size() - 1, nt = times_.size();
  ByteSink h;
  h.put(static_cast<std::int16_t>(l.id));
  if (l.id == OutbFileId::chan_len_in) h.put(static_cast<std::int16_t>(l.width));
  h.put(static_cast<std::int32_t>(nc));
  h.put(static_cast<std::int32_t>(nt));
  h.put(l.with_time ? l.t_scl : l.t0);
  h.put(l.with_time ? l.t_off : l.dt);
  if (l.compressed) {
    for (float s : l.scl) h.put(s);
    for (float o : l.off) h.put(o);
  }
  h.put(static_cast<std::int32_t>(description_.size()));
  h.text(description_, description_.size());
  for (const auto& c : channels_) h.text(c.name, l.width);
  for (const auto& c : channels_) h.text("(" + c.unit + ")", l.width);
  if (l.with_time)
    for (double t : times_)
      h.put(static_cast<std::int32_t>(std::llround(std::clamp(l.t_scl * t + l.t_off, kInt32Min, kInt32Max))));
  return std::move(h.bytes);
}

void OpenFastBinaryWriter::write_file() {
  const std::size_t nc = channels_.size() - 1, nt = times_.size();
  notes_.clear();
  Layout l = layout();
  scale(l);
  ByteSink h;
  h.bytes = header(l);

  errno = 0;
  if (rows_written_ != static_cast<std::size_t>(-1) && std::fseek(f_, 0, SEEK_SET) != 0) fail(os_error());
  std::size_t total = 0;
  auto write = [&](ByteSink& b) {
    errno = 0;
    if (!b.bytes.empty() && std::fwrite(b.bytes.data(), 1, b.bytes.size(), f_) != b.bytes.size()) fail(os_error());
    total += b.bytes.size();
    b.bytes.clear();
  };
  write(h);
  ByteSink d;
  for (std::size_t i = 0; i < nt; ++i) {
    for (std::size_t k = 0; k < nc; ++k) {
      const double x = values_[i * nc + k];
      if (l.compressed) d.put(pack_int16(x, l.scl[k], l.off[k]));
      else d.put(x);
    }
    if (d.bytes.size() >= (1u << 16)) write(d);
  }
  write(d);
  errno = 0;
  if (std::fflush(f_) != 0 || std::ferror(f_)) fail(os_error());
  // A rewrite shorter than the file before (a layout with int16 values after one with float64).
  const long end = std::ftell(f_);
  if (end >= 0 && rows_written_ != static_cast<std::size_t>(-1) && static_cast<std::size_t>(end) == total)
    if (::ftruncate(::fileno(f_), static_cast<off_t>(total)) != 0 && errno != EINVAL) fail(os_error());
  rows_written_ = nt;
  file_id_ = static_cast<int>(l.id);
}

}  // namespace fowt::io
