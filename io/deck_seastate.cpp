// SeaState -> environment.waves (still water, regular, JONSWAP, white noise, an elevation record),
// the repeat period and the seed; WvHiCOffD for the second-order loads (docs/openfast_import.md, "SeaState").
#include <algorithm>
#include <cmath>

#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

namespace {
/// SeaState's OutList (or its OUTPUT CHANNELS table) as the case's outputs.
void map_seastate_channels(const DeckFile& ss, Context& c) {
  for (const std::string& n : ss.out_list("OutList")) c.out.add("channels", n + "|" + ss.name());
  for (const std::string& l : ss.lines())
    if (l.rfind("--", 0) == 0 && l.find("OUTPUT CHANNELS") != std::string::npos) {
      for (const auto& row : ss.section("OUTPUT CHANNELS", 0))
        for (const std::string& n : row.second) c.out.add("channels", n + "|" + ss.name());
      break;
    }
}

void map_spectral_sea(const DeckFile& ss, long mod, double lo, double hi, const std::string& dir, const std::string& spread, Context& c);

/// SeaState CurrMod 1 (SeaState's Current module): the sub-surface current CurrSSV0 ((z + h) / h)^(1/7),
/// the near-surface one CurrNSV0 (1 + z / CurrNSRef) above z = -CurrNSRef, and the depth-independent
/// CurrDIV, each with its heading. fowtsim's current is one profile: the sub-surface one alone is
/// `power_law` (exponent 1/7, fowtsim's default), the depth-independent one alone `uniform`; the
/// near-surface profile, or two of them together, are refused.
void map_current(const DeckFile& ss, Context& c) {
  const DeckValue m = ss.get("CurrMod");
  const long mod = ss.integer("CurrMod");
  if (mod == 2) {
    c.refuse(m, "a user-defined current (UserCurrent) is not supported");
    return;
  }
  if (mod != 1) ss.fail(m.line, "CurrMod", "expected 0 (none), 1 (standard) or 2 (user-defined), got " + std::to_string(mod));
  const double vss = ss.number("CurrSSV0"), vns = ss.number("CurrNSV0"), vdi = ss.number("CurrDIV");
  for (const char* k : {"CurrSSV0", "CurrNSV0", "CurrDIV"})
    if (ss.number(k) < 0.0) ss.fail(ss.get(k).line, k, "expected >= 0 m/s (the heading gives the direction), got " + num(ss.number(k)));
  if (vns != 0.0) {
    c.refuse(ss.get("CurrNSV0"), "the near-surface current (linear to CurrNSRef below the SWL) has no fowtsim profile");
    return;
  }
  if (vss != 0.0 && vdi != 0.0) {
    c.refuse(ss.get("CurrDIV"), "a sub-surface and a depth-independent current together: fowtsim's current is one profile");
    return;
  }
  if (vss == 0.0 && vdi == 0.0) {
    c.notes.push_back(m.where() + " = 1: every current speed is 0 (no current)");
    return;
  }
  const bool sub = vss != 0.0;
  const char* dkey = sub ? "CurrSSDir" : "CurrDIDir";
  const DeckValue dv = ss.get(dkey);
  // CurrSSDir "DEFAULT": the waves' heading (SeaState: WaveDir).
  const double dir = lower(dv.values.front()) == "default" ? ss.number("WaveDir") : ss.number(dkey);
  c.out.add("environment", std::string("  current: {type: ") + (sub ? "power_law" : "uniform") + ", speed: " + num(sub ? vss : vdi) +
                               ", direction_deg: " + num(dir) + "}" +
                               src(ss, m.line, std::string("CurrMod 1; ") + (sub ? "CurrSSV0 :" : "CurrDIV :") +
                                                   std::to_string(ss.get(sub ? "CurrSSV0" : "CurrDIV").line) + ", " + dkey + " :" +
                                                   std::to_string(dv.line) + (sub ? " (SeaState's 1/7 power law, fowtsim's default exponent)" : "")));
}
}

void map_seastate(const DeckFile& ss, Context& c) {
  auto E = [&](const std::string& l) { c.out.add("environment", l); };
  const long mod = ss.integer("WaveMod");
  if (mod < 0 || mod > 7) ss.fail(ss.get("WaveMod").line, "WaveMod", "expected 0 to 7, got " + std::to_string(mod));
  c.wave_mod = mod;
  if (ss.has("WaveStMod") && ss.integer("WaveStMod") != 0) c.refuse(ss.get("WaveStMod"), "wave stretching is not mapped (fowtsim: kinematics to the instantaneous surface only as its own model)");
  if (ss.has("CurrMod") && ss.integer("CurrMod") != 0) map_current(ss, c);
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
  if (mod == 0) {  // still water: its output channels all the same (Wave1Elev, zero)
    map_seastate_channels(ss, c);
    return;
  }
  if (mod == 4 || mod > 5) {
    c.refuse(ss.get("WaveMod"), "only still water (0), regular (1), JONSWAP (2), white noise (3) and an elevation record (5) are supported");
    return;
  }
  // WaveDirMod 1 (COS2S spreading, SeaState's WaveMod 2-4 only): fowtsim's cos2s spreading of the
  // same s, range and count (docs/case_format.md "Directional spreading"), discretised otherwise.
  std::string spread;
  const long dirmod = ss.integer("WaveDirMod");
  if (dirmod != 0 && dirmod != 1) ss.fail(ss.get("WaveDirMod").line, "WaveDirMod", "expected 0 (none) or 1 (COS2S), got " + std::to_string(dirmod));
  if (dirmod == 1 && (mod == 2 || mod == 3)) {
    const double sp = ss.number("WaveDirSpread"), range = ss.number("WaveDirRange");
    const long nd = ss.integer("WaveNDir");
    if (!(sp > 0)) ss.fail(ss.get("WaveDirSpread").line, "WaveDirSpread", "expected > 0, got " + num(sp));
    if (nd < 1 || nd % 2 == 0 || nd > 721) ss.fail(ss.get("WaveNDir").line, "WaveNDir", "expected an odd number from 1 to 721, got " + std::to_string(nd));
    if (nd > 1 && !(range > 0 && range <= 360))
      ss.fail(ss.get("WaveDirRange").line, "WaveDirRange", "expected in (0, 360] deg with WaveNDir > 1, got " + num(range));
    spread = ", spreading: {type: cos2s, s: " + num(sp) + ", n_directions: " + std::to_string(nd) +
             (nd > 1 ? ", max_deg: " + numc(range / 2.0) : std::string()) + "}";
    c.approximate("directional_bins", ss.get("WaveDirMod"),
                  "SeaState gives each wave frequency one of WaveNDir equal-energy directions; fowtsim sums each frequency over WaveNDir "
                  "equal-angle bins of the same cos2s spreading (WaveDirSpread :" + std::to_string(ss.get("WaveDirSpread").line) +
                      ", WaveNDir :" + std::to_string(ss.get("WaveNDir").line) + ", WaveDirRange :" + std::to_string(ss.get("WaveDirRange").line) +
                      "): the same directional spectrum, discretised otherwise");
  } else if (dirmod == 1) {
    c.notes.push_back(ss.get("WaveDirMod").where() + " = 1: not used by SeaState with WaveMod " + std::to_string(mod));
  }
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
    map_spectral_sea(ss, mod, lo, top, dir, spread, c);
  }
  map_seastate_channels(ss, c);
}

namespace {

void map_spectral_sea(const DeckFile& ss, long mod, double lo, double hi, const std::string& dir, const std::string& spread, Context& c) {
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
      ", cutoff_hz: [" + numc(lo / two_pi) + ", " + numc(hi / two_pi) + "]" + spread + "}" + src(g));
  } else {
    E("    - {type: white_noise, hs: " + num(hs) + ", band_hz: [" + numc(lo / two_pi) + ", " + numc(hi / two_pi) + "], direction_deg: " + dir + spread + "}");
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
