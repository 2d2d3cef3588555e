// Reading OpenFAST binary output (.outb): the layout in io/openfast_binary.hpp. Every count is
// checked against the bytes the file has before anything is allocated for it.
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "io/bounded_input.hpp"
#include "io/openfast_binary.hpp"

namespace fowt::io {

namespace {

/// Reads little-endian values from a file's bytes; an InputError naming the file, the byte offset
/// and what was expected when the bytes run out.
class ByteCursor {
 public:
  ByteCursor(const std::string& path, const std::vector<unsigned char>& bytes) : path_(path), b_(bytes) {}

  std::size_t pos() const { return pos_; }
  std::size_t left() const { return b_.size() - pos_; }

  [[noreturn]] void fail_at(std::size_t offset, const std::string& what) const {
    throw InputError(path_ + ": byte " + std::to_string(offset) + ": " + what);
  }

  /// InputError unless `n` more bytes are there for `what`.
  void need(unsigned __int128 n, const std::string& what) const {
    if (n > left())
      fail_at(pos_, "expected " + what + " (" + count_text(n) + " bytes), but the file ends at byte " +
                        std::to_string(b_.size()) + " (truncated?)");
  }

  template <class T>
  T take(const std::string& what) {
    need(sizeof(T), what);
    T v;
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, b_.data() + pos_, sizeof(T));
    if constexpr (std::endian::native == std::endian::big)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    std::memcpy(&v, raw, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

  /// `n` bytes as text, trailing and leading blanks (and NULs) removed.
  std::string text(std::size_t n, const std::string& what) {
    need(n, what);
    std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n);
    pos_ += n;
    const auto blank = [](char c) { return c == ' ' || c == '\0' || c == '\t' || c == '\r' || c == '\n'; };
    std::size_t a = 0, e = s.size();
    while (a < e && blank(s[a])) ++a;
    while (e > a && blank(s[e - 1])) --e;
    return s.substr(a, e - a);
  }

  static std::string count_text(unsigned __int128 n) {
    if (n == 0) return "0";
    std::string s;
    while (n > 0) {
      s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(n % 10)));
      n /= 10;
    }
    return s;
  }

 private:
  const std::string& path_;
  const std::vector<unsigned char>& b_;
  std::size_t pos_ = 0;
};

}  // namespace

OutTable parse_openfast_binary(const std::string& path, const std::vector<unsigned char>& bytes, int* file_id_out) {
  ByteCursor c(path, bytes);
  const int fid = c.take<std::int16_t>("the FileID (int16)");
  if (fid < 1 || fid > 4)
    c.fail_at(0, "FileID " + std::to_string(fid) +
                     "; expected 1, 2, 3 or 4 (OpenFAST binary output: WithTime, WithoutTime, NoCompressWithoutTime, "
                     "ChanLen_In)");
  const bool with_time = fid == static_cast<int>(OutbFileId::with_time);
  const bool compressed = fid != static_cast<int>(OutbFileId::no_compress_without_time);
  std::size_t len_name = 10;
  if (fid == static_cast<int>(OutbFileId::chan_len_in)) {
    const std::size_t at = c.pos();
    const int n = c.take<std::int16_t>("the channel-name length ChanLen (int16, FileID 4)");
    if (n < 1) c.fail_at(at, "ChanLen " + std::to_string(n) + "; expected a name length of at least 1 character");
    len_name = static_cast<std::size_t>(n);
  }
  std::size_t at = c.pos();
  const std::int32_t nchan = c.take<std::int32_t>("the number of channels NumOutChans (int32)");
  // At least one channel: with none, the rows (their times implied by TimeOut1 and TimeIncrement)
  // would need no bytes, and any NT would pass the size check below (the fuzzer's out-of-memory).
  if (nchan < 1) c.fail_at(at, "NumOutChans " + std::to_string(nchan) + "; expected a count of channels >= 1");
  at = c.pos();
  const std::int32_t nt = c.take<std::int32_t>("the number of rows NT (int32)");
  if (nt < 0) c.fail_at(at, "NT " + std::to_string(nt) + "; expected a count of rows >= 0");
  at = c.pos();
  const double ta = c.take<double>(with_time ? "the time scale TimeScl (float64)" : "the first time TimeOut1 (float64)");
  const double tb = c.take<double>(with_time ? "the time offset TimeOff (float64)" : "the time step TimeIncrement (float64)");
  if (with_time) {
    if (!std::isfinite(ta) || ta == 0.0 || !std::isfinite(tb))
      c.fail_at(at, "TimeScl " + format_number(ta) + ", TimeOff " + format_number(tb) +
                        "; expected finite numbers, the scale not zero");
  } else if (!std::isfinite(ta) || !std::isfinite(tb) || (nt > 1 && !(tb > 0.0))) {
    c.fail_at(at, "TimeOut1 " + format_number(ta) + ", TimeIncrement " + format_number(tb) +
                      "; expected finite numbers, the time step > 0");
  }

  // What the counts need after this point (the description aside), checked before any allocation.
  using u128 = unsigned __int128;
  const u128 n = static_cast<u128>(nchan), rows = static_cast<u128>(nt);
  const u128 need = (compressed ? 8 * n : 0) + 4 + 2 * (n + 1) * len_name + (with_time ? 4 * rows : 0) +
                    rows * n * (compressed ? 2 : 8);
  if (need > c.left())
    c.fail_at(c.pos(), "NumOutChans " + std::to_string(nchan) + " and NT " + std::to_string(nt) + " need " +
                           ByteCursor::count_text(need) + " bytes from here (scales, names, units, data), the file has " +
                           std::to_string(c.left()) + " (truncated, or not an OpenFAST binary output)");

  std::vector<double> scl(static_cast<std::size_t>(nchan), 1.0), off(static_cast<std::size_t>(nchan), 0.0);
  if (compressed) {
    for (auto& s : scl) s = c.take<float>("a channel scale ColScl (float32)");
    for (auto& o : off) o = c.take<float>("a channel offset ColOff (float32)");
  }
  at = c.pos();
  const std::int32_t len_desc = c.take<std::int32_t>("the description length LenDesc (int32)");
  if (len_desc < 0) c.fail_at(at, "LenDesc " + std::to_string(len_desc) + "; expected a length >= 0");
  OutTable t;
  t.title.push_back(c.text(static_cast<std::size_t>(len_desc), "the description (LenDesc bytes)"));
  const std::size_t nc = static_cast<std::size_t>(nchan) + 1;
  for (std::size_t k = 0; k < nc; ++k)
    t.names.push_back(c.text(len_name, "the name of channel " + std::to_string(k + 1) + " (" + std::to_string(len_name) + " bytes)"));
  for (std::size_t k = 0; k < nc; ++k) {
    std::string u = c.text(len_name, "the unit of channel " + std::to_string(k + 1) + " (" + std::to_string(len_name) + " bytes)");
    if (u.size() >= 2 && u.front() == '(' && u.back() == ')') u = u.substr(1, u.size() - 2);
    t.units.push_back(u);
  }
  const std::size_t nrow = static_cast<std::size_t>(nt);
  t.columns.assign(nc, std::vector<double>(nrow));
  std::vector<double>& time = t.columns[0];
  if (with_time) {
    for (std::size_t i = 0; i < nrow; ++i) time[i] = (static_cast<double>(c.take<std::int32_t>("a packed time (int32)")) - tb) / ta;
  } else {
    for (std::size_t i = 0; i < nrow; ++i) time[i] = ta + tb * static_cast<double>(i);
  }
  for (std::size_t i = 0; i < nrow; ++i)
    for (std::size_t k = 1; k < nc; ++k) {
      if (compressed)
        t.columns[k][i] = (static_cast<double>(c.take<std::int16_t>("a packed value (int16)")) - off[k - 1]) / scl[k - 1];
      else
        t.columns[k][i] = c.take<double>("a value (float64)");
    }
  if (c.left() != 0)
    c.fail_at(c.pos(), std::to_string(c.left()) + " bytes after the end of the data (NT " + std::to_string(nt) +
                           " rows of NumOutChans " + std::to_string(nchan) +
                           " values end here); expected the end of the file (a wrong NT, or not an OpenFAST binary output)");
  if (file_id_out) *file_id_out = fid;
  return t;
}

OutTable read_openfast_binary(const std::string& path, int* file_id) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not an output file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  // The FileID first: a file that is not an .outb (a device such as /dev/zero) is said at once. A
  // file that is not a regular one (a pipe) is read to a bound.
  std::vector<unsigned char> bytes(2);
  in.read(reinterpret_cast<char*>(bytes.data()), 2);
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (bytes.size() == 2) {
    std::int16_t fid = 0;
    std::memcpy(&fid, bytes.data(), 2);
    if (std::endian::native == std::endian::big) fid = static_cast<std::int16_t>((fid << 8) | ((fid >> 8) & 0xff));
    if (fid < 1 || fid > 4) return parse_openfast_binary(path, bytes, file_id);  // its message
  }
  if (std::filesystem::is_regular_file(path, ec)) {
    bytes.insert(bytes.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } else {
    const std::string rest = read_bounded(in, path, "OpenFAST binary output", std::size_t{1} << 30);
    bytes.insert(bytes.end(), rest.begin(), rest.end());
  }
  if (in.bad()) throw InputError(path + ": cannot read");
  return parse_openfast_binary(path, bytes, file_id);
}

}  // namespace fowt::io
