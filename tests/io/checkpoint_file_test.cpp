// Checkpoint files (io/checkpoint_file.hpp): written whole and read back; every fault a user can
// hand over — not a checkpoint, truncated, a flipped byte, another format version, another fowtsim
// version — is an InputError naming the file and what is wrong (exit 2 at the CLI), before anything
// is restored. The layout checked is the one the header documents.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/state_archive.hpp"
#include "io/checkpoint_file.hpp"
#include "support/cli.hpp"

namespace {

namespace fs = std::filesystem;
using fowt::InputError;

fowt::io::Checkpoint sample() {
  fowt::io::Checkpoint c;
  c.info.fowtsim_version = FOWT_VERSION;
  c.info.model_hash = "0123456789abcdef";
  c.info.case_path = "/cases/x.yaml";
  c.info.overrides = {"simulation.t_end=10"};
  c.info.out_path = "/out/x.out";
  c.info.out_part_path = "/out/x.out.12.part";
  c.info.out_bytes = 1234;
  c.info.out_fnv1a = 99;
  c.info.checkpoint_every_s = 5.0;
  c.info.time_s = 5.0;
  c.info.steps = 200;
  c.state = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  return c;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void put(const fs::path& p, const std::string& b) { std::ofstream(p, std::ios::binary) << b; }

std::string refusal(const fs::path& p) {
  try {
    (void)fowt::io::read_checkpoint(p.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CheckpointFile, RoundTripsAndIsRenamedIntoPlace) {
  const fs::path d = fowt::test::fresh_temp_dir("fowt_chkfile_");
  fs::create_directories(d);
  const fs::path p = d / "x.chk";
  const std::uint64_t size = fowt::io::write_checkpoint(p.string(), sample());
  EXPECT_EQ(size, fs::file_size(p));
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename(), "x.chk");  // no .part left
  const fowt::io::Checkpoint c = fowt::io::read_checkpoint(p.string());
  EXPECT_EQ(c.info.model_hash, "0123456789abcdef");
  EXPECT_EQ(c.info.overrides, std::vector<std::string>{"simulation.t_end=10"});
  EXPECT_EQ(c.info.out_bytes, 1234u);
  EXPECT_EQ(c.info.steps, 200);
  EXPECT_EQ(c.state, sample().state);
  // The header as documented: magic, format version 1, the byte-order marker.
  const std::string b = bytes_of(p);
  EXPECT_EQ(b.substr(0, 8), "FOWTCHK\n");
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + 8, 4);
  EXPECT_EQ(v, 1u);
}

TEST(CheckpointFile, EveryFaultIsAnInputErrorNamingTheFile) {
  const fs::path d = fowt::test::fresh_temp_dir("fowt_chkbad_");
  fs::create_directories(d);
  const fs::path good = d / "good.chk";
  fowt::io::write_checkpoint(good.string(), sample());
  const std::string b = bytes_of(good);

  put(d / "text.chk", "fowtsim: 1\ntitle: a case, not a checkpoint\n");
  EXPECT_NE(refusal(d / "text.chk").find("text.chk: not a fowtsim checkpoint"), std::string::npos) << refusal(d / "text.chk");

  put(d / "short.chk", b.substr(0, b.size() - 5));
  EXPECT_NE(refusal(d / "short.chk").find("short.chk: checkpoint truncated"), std::string::npos) << refusal(d / "short.chk");
  put(d / "header.chk", b.substr(0, 12));
  EXPECT_NE(refusal(d / "header.chk").find("truncated in its header"), std::string::npos) << refusal(d / "header.chk");

  std::string flipped = b;
  flipped[flipped.size() / 2 + 20] ^= 0x10;
  put(d / "flipped.chk", flipped);
  EXPECT_NE(refusal(d / "flipped.chk").find("flipped.chk: checkpoint corrupt: its checksum"), std::string::npos)
      << refusal(d / "flipped.chk");

  std::string format = b;
  format[8] = 7;
  put(d / "format.chk", format);
  EXPECT_NE(refusal(d / "format.chk").find("format version 7"), std::string::npos) << refusal(d / "format.chk");

  fowt::io::Checkpoint other = sample();
  other.info.fowtsim_version = "0.0.1";
  fowt::io::write_checkpoint((d / "version.chk").string(), other);
  EXPECT_NE(refusal(d / "version.chk").find("written by fowtsim 0.0.1, this is fowtsim " FOWT_VERSION), std::string::npos)
      << refusal(d / "version.chk");

  EXPECT_NE(refusal(d / "missing.chk").find("missing.chk: cannot open"), std::string::npos);
  EXPECT_NE(refusal(d).find("a folder"), std::string::npos);
}

TEST(StateArchive, ReadsBackWhatItSavedAndRefusesWhatDoesNotFit) {
  fowt::StateArchive a;
  double x = 1.0 / 3.0;
  std::vector<double> v{1, 2, 3};
  std::string s = "abc";
  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(2, 3, 0.1);
  bool f = true;
  a.section("s");
  a.io(x);
  a.io(v);
  a.io(s);
  a.io(m);
  a.io(f);
  fowt::StateArchive r(a.bytes(), "mem");
  double x2 = 0;
  std::vector<double> v2;
  std::string s2;
  Eigen::MatrixXd m2;
  bool f2 = false;
  r.section("s");
  r.io(x2);
  r.io(v2);
  r.io(s2);
  r.io(m2);
  r.io(f2);
  r.expect_end();
  EXPECT_EQ(std::memcmp(&x, &x2, sizeof x), 0);
  EXPECT_EQ(v2, v);
  EXPECT_EQ(s2, s);
  EXPECT_EQ(m2, m);
  EXPECT_TRUE(f2);
  // Another section name; a size larger than what is left (a corrupt count, refused before allocating).
  fowt::StateArchive wrong(a.bytes(), "mem");
  EXPECT_THROW(wrong.section("t"), InputError);
  std::vector<unsigned char> huge(8, 0xff);
  fowt::StateArchive h(huge, "mem");
  std::vector<double> big;
  EXPECT_THROW(h.io(big), InputError);
}

}  // namespace
