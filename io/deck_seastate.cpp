// SeaState -> environment.waves (still water, regular, JONSWAP, white noise, an elevation record),
// the repeat period and the seed; WvHiCOffD for the second-order loads (docs/openfast_import.md, "SeaState").
#include <algorithm>
#include <cmath>

#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

namespace {
void map_spectral_sea(const DeckFile& ss, long mod, double lo, double hi, const std::string& dir, Context& c);
}

void map_seastate(const DeckFile& ss, Context& c) {
  auto E = [&](const std::string& l) { c.out.add("environment", l); };
  const long mod = ss.integer("WaveMod");
  if (mod < 0 || mod > 7) ss.fail(ss.get("WaveMod").line, "WaveMod", "expected 0 to 7, got " + std::to_string(mod));
  if (ss.has("WaveStMod") && ss.integer("WaveStMod") != 0) c.refuse(ss.get("WaveStMod"), "wave stretching is not mapped (fowtsim: kinematics to the instantaneous surface only as its own model)");
  if (ss.has("CurrMod") && ss.integer("CurrMod") != 0) c.refuse(ss.get("CurrMod"), "currents are not mapped yet");
  if (ss.has("MCFD") && ss.number("MCFD") != 0.0) c.refuse(ss.get("MCFD"), "MacCamy-Fuchs members are not mapped yet");
  if (ss.has("ConstWaveMod") && ss.integer("ConstWaveMod") != 0) c.refuse(ss.get("ConstWaveMod"), "constrained waves are not supported");
  for (const char* k : {"WvDiffQTF", "WvSumQTF"})
    if (ss.has(k) && ss.flag(k)) c.refuse(ss.get(k), "not supported (must be False)");
  if (mod >= 2 && mod <= 4 && ss.has("WaveNDAmp") && ss.flag("WaveNDAmp"))
    c.approximate("spectral_amplitudes", ss.get("WaveNDAmp"),
                  "SeaState draws each component's amplitude from a Rayleigh distribution; fowtsim's components have the spectrum's amplitudes "
                  "(the same spectrum, random phases only)");
  if (ss.has("WvHiCOffD")) {
    c.diff_cutoff_rads = ss.number("WvHiCOffD");
    c.diff_cutoff_where = ss.get("WvHiCOffD").where();
  }
  if (mod == 0) return;
  if (mod == 4 || mod > 5) {
    c.refuse(ss.get("WaveMod"), "only still water (0), regular (1), JONSWAP (2), white noise (3) and an elevation record (5) are supported");
    return;
  }
  if (ss.integer("WaveDirMod") != 0) c.refuse(ss.get("WaveDirMod"), "directional spreading is not mapped yet");
  const double lo = ss.number("WvLowCOff"), hi = ss.number("WvHiCOff");
  if (!(hi > lo) || lo < 0) ss.fail(ss.get("WvHiCOff").line, "WvHiCOff", "expected above WvLowCOff (" + num(lo) + " rad/s)");
  const double two_pi = 2.0 * 3.14159265358979323846;
  const std::string dir = num(ss.number("WaveDir"));
  if (mod == 5) {
    // WaveMod 5: the elevation record ROOT.Elev (time, elevation after any header lines) at the
    // origin, its frequencies outside WvLowCOff..WvHiCOff dropped, as SeaState's UserWaves does.
    const DeckValue k = ss.get("WvKinFile");
    if (k.values.empty() || k.values.front().empty()) ss.fail(k.line, "WvKinFile", "WaveMod 5 needs the root name of the elevation record ROOT.Elev");
    const std::filesystem::path elev = c.resolve(ss, k.values.front() + ".Elev");
    if (!std::filesystem::is_regular_file(elev)) ss.fail(k.line, "WvKinFile", "WaveMod 5 reads " + elev.string() + ", which does not exist");
    c.files.push_back(elev.string());
    E("  waves:" + src(ss, ss.get("WaveMod").line, "WaveMod 5; WvKinFile :" + std::to_string(k.line) + ", WvLowCOff/WvHiCOff :" +
                                                       std::to_string(ss.get("WvLowCOff").line) + "-" + std::to_string(ss.get("WvHiCOff").line) +
                                                       " (rad/s / 2 pi), WaveDir :" + std::to_string(ss.get("WaveDir").line)));
    E("    - {type: elevation_series, file: " + c.rel(elev) + ", direction_deg: " + dir + ", cutoff_hz: [" + numc(lo / two_pi) + ", " +
      numc(hi / two_pi) + "]}");
    c.notes.push_back(ss.get("WaveMod").where() + " = 5: the record's own length is its period (SeaState pads or cuts it to WaveTMax), "
                      "its Nyquist term is kept (docs/case_format.md, \"Waves from a measured elevation\")");
  } else {
    // SeaState's frequencies stop at the Nyquist frequency of its WaveDT (pi / WaveDT): a WvHiCOff
    // above it (the OC3 deck's 500 rad/s) cuts nothing more.
    double top = hi;
    if (mod >= 2 && ss.has("WaveDT")) {
      const double wdt = ss.number("WaveDT");
      if (!(wdt > 0)) ss.fail(ss.get("WaveDT").line, "WaveDT", "expected > 0 s");
      top = std::min(hi, 3.14159265358979323846 / wdt);
    }
    map_spectral_sea(ss, mod, lo, top, dir, c);
  }
  for (const std::string& n : ss.out_list("OutList")) c.out.add("channels", n + "|" + ss.name());
  for (const std::string& l : ss.lines())
    if (l.rfind("--", 0) == 0 && l.find("OUTPUT CHANNELS") != std::string::npos) {
      for (const auto& row : ss.section("OUTPUT CHANNELS", 0))
        for (const std::string& n : row.second) c.out.add("channels", n + "|" + ss.name());
      break;
    }
}

namespace {

void map_spectral_sea(const DeckFile& ss, long mod, double lo, double hi, const std::string& dir, Context& c) {
  auto E = [&](const std::string& l) { c.out.add("environment", l); };
  const double two_pi = 2.0 * 3.14159265358979323846;
  const double hs = ss.number("WaveHs"), tp = ss.number("WaveTp");
  if (!(hs > 0)) ss.fail(ss.get("WaveHs").line, "WaveHs", "expected > 0 m");
  const std::string from = src(ss, ss.get("WaveMod").line, "WaveMod " + std::to_string(mod) + "; WaveHs :" + std::to_string(ss.get("WaveHs").line) +
                                                               ", WaveTp :" + std::to_string(ss.get("WaveTp").line) + ", WvLowCOff/WvHiCOff :" +
                                                               std::to_string(ss.get("WvLowCOff").line) + "-" + std::to_string(ss.get("WvHiCOff").line) +
                                                               " (rad/s / 2 pi), WaveDir :" + std::to_string(ss.get("WaveDir").line));
  E("  waves:" + from);
  if (mod == 1) {
    if (!(tp > 0)) ss.fail(ss.get("WaveTp").line, "WaveTp", "expected > 0 s");
    E("    - {type: regular, height: " + num(hs) + ", period: " + num(tp) + ", direction_deg: " + dir + "}");
  } else if (mod == 2) {
    if (!(tp > 0)) ss.fail(ss.get("WaveTp").line, "WaveTp", "expected > 0 s");
    const DeckValue g = ss.get("WavePkShp");
    double gamma = 0;
    const std::string gs = g.values.front();
    if (gs == "DEFAULT" || gs == "default" || gs == "Default") {
      // HydroDyn's default peak shape (IEC 61400-3): from Tp / sqrt(Hs).
      const double r = tp / std::sqrt(hs);
      gamma = r <= 3.6 ? 5.0 : (r >= 5.0 ? 1.0 : std::exp(5.75 - 1.15 * r));
    } else {
      gamma = ss.number("WavePkShp");
    }
    E("    - {type: jonswap, hs: " + num(hs) + ", tp: " + num(tp) + ", gamma: " + num(gamma) + ", direction_deg: " + dir +
      ", cutoff_hz: [" + numc(lo / two_pi) + ", " + numc(hi / two_pi) + "]}" + src(g));
  } else {
    E("    - {type: white_noise, hs: " + num(hs) + ", band_hz: [" + numc(lo / two_pi) + ", " + numc(hi / two_pi) + "], direction_deg: " + dir + "}");
  }
  const double tmax = ss.number("WaveTMax");
  if (!(tmax > 0)) ss.fail(ss.get("WaveTMax").line, "WaveTMax", "expected > 0 s");
  E("  wave_repeat_period: " + num(tmax) + src(ss.get("WaveTMax")));
  if (mod >= 2) {
    const long seed = ss.integer("WaveSeed(1)");
    c.out.add("simulation", "  seed: " + std::to_string(seed < 0 ? -seed : seed) + src(ss.get("WaveSeed(1)")) +
                                " (fowtsim's own generator: the same spectrum, not the same realisation)");
    c.notes.push_back(ss.get("WaveSeed(1)").where() + ": the random phases are fowtsim's own (the same spectrum, not OpenFAST's realisation)");
  }
}

}  // namespace

}  // namespace fowt::io::deck
