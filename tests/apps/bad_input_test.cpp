// Malformed case files, as a user meets them: each one is written to a temporary directory and run
// through the real command line (`fowtsim run CASE -o DIR`). Every one must be rejected before
// anything is simulated, with exit status 2 and a message "FILE:LINE: key.path: what was expected"
// (apps/main.cpp, io/yaml_node.cpp). The first test checks that the unmodified baseline runs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// The valid baseline: one vertical circular column (D 10 m, z -20 .. +10), one rigid mass equal to
// its displaced water (1025 kg/m^3 x pi 5^2 x 20 m = 1.61e6 kg) with its cog below the centre of
// buoyancy, 100 m of water, three chains 120 deg apart with some slack (fairlead-anchor distance
// 404 m for 420 m of chain), one small regular wave, 1 s of simulation.
// Kept in pieces so that a test can replace a whole section.
const std::string kHead =
    "fowtsim: 1\n"
    "title: bad-input baseline (one column, three chains)\n";
const std::string kEnvironment =
    "environment:\n"
    "  water_depth: 100\n"
    "  water_density: 1025\n"
    "  gravity: 9.80665\n"
    "  waves:\n"
    "    - {type: regular, height: 1.0, period: 10.0, direction_deg: 0}\n";
const std::string kPlatform =
    "platform:\n"
    "  masses:\n"
    "    - {name: body, mass: 1.61e6, cog: [0, 0, -12], inertia: [1.3e8, 1.3e8, 2.0e7]}\n"
    "  hull:\n"
    "    strip_length: 1.0\n"
    "    members:\n"
    "      - name: column\n"
    "        end_a: [0, 0, -20]\n"
    "        end_b: [0, 0, 10]\n"
    "        diameter: 10\n"
    "        cd: 0.6\n"
    "        ca: 1.0\n";
const std::string kMooring =
    "mooring:\n"
    "  model: quasi_static\n"
    "  line_types:\n"
    "    - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}\n"
    "  lines:\n"
    "    - {name: line1, type: chain, anchor: [400, 0, -100], fairlead: [5, 0, -14], length: 420}\n"
    "    - {name: line2, type: chain, anchor: [-200, 346.41, -100], fairlead: [-2.5, 4.33, -14], length: 420}\n"
    "    - {name: line3, type: chain, anchor: [-200, -346.41, -100], fairlead: [-2.5, -4.33, -14], length: 420}\n";
const std::string kSimulation =
    "simulation:\n"
    "  dt: 0.1\n"
    "  t_end: 1\n"
    "  integrator: {type: hht, alpha: -0.05}\n"
    "  ramp: {type: exponential, duration: 0.5}\n"
    "  dofs: [surge, sway, heave, roll, pitch, yaw]\n";
const std::string kOutputs =
    "outputs:\n"
    "  channels: [Time, PtfmSurge, PtfmHeave, PtfmPitch, FAIRTEN1]\n";

std::string baseline() { return kHead + kEnvironment + kPlatform + kMooring + kSimulation + kOutputs; }

// ---------------------------------------------------------------------------------------------
struct Edit {
  std::string from;  ///< must occur exactly once in the text
  std::string to;
};

struct BadCase {
  std::string name;            ///< test name and file stem
  std::vector<Edit> edits;     ///< applied to the baseline in order
  std::string at;              ///< the error's line: the line of this text in the edited file
  std::string key_path;        ///< expected right after "FILE:LINE: "
  std::vector<std::string> what;  ///< further substrings of the message
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.name; }

std::size_t count(const std::string& text, const std::string& s) {
  std::size_t n = 0;
  for (std::size_t p = text.find(s); p != std::string::npos; p = text.find(s, p + 1)) ++n;
  return n;
}

std::string apply(std::string text, const std::vector<Edit>& edits) {
  for (const Edit& e : edits) {
    EXPECT_EQ(count(text, e.from), 1u) << "edit target not unique or missing: '" << e.from << "'";
    const std::size_t p = text.find(e.from);
    if (p != std::string::npos) text.replace(p, e.from.size(), e.to);
  }
  return text;
}

/// 1-based line of the first occurrence of `s` (0 if absent).
int line_of(const std::string& text, const std::string& s) {
  const std::size_t p = text.find(s);
  if (p == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(p), '\n'));
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CliResult {
  int status = -1;  ///< exit status, or -1 when killed by a signal
  int signal = 0;
  std::string err;
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

CliResult run_cli(const std::string& case_path, const fs::path& out_dir, const fs::path& err_path) {
  const std::string cmd = quote(FOWT_CLI) + " run " + quote(case_path) + " -o " + quote(out_dir.string()) +
                          " --quiet </dev/null >/dev/null 2>" + quote(err_path.string());
  const int rc = std::system(cmd.c_str());
  CliResult r;
  if (rc != -1 && WIFEXITED(rc)) {
    r.status = WEXITSTATUS(rc);
  } else if (rc != -1 && WIFSIGNALED(rc)) {
    r.signal = WTERMSIG(rc);
  }
  r.err = read_file(err_path);
  return r;
}

/// A fresh directory per test, removed when the test passes.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    path_ = fs::temp_directory_path() / ("fowtsim_bad_input_" + std::to_string(::getpid())) / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    if (!::testing::Test::HasFailure()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
      fs::remove(path_.parent_path(), ec);  // only if empty
    }
  }
  const fs::path& path() const { return path_; }
  std::string write(const std::string& file, const std::string& text) const {
    const fs::path p = path_ / file;
    std::ofstream(p) << text;
    return p.string();
  }

 private:
  fs::path path_;
};

// ---------------------------------------------------------------------------------------------
// The table. `at` names the text whose line the message must carry: the offending value, or for a
// missing key the first line of the mapping that lacks it.
std::vector<BadCase> bad_cases() {
  const std::string line1 =
      "    - {name: line1, type: chain, anchor: [400, 0, -100], fairlead: [5, 0, -14], length: 420}\n";
  const std::string wave = "    - {type: regular, height: 1.0, period: 10.0, direction_deg: 0}\n";
  return {
      // --- missing required keys
      {"MissingWaterDepth", {{"  water_depth: 100\n", ""}}, "water_density", "environment.water_depth",
       {"missing"}},
      {"MissingDt", {{"  dt: 0.1\n", ""}}, "t_end: 1", "simulation.dt", {"missing"}},
      {"MissingMembers",
       {{"    members:\n      - name: column\n        end_a: [0, 0, -20]\n        end_b: [0, 0, 10]\n"
         "        diameter: 10\n        cd: 0.6\n        ca: 1.0\n",
         ""}},
       "strip_length", "platform.hull.members", {"missing"}},
      {"MissingMemberDiameter", {{"        diameter: 10\n", ""}}, "name: column", "platform.hull.members[0].diameter",
       {"missing"}},
      // --- unknown keys, with a suggestion
      {"UnknownKeyWithSuggestion", {{"water_depth: 100", "water_dept: 100"}}, "water_dept",
       "environment.water_dept", {"unknown key", "did you mean 'water_depth'"}},
      {"UnknownMemberKeyWithSuggestion", {{"diameter: 10\n", "diamter: 10\n"}}, "diamter",
       "platform.hull.members[0].diamter", {"unknown key", "did you mean 'diameter'"}},
      // --- wrong types
      {"StringForNumber", {{"diameter: 10\n", "diameter: ten\n"}}, "diameter: ten", "platform.hull.members[0].diameter",
       {"expected a number", "'ten'"}},
      {"TwoNumbersForVec3", {{"end_b: [0, 0, 10]", "end_b: [0, 10]"}}, "end_b", "platform.hull.members[0].end_b",
       {"expected 3 numbers", "got 2"}},
      // --- values out of range
      {"NegativeMass", {{"mass: 1.61e6", "mass: -1.61e6"}}, "mass: -1.61e6", "platform.masses[0].mass",
       {"must be > 0", "-1.61e+06"}},
      {"ZeroDiameter", {{"diameter: 10\n", "diameter: 0\n"}}, "diameter: 0", "platform.hull.members[0].diameter",
       {"must be > 0, got 0"}},
      {"ZeroMemberLength", {{"end_b: [0, 0, 10]", "end_b: [0, 0, -20]"}}, "end_b", "platform.hull.members[0].end_b",
       {"must differ from end_a"}},
      {"NegativeLineLength", {{"fairlead: [5, 0, -14], length: 420", "fairlead: [5, 0, -14], length: -420"}},
       "length: -420", "mooring.lines[0].length", {"must be > 0", "-420"}},
      {"NegativeStripLength", {{"strip_length: 1.0", "strip_length: -1"}}, "strip_length",
       "platform.hull.strip_length", {"must be > 0", "-1"}},
      {"ZeroDt", {{"dt: 0.1", "dt: 0"}}, "dt: 0", "simulation.dt", {"must be > 0, got 0"}},
      {"DtAboveTEnd", {{"t_end: 1\n", "t_end: 0.05\n"}}, "dt: 0.1", "simulation.dt", {"must not exceed t_end"}},
      {"DirectionDeg400", {{"direction_deg: 0}", "direction_deg: 400}"}}, "direction_deg",
       "environment.waves[0].direction_deg", {"[-360, 360]"}},
      {"InertiaTriangleInequality", {{"inertia: [1.3e8, 1.3e8, 2.0e7]", "inertia: [1e7, 1e7, 5e7]"}}, "inertia",
       "platform.masses[0].inertia", {"triangle inequality"}},
      // --- what only the models can check (now also checked by the reader, which knows the line)
      {"MemberBelowSeabed", {{"end_a: [0, 0, -20]", "end_a: [0, 0, -120]"}}, "end_a", "platform.hull.members[0]",
       {"below the seabed", "-120", "-100"}},
      {"LineTooShort", {{"fairlead: [5, 0, -14], length: 420", "fairlead: [5, 0, -14], length: 300"}},
       "length: 300", "mooring.lines[0]", {"line1", "cannot reach its anchor", "300"}},
      {"AnchorAboveFairlead", {{"anchor: [400, 0, -100]", "anchor: [400, 0, -10]"}}, "anchor: [400, 0, -10]",
       "mooring.lines[0].anchor", {"below its fairlead"}},
      {"AnchorBelowSeabed", {{"anchor: [400, 0, -100]", "anchor: [400, 0, -150]"}}, "anchor: [400, 0, -150]",
       "mooring.lines[0].anchor", {"below the seabed"}},
      {"UnknownLineType", {{"line1, type: chain", "line1, type: chian"}}, "chian", "mooring.lines[0].type",
       {"unknown line type 'chian'", "did you mean 'chain'"}},
      // --- waves
      // Miche's limit (DNV-RP-C205 3.4.6), H_b = 0.142 L tanh(kd): 22.1 m for T 10 s in 100 m of water
      // (L = 156 m); 25 m breaks (issue #25: a wave of steepness ~1 ran and sank the platform).
      {"RegularWaveAboveTheBreakingLimit", {{"height: 1.0, period: 10.0", "height: 25, period: 10.0"}}, "height: 25",
       "environment.waves[0].height", {"above the breaking limit", "22.1", "Miche"}},
      // A Pierson-Moskowitz sea of Tp 1 s (a typo for 10) in a [0.03, 0.25] Hz band: the band holds
      // exp(-5/4 (w_p / w_hi)^4) = exp(-320) of its energy (issue #25: Hs ~ 0 and exit 0).
      {"SpectrumOutsideItsBand", {{wave, "    - {type: pierson_moskowitz, hs: 6, tp: 1, cutoff_hz: [0.03, 0.25]}\n"}},
       "cutoff_hz", "environment.waves[0].cutoff_hz", {"holds under 0.01 % of the spectrum's energy", "Hs under 0.001 m instead of 6 m", "band_energy_min"}},
      {"UnknownWaveTypeWithSuggestion", {{"type: regular", "type: regulr"}}, "regulr", "environment.waves[0].type",
       {"unknown value 'regulr'", "did you mean 'regular'"}},
      {"HsZero", {{wave, "    - {type: jonswap, hs: 0, tp: 10, gamma: 3.3}\n"}}, "jonswap",
       "environment.waves[0].hs", {"must be > 0"}},
      {"HsNegative", {{wave, "    - {type: pierson_moskowitz, hs: -2, tp: 10}\n"}}, "pierson_moskowitz",
       "environment.waves[0].hs", {"must be > 0"}},
      {"JonswapGammaOutOfRange", {{wave, "    - {type: jonswap, hs: 2, tp: 10, gamma: 12}\n"}}, "gamma",
       "environment.waves[0].gamma", {"[1, 10]"}},
      {"WhiteNoiseWithoutBand", {{wave, "    - {type: white_noise, hs: 1}\n"}}, "white_noise",
       "environment.waves[0].band_hz", {"missing"}},
      // --- directional spreading (issue #10; docs/case_format.md "Directional spreading")
      {"SpreadingNoDirections",
       {{wave, "    - {type: jonswap, hs: 2, tp: 10, spreading: {type: cos2s, s: 10, n_directions: 0}}\n"}},
       "n_directions", "environment.waves[0].spreading.n_directions", {"must be >= 1", "got 0"}},
      {"SpreadingNotAMapping", {{wave, "    - {type: jonswap, hs: 2, tp: 10, spreading: cos2s}\n"}}, "spreading",
       "environment.waves[0].spreading", {"expected a mapping"}},
      {"SpreadingSZero", {{wave, "    - {type: ittc, h13: 2, t1: 8, spreading: {type: cos2s, s: 0}}\n"}}, "s: 0",
       "environment.waves[0].spreading.s", {"must be > 0, got 0"}},
      {"SpreadingNNegative", {{wave, "    - {type: ittc, h13: 2, t1: 8, spreading: {type: cosn, n: -2}}\n"}},
       "n: -2", "environment.waves[0].spreading.n", {"must be > 0, got -2"}},
      {"SpreadingUnknownTypeWithSuggestion",
       {{wave, "    - {type: pierson_moskowitz, hs: 2, tp: 10, spreading: {type: cos2, s: 10}}\n"}}, "cos2,",
       "environment.waves[0].spreading.type", {"unknown value 'cos2'", "did you mean 'cos2s'"}},
      {"SpreadingOnRegularWave", {{"direction_deg: 0}", "direction_deg: 0, spreading: {type: cos2s, s: 10}}"}},
       "spreading", "environment.waves[0].spreading", {"spreading applies to"}},
      {"SpreadWaveHeadingOutOfRange",
       {{wave, "    - {type: jonswap, hs: 2, tp: 10, direction_deg: -400, spreading: {type: cosn, n: 2}}\n"}},
       "direction_deg", "environment.waves[0].direction_deg", {"[-360, 360]"}},
      // --- simulation options
      {"RampNegativeDuration", {{"duration: 0.5", "duration: -2"}}, "duration", "simulation.ramp.duration",
       {"must be > 0"}},
      {"AlphaOutsideRange", {{"alpha: -0.05", "alpha: -0.5"}}, "alpha", "simulation.integrator.alpha",
       {"[-1/3, 0]"}},
      {"AlphaPositive", {{"alpha: -0.05", "alpha: 0.1"}}, "alpha", "simulation.integrator.alpha", {"[-1/3, 0]"}},
      {"UnknownDof", {{"pitch, yaw]", "pich, yaw]"}}, "dofs", "simulation.dofs",
       {"unknown degree of freedom 'pich'", "did you mean 'pitch'"}},
      // --- outputs
      {"UnknownChannelWithSuggestion", {{"PtfmPitch", "PtfmPich"}}, "channels", "outputs.channels[3]",
       {"unknown channel 'PtfmPich'", "did you mean 'PtfmPitch'"}},
      // --- format version
      {"MissingFormatVersion", {{"fowtsim: 1\n", ""}}, "title", "fowtsim", {"missing format version", "fowtsim: 1"}},
      {"UnsupportedFormatVersion", {{"fowtsim: 1\n", "fowtsim: 99\n"}}, "fowtsim", "fowtsim",
       {"format version 99 is not supported"}},
      // --- sections
      {"MissingSectionFile", {{kMooring, "mooring: no_such_mooring.yaml\n"}}, "mooring:", "mooring",
       {"cannot open section file", "no_such_mooring.yaml"}},
      {"UnknownSectionWithSuggestion", {{"simulation:\n", "simulaton:\n"}}, "simulaton", "simulaton",
       {"unknown key", "did you mean 'simulation'"}},
      {"DuplicateKey", {{"  dt: 0.1\n", "  dt: 0.1\n  dt: 0.2\n"}}, "dt: 0.2", "simulation.dt", {"given twice"}},
      {"StripLengthTiny", {{"strip_length: 1.0", "strip_length: 1e-9"}}, "name: column", "platform.hull.members[0]",
       {"strips on this member", "strip_length"}},
      {"UnknownChannelForThisSystem", {{"FAIRTEN1", "FAIRTEN9"}}, "channels", "outputs.channels[4]",
       {"unknown channel 'FAIRTEN9'"}},
      {"InitialOffsetLineCannotReach", {{"  dt: 0.1\n", "  dt: 0.1\n  initial: {surge: 1000}\n"}}, "line1",
       "mooring.lines[0]", {"line1", "cannot reach its anchor"}},
      // A list as a key used to escape as a yaml-cpp conversion error: exit 1, "internal error".
      {"NonScalarKey", {{"  gravity: 9.80665\n", "  gravity: 9.80665\n  [a, b]: 1\n"}}, "[a, b]", "environment",
       {"key"}},
      // The slender-body drift (docs/second_order.md): an empty frequency range, an unknown term.
      {"SlenderDriftEmptyFrequencyRange",
       {{"        ca: 1.0\n", "        ca: 1.0\n  wave_drift: {source: slender_body, frequencies_hz: {min: 0.2, max: 0.1}}\n"}},
       "wave_drift", "platform.wave_drift.frequencies_hz.max", {"must exceed min", "empty frequency range"}},
      {"SlenderDriftUnknownTerm",
       {{"        ca: 1.0\n",
         "        ca: 1.0\n  wave_drift: {source: slender_body, frequencies_hz: [0.1, 0.2], terms: [axial]}\n"}},
       "wave_drift", "platform.wave_drift.terms", {"unknown term 'axial'", "axial_divergence"}},
  };
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

}  // namespace

// The baseline itself runs (exit 0) and writes its output, so that every rejection below is due to
// the one edit it makes.
TEST_F(BadInput, ValidBaselineRuns) {
  TempDir dir("ValidBaselineRuns");
  const std::string path = dir.write("baseline.yaml", baseline());
  const CliResult r = run_cli(path, dir.path() / "out", dir.path() / "stderr.txt");
  ASSERT_EQ(r.status, 0) << "signal " << r.signal << "\n" << r.err;
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "baseline.out"));
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "baseline.sum.txt"));
}

TEST_P(BadInput, RejectedWithFileLineAndKeyPath) {
  const BadCase& c = GetParam();
  TempDir dir(c.name);
  const std::string text = apply(baseline(), c.edits);
  const std::string path = dir.write(c.name + ".yaml", text);
  const CliResult r = run_cli(path, dir.path() / "out", dir.path() / "stderr.txt");
  ASSERT_EQ(r.status, 2) << "signal " << r.signal << "; case:\n" << text << "\nstderr:\n" << r.err;
  EXPECT_NE(r.err.find("input error"), std::string::npos) << r.err;
  const int line = line_of(text, c.at);
  ASSERT_GT(line, 0) << "'" << c.at << "' is not in the edited case";
  const std::string where = path + ":" + std::to_string(line) + ": " + c.key_path;
  EXPECT_NE(r.err.find(where), std::string::npos) << "expected '" << where << "' in:\n" << r.err;
  for (const auto& w : c.what) EXPECT_NE(r.err.find(w), std::string::npos) << "expected '" << w << "' in:\n" << r.err;
  // Rejected before simulating: no output file.
  EXPECT_FALSE(fs::exists(dir.path() / "out" / (c.name + ".out")));
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(bad_cases()),
                         [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

// Unbalanced bracket: a YAML syntax error, reported with the file and a line near the mistake.
TEST_F(BadInput, InvalidYamlSyntax) {
  TempDir dir("InvalidYamlSyntax");
  const std::string text = apply(baseline(), {{"pitch, yaw]\n", "pitch, yaw\n"}});
  const std::string path = dir.write("syntax.yaml", text);
  const CliResult r = run_cli(path, dir.path() / "out", dir.path() / "stderr.txt");
  ASSERT_EQ(r.status, 2) << "signal " << r.signal << "\n" << r.err;
  EXPECT_NE(r.err.find("not valid YAML"), std::string::npos) << r.err;
  // yaml-cpp notices the missing ']' where the flow sequence should have ended: on the `dofs` line
  // or a line or two after it, never earlier.
  const int dofs = line_of(text, "dofs:");
  bool near = false;
  for (int l = dofs; l <= dofs + 2; ++l) near = near || r.err.find(path + ":" + std::to_string(l) + ":") != std::string::npos;
  EXPECT_TRUE(near) << "expected " << path << ":" << dofs << ".." << dofs + 2 << " in:\n" << r.err;
}

TEST_F(BadInput, CaseFileDoesNotExist) {
  TempDir dir("CaseFileDoesNotExist");
  const std::string path = (dir.path() / "no_such_case.yaml").string();
  const CliResult r = run_cli(path, dir.path() / "out", dir.path() / "stderr.txt");
  ASSERT_EQ(r.status, 2) << "signal " << r.signal << "\n" << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot open"), std::string::npos) << r.err;
}

TEST_F(BadInput, EmptyFile) {
  TempDir dir("EmptyFile");
  const std::string path = dir.write("empty.yaml", "");
  const CliResult r = run_cli(path, dir.path() / "out", dir.path() / "stderr.txt");
  ASSERT_EQ(r.status, 2) << "signal " << r.signal << "\n" << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
}

// Several independent mistakes: all of them in one run, each with its own line and key path.
TEST_F(BadInput, SeveralErrorsReportedAtOnce) {
  TempDir dir("SeveralErrorsReportedAtOnce");
  const std::string text = apply(baseline(), {{"water_depth: 100", "water_dept: 100"},
                                              {"diameter: 10\n", "diameter: -10\n"},
                                              {"mass: 1.61e6", "mass: heavy"},
                                              {"line1, type: chain", "line1, type: chian"},
                                              {"dt: 0.1", "dt: 0"},
                                              {"alpha: -0.05", "alpha: -0.5"}});
  const std::string path = dir.write("several.yaml", text);
  const CliResult r = run_cli(path, dir.path() / "out", dir.path() / "stderr.txt");
  ASSERT_EQ(r.status, 2) << "signal " << r.signal << "\n" << r.err;
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"water_dept", "environment.water_dept: unknown key"},
      {"diameter: -10", "platform.hull.members[0].diameter: must be > 0"},
      {"mass: heavy", "platform.masses[0].mass: expected a number, got 'heavy'"},
      {"chian", "mooring.lines[0].type: unknown line type 'chian'"},
      {"dt: 0", "simulation.dt: must be > 0"},
      {"alpha", "simulation.integrator.alpha: must be in [-1/3, 0]"},
  };
  for (const auto& [at, msg] : expected) {
    const std::string where = path + ":" + std::to_string(line_of(text, at)) + ": " + msg;
    EXPECT_NE(r.err.find(where), std::string::npos) << "expected '" << where << "' in:\n" << r.err;
  }
  // One message per mistake (issue #21 item 6): the misspelt water_dept is not also "missing".
  EXPECT_EQ(r.err.find("environment.water_depth: missing"), std::string::npos) << r.err;
}

// `modes` and `linear` read the case without its validating build and build it once themselves
// (issue #20): an error only the build finds (a channel the system lacks) is still at its file,
// line and key path, and said once.
TEST_F(BadInput, ModesAndLinearLocateTheirBuildsErrors) {
  TempDir dir("ModesAndLinearLocateTheirBuildsErrors");
  const std::string text = apply(baseline(), {{"FAIRTEN1", "FAIRTEN9"}});
  const std::string path = dir.write("c.yaml", text);
  const std::string where = path + ":" + std::to_string(line_of(text, "channels")) + ": outputs.channels[4]: unknown channel 'FAIRTEN9'";
  for (const std::string cmd : {"modes", "linear"}) {
    const fs::path err = dir.path() / (cmd + ".txt");
    const int rc = std::system((quote(FOWT_CLI) + " " + cmd + " " + quote(path) + " -o " + quote(dir.path().string()) +
                                " </dev/null >/dev/null 2>" + quote(err.string()))
                                   .c_str());
    ASSERT_TRUE(rc != -1 && WIFEXITED(rc)) << cmd;
    EXPECT_EQ(WEXITSTATUS(rc), 2) << cmd;
    const std::string e = read_file(err);
    const auto at = e.find(where);
    EXPECT_NE(at, std::string::npos) << cmd << ": expected '" << where << "' in:\n" << e;
    if (at != std::string::npos) EXPECT_EQ(e.find("FAIRTEN9", at + where.size()), std::string::npos) << cmd << ": said twice:\n" << e;
  }
}

// `stability` and a sweep's designs are read without the validating build too, and built once by
// the command (a design: by the stage that computes it; a reused one builds nothing) (issue #20). An
// error only the hull's build finds (a heave plate smaller than its column) is at the member's line,
// and a sweep's design that has it fails alone, the others computed.
TEST_F(BadInput, StabilityAndSweepDesignsLocateTheirBuildsErrors) {
  TempDir dir("StabilityAndSweepDesignsLocateTheirBuildsErrors");
  const std::string text = apply(baseline(), {{"        ca: 1.0\n", "        ca: 1.0\n        axial_a: {cd: 4.8, ca: 1.0, plate_diameter: 5}\n"}});
  const std::string path = dir.write("c.yaml", text);
  const std::string where = path + ":" + std::to_string(line_of(text, "- name: column")) +
                            ": platform.hull.members[0] (column): end_a.plate diameter must be 0 (no plate) or >= the member's diameter 10, got 5";
  const fs::path err = dir.path() / "stability.txt";
  int rc = std::system((quote(FOWT_CLI) + " stability " + quote(path) + " -o " + quote(dir.path().string()) +
                        " </dev/null >/dev/null 2>" + quote(err.string())).c_str());
  ASSERT_TRUE(rc != -1 && WIFEXITED(rc));
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(read_file(err).find(where), std::string::npos) << "expected '" << where << "' in:\n" << read_file(err);
  // Two designs: the plate 5 m (refused by the build) and 12 m (a valid plate under the 10 m column).
  const std::string study = dir.write("study.yaml", "fowtsim_sweep: 1\nbase: " + path +
                                                        "\nparameters:\n  - {name: plate_m, set: platform.hull.members.0.axial_a.plate_diameter, values: [5, 12]}\n"
                                                        "stages:\n  linear: {}\n");
  const fs::path out = dir.path() / "sweep";
  rc = std::system((quote(FOWT_CLI) + " sweep " + quote(study) + " -o " + quote(out.string()) + " --threads 1 </dev/null >/dev/null 2>&1").c_str());
  ASSERT_TRUE(rc != -1 && WIFEXITED(rc));
  const std::string d1 = read_file(out / "designs" / "d0001_linear.csv"), d2 = read_file(out / "designs" / "d0002_linear.csv");
  EXPECT_NE(d1.find("failed: " + where.substr(0, where.find("got 5"))), std::string::npos) << d1;
  EXPECT_NE(d2.find("ok"), std::string::npos) << d2;
}

// A line that cannot reach its anchor shows only when its catenary is solved: by the mooring's
// builder, not the reader (issue #20: io builds nothing). Every such line is said at once, at its own
// line of the case, for the lumped-mass lines too (their catenary at rest is their start).
TEST_F(BadInput, EveryLineThatCannotReachIsSaidAtItsLine) {
  TempDir dir("EveryLineThatCannotReachIsSaidAtItsLine");
  for (const std::string model : {"quasi_static", "lumped_mass"}) {
    const std::string text = apply(baseline(), {{"model: quasi_static", "model: " + model},
                                                {"fairlead: [5, 0, -14], length: 420", "fairlead: [5, 0, -14], length: 300"},
                                                {"fairlead: [-2.5, 4.33, -14], length: 420", "fairlead: [-2.5, 4.33, -14], length: 310"}});
    const std::string path = dir.write(model + ".yaml", text);
    const CliResult r = run_cli(path, dir.path() / "out", dir.path() / (model + ".txt"));
    EXPECT_EQ(r.status, 2) << model;
    // The fairlead-anchor distance is about 404 m (baseline): 300 m and 310 m of chain fall short.
    for (const auto& [at, name] : std::vector<std::pair<std::string, std::string>>{{"length: 300", "mooring.lines[0] (line1)"},
                                                                                    {"length: 310", "mooring.lines[1] (line2)"}}) {
      const std::string where = path + ":" + std::to_string(line_of(text, at)) + ": " + name + ": the line";
      EXPECT_NE(r.err.find(where), std::string::npos) << model << ": expected '" << where << "' in:\n" << r.err;
    }
    EXPECT_NE(r.err.find("cannot reach its anchor"), std::string::npos) << r.err;
  }
}

// A device in the place of an input (/dev/zero: bytes without end, no newline) is refused, not read
// until memory runs out (issue #25: never a hang). Each command's reader: the case, a study, a .out,
// an OpenFAST deck file.
TEST_F(BadInput, ADeviceInThePlaceOfAnInputIsRefusedNotReadWithoutEnd) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  TempDir dir("ADeviceInThePlaceOfAnInput");
  for (const std::string cmd : {"run /dev/zero", "check /dev/zero", "sweep /dev/zero", "stats /dev/zero"}) {
    const fs::path err = dir.path() / "err.txt";
    const int rc = std::system(("timeout 60 " + quote(FOWT_CLI) + " " + cmd + " -o " + quote(dir.path().string()) +
                                " </dev/null >/dev/null 2>" + quote(err.string())).c_str());
    ASSERT_TRUE(rc != -1 && WIFEXITED(rc)) << cmd;
    EXPECT_EQ(WEXITSTATUS(rc), 2) << cmd << ": " << read_file(err);
    EXPECT_NE(read_file(err).find("/dev/zero: "), std::string::npos) << cmd << ": " << read_file(err);
  }
}
