// OpenFAST binary output (.outb; io/openfast_binary.hpp). The reader on OpenFAST's own files (the
// r-test baselines in data/openfast_r_test/, FileIDs 3 and 4), checked against their decks' .fst
// (DT_Out, TMax) and against numbers from an independent reader (tests/io/outb_reference.py,
// Debian's /usr/bin/python3 + numpy 1.24.2, `summary FILE CHANNEL...`, run once; quoted below);
// FileIDs 1 and 2 on files laid out here byte by byte with values known by construction; bad files;
// the writer round trip, read back by the C++ reader and by the Python one at test time.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/openfast_binary.hpp"
#include "io/output_table.hpp"
#include "io/wave_elevation_file.hpp"

namespace fs = std::filesystem;
using namespace fowt;

namespace {

const std::string kRt = std::string(FOWT_REFERENCE_DIR) + "/openfast_r_test/";
std::string baseline(const std::string& c) { return kRt + c + "/" + c + ".outb"; }

/// The number before `key` on its line of an OpenFAST .fst ("      0.05   DT_Out   - ...").
double fst_value(const std::string& c, const std::string& key) {
  std::ifstream in(kRt + c + "/" + c + ".fst");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    std::string v, k;
    if (is >> v >> k && k == key) return std::stod(v);
  }
  ADD_FAILURE() << key << " not in " << c << ".fst";
  return NAN;
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Bytes of a hand-made .outb, little-endian.
struct Bytes {
  std::vector<unsigned char> b;
  template <class T>
  Bytes& put(T v) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));  // the test machines are little-endian (x86-64, aarch64)
    b.insert(b.end(), raw, raw + sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& s, std::size_t w) {
    for (std::size_t i = 0; i < w; ++i) b.push_back(i < s.size() ? static_cast<unsigned char>(s[i]) : ' ');
    return *this;
  }
};

/// FileID 1: Time, Surge (m), Pitch (deg); 3 rows. Time packed with TimeScl 100, TimeOff 0:
/// 0, 5, 10 -> 0, 0.05, 0.1 s. Surge: ColScl 2, ColOff 10, packed 12, 14, 6 -> 1, 2, -2.
/// Pitch: ColScl 0.5, ColOff -4, packed 0, 1, -8 -> 8, 10, -8.
Bytes file_id_1() {
  Bytes f;
  f.put<std::int16_t>(1).put<std::int32_t>(2).put<std::int32_t>(3).put(100.0).put(0.0);
  f.put(2.0f).put(0.5f).put(10.0f).put(-4.0f);
  const std::string desc = "hand-made FileID 1";
  f.put<std::int32_t>(static_cast<std::int32_t>(desc.size())).text(desc, desc.size());
  f.text("Time", 10).text("Surge", 10).text("Pitch", 10).text("(s)", 10).text("(m)", 10).text("(deg)", 10);
  f.put<std::int32_t>(0).put<std::int32_t>(5).put<std::int32_t>(10);
  for (std::int16_t p : {12, 0, 14, 1, 6, -8}) f.put(p);
  return f;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("fowt_outb_" + std::to_string(::getpid()) + "_" + name);
}

void write_bytes(const fs::path& p, const std::vector<unsigned char>& b) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

/// The InputError message of parsing `b` (empty if none).
std::string parse_error(const std::vector<unsigned char>& b) {
  try {
    io::parse_openfast_binary("bad.outb", b);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool python_has_numpy() { return std::system("/usr/bin/python3 -c 'import numpy' >/dev/null 2>&1") == 0; }

/// tests/io/outb_reference.py's `dump` of a file: header, names, units and every value (hex floats).
struct PyDump {
  int file_id = 0;
  std::size_t n_channels = 0, n_rows = 0;
  std::string desc, names, units;
  std::vector<std::vector<double>> rows;
};
PyDump python_dump(const fs::path& outb) {
  const fs::path out = outb.string() + ".dump";
  const std::string cmd = "/usr/bin/python3 " + std::string(FOWT_SOURCE_DIR) + "/tests/io/outb_reference.py dump " +
                          outb.string() + " " + out.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  PyDump d;
  std::ifstream in(out);
  in >> d.file_id >> d.n_channels >> d.n_rows;
  in.ignore(1);
  std::getline(in, d.desc);
  std::getline(in, d.names);
  std::getline(in, d.units);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream is(line);
    std::vector<double> r;
    std::string h;
    while (is >> h) r.push_back(std::strtod(h.c_str(), nullptr));  // hex floats: exact
    d.rows.push_back(r);
  }
  fs::remove(out);
  return d;
}

/// Awkward values for a round trip: sines, thirds, a tiny, a huge, negative zero.
std::vector<std::vector<double>> synthetic_rows(std::size_t n) {
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.025 * static_cast<double>(i);
    rows.push_back({t, 2.0 * std::sin(0.7 * t) + 1.0 / 3.0, 1e-300 * static_cast<double>(i), -0.0 + 1.0 / (1.0 + t),
                    1e6 * std::cos(t) - 5e5});
  }
  return rows;
}
const std::vector<coupling::ChannelInfo> kSyntheticChannels = {
    {"Time", "s"}, {"PtfmSurge", "m"}, {"Tiny", "-"}, {"PtfmPitch", "deg"}, {"FAIRTEN1", "N"}};

}  // namespace

// ---- OpenFAST's own files -------------------------------------------------------------------------

// 5MW_OC4Semi_Linear (FileID 3, float64): 15 channels after Time; DT_Out 0.05, TMax 5 (the .fst).
TEST(OpenFastBinary, ReadsTheOc4SemiLinearBaselineFileId3) {
  int id = 0;
  const io::OutTable t = io::read_openfast_binary(baseline("5MW_OC4Semi_Linear"), &id);
  EXPECT_EQ(id, 3);
  const std::vector<std::string> names = {"Time",     "PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch",
                                          "PtfmYaw",  "YawBrMzp",  "TTDspFA",  "Wave1Elev", "T[1]",     "T_a[1]",
                                          "T[2]",     "T_a[2]",    "T[3]",     "T_a[3]"};
  const std::vector<std::string> units = {"s", "m", "m", "m", "deg", "deg", "deg", "kN-m",
                                          "m", "m", "[N]", "[N]", "[N]", "[N]", "[N]", "[N]"};  // MAP++ writes [N]
  EXPECT_EQ(t.names, names);
  EXPECT_EQ(t.units, units);
  const double dt = fst_value("5MW_OC4Semi_Linear", "DT_Out"), tmax = fst_value("5MW_OC4Semi_Linear", "TMax");
  ASSERT_EQ(t.columns[0].size(), static_cast<std::size_t>(std::llround(tmax / dt)) + 1);  // 101 rows
  EXPECT_DOUBLE_EQ(t.columns[0][1] - t.columns[0][0], dt);
  EXPECT_DOUBLE_EQ(t.columns[0].back(), tmax);
  ASSERT_EQ(t.title.size(), 1u);
  EXPECT_EQ(t.title[0].rfind("Predictions were generated on 20-Feb-2024 at 11:13:50 using OpenFAST", 0), 0u) << t.title[0];
  // outb_reference.py summary: PtfmSurge mean -0.0032255464103964817, row 100 -0.00937599443062775;
  // PtfmPitch row 100 -0.05119120837355556; T[1] first 1107282.2618771356 (float64: exact).
  const auto& surge = t.columns[t.index("PtfmSurge")];
  EXPECT_EQ(surge[100], -0.00937599443062775);
  EXPECT_NEAR(mean(surge), -0.0032255464103964817, 1e-15);
  EXPECT_EQ(t.columns[t.index("PtfmPitch")][100], -0.05119120837355556);
  EXPECT_EQ(t.columns[t.index("T[1]")][0], 1107282.2618771356);
}

// 5MW_OC3Spar_Linear (FileID 3): 131 channels after Time; DT_Out 0.0125, TMax 2.
TEST(OpenFastBinary, ReadsTheOc3SparLinearBaselineFileId3) {
  int id = 0;
  const io::OutTable t = io::read_openfast_binary(baseline("5MW_OC3Spar_Linear"), &id);
  EXPECT_EQ(id, 3);
  ASSERT_EQ(t.names.size(), 132u);
  EXPECT_EQ(t.names[1], "BldPitch1");
  EXPECT_EQ(t.names[131], "T_a[3]");
  EXPECT_EQ(t.units[t.index("TwrBsMyt")], "kN-m");
  EXPECT_EQ(t.units[t.index("NcIMUTAxs")], "m/s^2");
  const double dt = fst_value("5MW_OC3Spar_Linear", "DT_Out"), tmax = fst_value("5MW_OC3Spar_Linear", "TMax");
  ASSERT_EQ(t.columns[0].size(), static_cast<std::size_t>(std::llround(tmax / dt)) + 1);  // 161
  EXPECT_DOUBLE_EQ(t.columns[0].back(), tmax);
  // outb_reference.py: PtfmSurge row 100 -0.0015383759494050834, last -0.0054360677793423235;
  // TwrBsMyt mean -858.1593374613642, first -273.3511745485144.
  const auto& surge = t.columns[t.index("PtfmSurge")];
  EXPECT_EQ(surge[100], -0.0015383759494050834);
  EXPECT_EQ(surge.back(), -0.0054360677793423235);
  EXPECT_EQ(t.columns[t.index("TwrBsMyt")][0], -273.3511745485144);
  EXPECT_NEAR(mean(t.columns[t.index("TwrBsMyt")]), -858.1593374613642, 1e-9);
}

// 5MW_OC4Semi_WSt_WavesWN (FileID 4, ChanLen 9, int16-compressed): 98 channels; DT_Out 0.0125, TMax 60.
TEST(OpenFastBinary, ReadsTheOc4SemiWavesBaselineFileId4) {
  int id = 0;
  const io::OutTable t = io::read_openfast_binary(baseline("5MW_OC4Semi_WSt_WavesWN"), &id);
  EXPECT_EQ(id, 4);
  ASSERT_EQ(t.names.size(), 99u);
  EXPECT_EQ(t.names[1], "ConvIter");
  EXPECT_EQ(t.names[98], "ANCHTEN3");
  EXPECT_EQ(t.names[t.index("B1N3Clrnc")].size(), 9u);  // the longest, hence ChanLen 9
  EXPECT_EQ(t.units[t.index("GenPwr")], "kW");
  EXPECT_EQ(t.units[t.index("RtArea")], "m^2");
  const double dt = fst_value("5MW_OC4Semi_WSt_WavesWN", "DT_Out"), tmax = fst_value("5MW_OC4Semi_WSt_WavesWN", "TMax");
  ASSERT_EQ(t.columns[0].size(), static_cast<std::size_t>(std::llround(tmax / dt)) + 1);  // 4801
  EXPECT_DOUBLE_EQ(t.columns[0][1], dt);
  EXPECT_DOUBLE_EQ(t.columns[0].back(), tmax);
  // outb_reference.py (the same (p - ColOff) / ColScl in float64, so to the last bit):
  // PtfmSurge first 5.000000423222417, row 100 5.003034081508744, mean 5.640112738638763;
  // GenPwr mean 1635.444339798527; FAIRTEN1 row 100 993864.0389187034; Wave1Elev last 0.2205952484115248.
  const auto& surge = t.columns[t.index("PtfmSurge")];
  EXPECT_DOUBLE_EQ(surge[0], 5.000000423222417);
  EXPECT_DOUBLE_EQ(surge[100], 5.003034081508744);
  EXPECT_NEAR(mean(surge), 5.640112738638763, 1e-12);
  EXPECT_NEAR(mean(t.columns[t.index("GenPwr")]), 1635.444339798527, 1e-9);
  EXPECT_DOUBLE_EQ(t.columns[t.index("FAIRTEN1")][100], 993864.0389187034);
  EXPECT_DOUBLE_EQ(t.columns[t.index("Wave1Elev")].back(), 0.2205952484115248);
}

// ---- FileIDs 1 and 2, laid out by hand ------------------------------------------------------------

TEST(OpenFastBinary, ReadsFileId1WithItsTimeChannel) {
  int id = 0;
  const io::OutTable t = io::parse_openfast_binary("f1.outb", file_id_1().b, &id);
  EXPECT_EQ(id, 1);
  EXPECT_EQ(t.names, (std::vector<std::string>{"Time", "Surge", "Pitch"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "m", "deg"}));
  EXPECT_EQ(t.title, (std::vector<std::string>{"hand-made FileID 1"}));
  EXPECT_EQ(t.columns[0], (std::vector<double>{0.0, 0.05, 0.1}));
  EXPECT_EQ(t.columns[1], (std::vector<double>{1.0, 2.0, -2.0}));
  EXPECT_EQ(t.columns[2], (std::vector<double>{8.0, 10.0, -8.0}));
}

// FileID 2: TimeOut1 10, TimeIncrement 0.5; one channel, ColScl 4, ColOff -2: packed 2, -6 -> 1, -1.
TEST(OpenFastBinary, ReadsFileId2WithTimeFromItsFirstTimeAndStep) {
  Bytes f;
  f.put<std::int16_t>(2).put<std::int32_t>(1).put<std::int32_t>(2).put(10.0).put(0.5).put(4.0f).put(-2.0f);
  f.put<std::int32_t>(0).text("Time", 10).text("Heave", 10).text("(s)", 10).text("(m)", 10);
  f.put<std::int16_t>(2).put<std::int16_t>(-6);
  int id = 0;
  const io::OutTable t = io::parse_openfast_binary("f2.outb", f.b, &id);
  EXPECT_EQ(id, 2);
  EXPECT_EQ(t.columns[0], (std::vector<double>{10.0, 10.5}));
  EXPECT_EQ(t.columns[1], (std::vector<double>{1.0, -1.0}));
  EXPECT_EQ(t.title, (std::vector<std::string>{""}));
}

// FileID 4 with ChanLen 12: a name longer than 10 characters kept whole.
TEST(OpenFastBinary, ReadsFileId4WithItsNameLength) {
  Bytes f;
  f.put<std::int16_t>(4).put<std::int16_t>(12).put<std::int32_t>(1).put<std::int32_t>(1).put(0.0).put(0.1);
  f.put(1.0f).put(0.0f).put<std::int32_t>(1).text("x", 1);
  f.text("Time", 12).text("AB1N010Alpha", 12).text("(s)", 12).text("(deg)", 12).put<std::int16_t>(-7);
  const io::OutTable t = io::parse_openfast_binary("f4.outb", f.b);
  EXPECT_EQ(t.names[1], "AB1N010Alpha");
  EXPECT_EQ(t.units[1], "deg");
  EXPECT_EQ(t.columns[1][0], -7.0);
}

// ---- bad files ---------------------------------------------------------------------------------

// Truncated anywhere: an InputError naming the file and the byte where the bytes ran out.
TEST(OpenFastBinary, TruncatedFilesNameTheByteOffsetAndWhatWasExpected) {
  const std::vector<unsigned char> whole = file_id_1().b;
  ASSERT_EQ(parse_error(whole), "");
  // Offsets: FileID 0, NumOutChans 2, NT 6, TimeScl 10, ColScl 26, LenDesc 42, names 64, units 94,
  // times 124, values 136 (148 bytes in all).
  ASSERT_EQ(whole.size(), 148u);
  struct Cut {
    std::size_t at;
    std::string expect;
  };
  for (const Cut& c : {Cut{0, "byte 0: expected the FileID"}, Cut{1, "byte 0: expected the FileID"},
                       Cut{5, "byte 2: expected the number of channels NumOutChans"},
                       Cut{12, "byte 10: expected the time scale TimeScl"},
                       Cut{20, "byte 18: expected the time offset TimeOff"}, Cut{30, "byte 26: NumOutChans 2 and NT 3 need"},
                       Cut{100, "byte 26: NumOutChans 2 and NT 3 need"}, Cut{147, "byte 146: expected a packed value (int16) (2 bytes), but the file ends at byte 147"}}) {
    const std::string e = parse_error(std::vector<unsigned char>(whole.begin(), whole.begin() + static_cast<long>(c.at)));
    EXPECT_EQ(e.rfind("bad.outb: ", 0), 0u) << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << "cut at " << c.at << ": " << e;
  }
  // A cut inside the description's length field itself (the counts of a file with one channel and
  // no rows: 4 bytes of LenDesc, 2 x 2 names and units of 10 bytes).
  Bytes z;
  z.put<std::int16_t>(3).put<std::int32_t>(1).put<std::int32_t>(0).put(0.0).put(0.1);
  z.b.push_back(0);
  EXPECT_NE(parse_error(z.b).find("need 44 bytes from here"), std::string::npos) << parse_error(z.b);
  // A genuine file cut in half, through the file reader: the path named.
  std::ifstream in(baseline("5MW_OC4Semi_Linear"), std::ios::binary);
  std::vector<unsigned char> rt((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path half = temp_file("half.outb");
  write_bytes(half, std::vector<unsigned char>(rt.begin(), rt.begin() + static_cast<long>(rt.size() / 2)));
  try {
    io::read_output_table(half.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(half.string() + ": byte 26: NumOutChans 15 and NT 101 need 12444 bytes"),
              std::string::npos)
        << e.what();
  }
  fs::remove(half);
}

TEST(OpenFastBinary, WrongFileIdsAndAbsurdCountsAreInputErrorsWithTheOffset) {
  auto with = [](std::size_t at, auto v) {
    std::vector<unsigned char> b = file_id_1().b;
    std::memcpy(b.data() + at, &v, sizeof v);
    return parse_error(b);
  };
  EXPECT_NE(with(0, std::int16_t{7}).find("byte 0: FileID 7; expected 1, 2, 3 or 4"), std::string::npos);
  EXPECT_NE(with(0, std::int16_t{0}).find("byte 0: FileID 0"), std::string::npos);
  EXPECT_NE(with(2, std::int32_t{-3}).find("byte 2: NumOutChans -3; expected a count of channels >= 1"), std::string::npos);
  // No channel: its rows would need no bytes, so any NT would pass the size check (the fuzzer's
  // out-of-memory, tests/fuzz_regressions/out/no_channel_many_rows.outb: NT 1.4e9 rows of time).
  EXPECT_NE(with(2, std::int32_t{0}).find("byte 2: NumOutChans 0; expected a count of channels >= 1"), std::string::npos);
  EXPECT_NE(with(6, std::int32_t{-1}).find("byte 6: NT -1"), std::string::npos);
  // Counts no file of this size can hold: refused before anything is allocated for them.
  EXPECT_NE(with(2, std::int32_t{2147483647}).find("byte 26: NumOutChans 2147483647 and NT 3 need"), std::string::npos);
  EXPECT_NE(with(6, std::int32_t{2147483647}).find("NT 2147483647 need"), std::string::npos);
  EXPECT_NE(with(42, std::int32_t{1000000000}).find("byte 46: expected the description (LenDesc bytes) (1000000000 bytes)"),
            std::string::npos)
      << with(42, std::int32_t{1000000000});
  EXPECT_NE(with(42, std::int32_t{-5}).find("byte 42: LenDesc -5"), std::string::npos);
  EXPECT_NE(with(10, 0.0).find("byte 10: TimeScl 0"), std::string::npos);
  EXPECT_NE(with(10, std::nan("")).find("byte 10: TimeScl nan"), std::string::npos) << with(10, std::nan(""));
  // A wrong NT that still fits: the bytes left over are named.
  EXPECT_NE(with(6, std::int32_t{2}).find("byte 140: 8 bytes after the end of the data"), std::string::npos)
      << with(6, std::int32_t{2});
  // FileID 4 with a name length below 1.
  Bytes f;
  f.put<std::int16_t>(4).put<std::int16_t>(-2);
  EXPECT_NE(parse_error(f.b).find("byte 2: ChanLen -2"), std::string::npos) << parse_error(f.b);
  // FileID 2 with a time step that does not advance.
  Bytes g;
  g.put<std::int16_t>(2).put<std::int32_t>(1).put<std::int32_t>(5).put(0.0).put(0.0);
  EXPECT_NE(parse_error(g.b).find("byte 10: TimeOut1 0, TimeIncrement 0; expected finite numbers, the time step > 0"),
            std::string::npos)
      << parse_error(g.b);
}

// One entry for every reader: text or binary by content, whatever the name says.
TEST(OpenFastBinary, ReadOutputTableTellsTextFromBinaryByContent) {
  const fs::path bin_as_out = temp_file("binary.out"), text_as_outb = temp_file("text.outb");
  write_bytes(bin_as_out, file_id_1().b);
  std::ofstream(text_as_outb) << "title\nTime\tPtfmSurge\n(s)\t(m)\n0.0\t1.5\n0.1\t2.5\n";
  EXPECT_TRUE(io::is_binary_output(bin_as_out.string()));
  EXPECT_FALSE(io::is_binary_output(text_as_outb.string()));
  EXPECT_EQ(io::read_output_table(bin_as_out.string()).columns[1], (std::vector<double>{1.0, 2.0, -2.0}));
  EXPECT_EQ(io::read_output_table(text_as_outb.string()).columns[1], (std::vector<double>{1.5, 2.5}));
  EXPECT_FALSE(io::is_binary_output(std::string(FOWT_REFERENCE_DIR) + "/formats/example_openfast_text_output.out"));
  EXPECT_TRUE(io::is_binary_output(baseline("5MW_OC4Semi_WSt_WavesWN")));
  fs::remove(bin_as_out);
  fs::remove(text_as_outb);
}

// ---- the writer ----------------------------------------------------------------------------------

// FileID 3: every value back bit for bit, by the C++ reader and by the independent Python reader.
TEST(OpenFastBinaryWriter, LosslessIsFileId3BitForBitThroughBothReaders) {
  const fs::path p = temp_file("lossless.outb");
  const auto rows = synthetic_rows(401);
  {
    io::OpenFastBinaryWriter w(p.string(), {"These predictions were generated by fowtsim.", "Case: x.yaml"},
                               io::OpenFastBinaryWriter::Compression::lossless);
    w.begin(kSyntheticChannels);
    for (const auto& r : rows) w.row(r);
    w.flush();
    w.close();
    EXPECT_EQ(w.file_id(), 3);
    EXPECT_TRUE(w.notes().empty());
  }
  int id = 0;
  const io::OutTable t = io::read_openfast_binary(p.string(), &id);
  EXPECT_EQ(id, 3);
  EXPECT_EQ(t.title, (std::vector<std::string>{"These predictions were generated by fowtsim. Case: x.yaml"}));
  EXPECT_EQ(t.names, (std::vector<std::string>{"Time", "PtfmSurge", "Tiny", "PtfmPitch", "FAIRTEN1"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "m", "-", "deg", "N"}));
  ASSERT_EQ(t.columns[0].size(), rows.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(t.columns[0][i], rows[i][0], 1e-12);  // Time: TimeOut1 + TimeIncrement i
    for (std::size_t k = 1; k < 5; ++k) differ += !same_bits(t.columns[k][i], rows[i][k]);
  }
  EXPECT_EQ(differ, 0u);
  if (!python_has_numpy()) GTEST_SKIP() << "/usr/bin/python3 cannot import numpy: the Python read-back is skipped";
  const PyDump d = python_dump(p);
  EXPECT_EQ(d.file_id, 3);
  EXPECT_EQ(d.n_channels, 5u);
  EXPECT_EQ(d.names, "Time\tPtfmSurge\tTiny\tPtfmPitch\tFAIRTEN1");
  EXPECT_EQ(d.units, "s\tm\t-\tdeg\tN");
  ASSERT_EQ(d.rows.size(), rows.size());
  differ = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < 5; ++k) differ += !same_bits(d.rows[i][k], t.columns[k][i]);
  EXPECT_EQ(differ, 0u);
  fs::remove(p);
}

// FileID 2 (outputs.format: binary_int16): each value within half a step of its channel's 16-bit
// grid (range / 65535 / 2, WrBinFAST's scaling); the two readers agree to the bit.
TEST(OpenFastBinaryWriter, Int16IsFileId2WithinTheQuantisationStep) {
  const fs::path p = temp_file("int16.outb");
  const auto rows = synthetic_rows(401);
  {
    io::OpenFastBinaryWriter w(p.string(), {"t"}, io::OpenFastBinaryWriter::Compression::int16);
    w.begin(kSyntheticChannels);
    for (const auto& r : rows) w.row(r);
    w.close();
    EXPECT_EQ(w.file_id(), 2);
  }
  int id = 0;
  const io::OutTable t = io::read_openfast_binary(p.string(), &id);
  EXPECT_EQ(id, 2);
  for (std::size_t k : {1, 3, 4}) {  // not Tiny: its range (4e-298) is below float32's, checked after
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& r : rows) lo = std::min(lo, r[k]), hi = std::max(hi, r[k]);
    const double half_step = (hi - lo) / 65535.0 / 2.0;
    for (std::size_t i = 0; i < rows.size(); ++i)
      ASSERT_LE(std::abs(t.columns[k][i] - rows[i][k]), half_step * (1 + 1e-6)) << t.names[k] << " row " << i;
  }
  // Tiny: a range float32 cannot hold, read back as a constant (0 here, within its range of 4e-298).
  for (std::size_t i = 0; i < rows.size(); ++i) ASSERT_LE(std::abs(t.columns[2][i] - rows[i][2]), 4.01e-298) << i;
  if (!python_has_numpy()) GTEST_SKIP() << "/usr/bin/python3 cannot import numpy";
  const PyDump d = python_dump(p);
  EXPECT_EQ(d.file_id, 2);
  ASSERT_EQ(d.rows.size(), rows.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < 5; ++k) differ += !same_bits(d.rows[i][k], t.columns[k][i]);
  EXPECT_EQ(differ, 0u);
  fs::remove(p);
}

// A name longer than 10 characters: FileID 4 with ChanLen the longest, said in the notes.
TEST(OpenFastBinaryWriter, LongNamesChooseFileId4) {
  const fs::path p = temp_file("long.outb");
  io::OpenFastBinaryWriter w(p.string(), {}, io::OpenFastBinaryWriter::Compression::lossless);
  w.begin({{"Time", "s"}, {"AB1N010Alpha", "deg"}, {"PtfmSurge", "m"}});
  w.row({0.0, 1.0, 2.0});
  w.row({0.5, 3.0, 4.0});
  w.close();
  EXPECT_EQ(w.file_id(), 4);
  ASSERT_EQ(w.notes().size(), 1u);
  EXPECT_NE(w.notes()[0].find("'AB1N010Alpha' is longer than OpenFAST's 10 characters"), std::string::npos) << w.notes()[0];
  const io::OutTable t = io::read_openfast_binary(p.string());
  EXPECT_EQ(t.names, (std::vector<std::string>{"Time", "AB1N010Alpha", "PtfmSurge"}));
  EXPECT_EQ(t.columns[0], (std::vector<double>{0.0, 0.5}));
  // Two rows: each channel's two values are its range's ends, exact in 16 bits.
  EXPECT_NEAR(t.columns[1][1], 3.0, 1e-6);
  fs::remove(p);
}

// Rows off one time grid (a run that ended between decimated outputs): FileID 1, the time kept.
TEST(OpenFastBinaryWriter, RowsOffOneGridChooseFileId1) {
  const fs::path p = temp_file("grid.outb");
  io::OpenFastBinaryWriter w(p.string(), {}, io::OpenFastBinaryWriter::Compression::lossless);
  w.begin({{"Time", "s"}, {"PtfmSurge", "m"}});
  for (double t : {0.0, 1.0, 2.0, 2.3}) w.row({t, 10.0 * t});
  w.close();
  EXPECT_EQ(w.file_id(), 1);
  ASSERT_EQ(w.notes().size(), 1u);
  const io::OutTable t = io::read_openfast_binary(p.string());
  const std::vector<double> expect = {0.0, 1.0, 2.0, 2.3};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(t.columns[0][i], expect[i], 2.3 / 4294967295.0);  // one step of the int32 time
    EXPECT_NEAR(t.columns[1][i], 10.0 * expect[i], 23.0 / 65535.0 / 2.0 * 1.000001);
  }
  fs::remove(p);
}

// Checked writes: a full disk is an OutputError naming the file; a folder in its place an InputError.
TEST(OpenFastBinaryWriter, AFullDiskIsAnOutputErrorAndAFolderAnInputError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  io::OpenFastBinaryWriter w("/dev/full", {}, io::OpenFastBinaryWriter::Compression::lossless, "run.outb");
  w.begin({{"Time", "s"}, {"PtfmSurge", "m"}});
  w.row({0.0, 1.0});
  try {
    w.close();
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write run.outb: No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_THROW(io::OpenFastBinaryWriter(fs::temp_directory_path().string(), {}, io::OpenFastBinaryWriter::Compression::lossless),
               InputError);
}

// A channel far from zero against its range (a mooring tension, 3e5 N varying by 1 kN): its float32
// offset (1.9e7) is 2 int16 steps apart, which would clip its ends; the scale is narrowed to fit.
TEST(OpenFastBinaryWriter, Int16KeepsTheEndsOfAChannelFarFromZero) {
  const fs::path p = temp_file("far.outb");
  io::OpenFastBinaryWriter w(p.string(), {}, io::OpenFastBinaryWriter::Compression::int16);
  w.begin({{"Time", "s"}, {"FAIRTEN1", "N"}});
  std::vector<double> x;
  for (int i = 0; i <= 200; ++i) x.push_back(302465.0 + 514.0 * std::sin(0.1 * i));
  for (int i = 0; i <= 200; ++i) w.row({0.05 * i, x[static_cast<std::size_t>(i)]});
  w.close();
  const io::OutTable t = io::read_openfast_binary(p.string());
  const double half_step = (*std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end())) / 65535.0 / 2.0;
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_LE(std::abs(t.columns[1][i] - x[i]), half_step * 1.001) << i;
  fs::remove(p);
}

// An elevation_series sea reads its record from an .outb as well (io/wave_elevation_file.hpp):
// Wave1Elev of the WavesWN baseline, outb_reference.py: first 0.11192872896825286, last
// 0.2205952484115248, 4801 samples over 60 s.
TEST(OpenFastBinary, AnElevationRecordReadsFromAnOutb) {
  const io::ElevationSamples e = io::read_elevation_channel(baseline("5MW_OC4Semi_WSt_WavesWN"), "Wave1Elev");
  ASSERT_EQ(e.elevation_m.size(), 4801u);
  EXPECT_DOUBLE_EQ(e.elevation_m.front(), 0.11192872896825286);
  EXPECT_DOUBLE_EQ(e.elevation_m.back(), 0.2205952484115248);
  EXPECT_DOUBLE_EQ(e.time_s.back(), 60.0);
}
