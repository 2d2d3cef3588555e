#pragma once
/// \file OpenFAST binary time series (.outb), read and written in OpenFAST's own layout (NWTC
/// Library WrBinFAST; OpenFAST's ReadFASTbinary.m and openfast_toolbox's FASTOutputFile read it).
/// Little-endian, no record markers:
///
///   int16 FileID: 1 WithTime, 2 WithoutTime, 3 NoCompressWithoutTime, 4 ChanLen_In
///   int16 ChanLen (FileID 4 only; 10 for the others)
///   int32 NumOutChans (the channels after Time), int32 NT (rows)
///   FileID 1: float64 TimeScl, TimeOff     FileIDs 2-4: float64 TimeOut1, TimeIncrement
///   FileIDs 1, 2, 4: float32 ColScl[NumOutChans], float32 ColOff[NumOutChans]
///   int32 LenDesc, LenDesc bytes of description
///   NumOutChans + 1 names, then NumOutChans + 1 units "(unit)", ChanLen bytes each, space-padded
///   FileID 1: int32 time[NT], t = (p - TimeOff) / TimeScl
///   NT rows of NumOutChans values: float64 (FileID 3) or int16 p, x = (p - ColOff) / ColScl
///   FileIDs 2-4: t_i = TimeOut1 + TimeIncrement i
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "io/openfast_out.hpp"
#include "io/time_series_writer.hpp"

namespace fowt::io {

/// OpenFAST's FileFmtID values.
enum class OutbFileId : std::int16_t { with_time = 1, without_time = 2, no_compress_without_time = 3, chan_len_in = 4 };

/// Reads an .outb of any of the four FileIDs into the table a text .out gives (Time first, the
/// units without their parentheses, title = {the description string}). `file_id`, if given, gets
/// the file's FileID. A truncated or inconsistent file (unknown FileID, negative or absurd counts
/// for the file's size, bytes after the data) is an InputError naming the file, the byte offset and
/// what was expected there; nothing is allocated beyond what the file's size can hold.
OutTable read_openfast_binary(const std::string& path, int* file_id = nullptr);

/// The same from bytes in memory (`path` names them in messages).
OutTable parse_openfast_binary(const std::string& path, const std::vector<unsigned char>& bytes, int* file_id = nullptr);

/// Writes a run as an .outb that OpenFAST's readers load. Like OpenFAST's own writer it keeps the
/// rows in memory and writes the file whole (at flush() and close(); the header needs the row
/// count, the time grid and, compressed, each channel's range). The layout:
///  - `lossless`: FileID 3, float64 values, bit for bit; `int16`: FileID 2, each channel scaled to
///    16-bit integers over its range as WrBinFAST does (error up to range / 65535 / 2; a channel
///    far from zero against its range gets a scale narrowed by its float32 offset's rounding, so
///    that its ends are not clipped);
///  - a channel name or "(unit)" longer than 10 characters: FileID 4 with ChanLen the longest
///    (OpenFAST's only layout for longer names; it is int16-compressed, said in notes());
///  - rows not on one uniform time grid (a run ended between decimated outputs): FileID 1, the time
///    stored (int32-scaled) and the values int16-compressed, said in notes().
/// Checked writes: OutputError naming `shown_path` (default `path`) and the OS error.
class OpenFastBinaryWriter final : public TimeSeriesWriter {
 public:
  enum class Compression { lossless, int16 };
  OpenFastBinaryWriter(const std::string& path, std::vector<std::string> title_lines, Compression compression,
                       std::string shown_path = "");
  ~OpenFastBinaryWriter() override;
  OpenFastBinaryWriter(const OpenFastBinaryWriter&) = delete;
  OpenFastBinaryWriter& operator=(const OpenFastBinaryWriter&) = delete;

  void begin(const std::vector<coupling::ChannelInfo>& channels) override;
  void row(const std::vector<double>& values) override;
  void flush() override;
  void close() override;
  std::vector<std::string> notes() const override { return notes_; }
  /// The FileID of the file as last written (0 before).
  int file_id() const { return file_id_; }

 private:
  /// What the file is: its FileID, name width and time grid; each channel's int16 scale and offset.
  struct Layout {
    OutbFileId id = OutbFileId::without_time;
    std::size_t width = 10;
    double t0 = 0.0, dt = 0.0, t_scl = 1.0, t_off = 0.0;
    bool compressed = true, with_time = false;
    std::vector<float> scl, off;
  };
  void write_file();  ///< the whole file from the rows so far (the header depends on every row)
  Layout layout();    ///< FileID, width, time grid (and their notes)
  void scale(Layout& l);  ///< the int16 scales and offsets (and the time's int32 ones)
  std::vector<unsigned char> header(const Layout& l) const;
  void fail(const std::string& why);

  std::FILE* f_ = nullptr;
  std::string description_, path_;
  Compression compression_;
  std::vector<coupling::ChannelInfo> channels_;
  std::vector<double> times_, values_;  ///< values_: row by row, the channels after Time
  std::size_t rows_written_ = static_cast<std::size_t>(-1);
  int file_id_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace fowt::io
