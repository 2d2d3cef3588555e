// `platform.wave_drift: {source: slender_body}` on OC4 DeepCwind (cases/oc4): the slender-body
// mean surge drift in head seas against the diagonal of the WAMIT QTF
// data/oc4semi/HydroData/marin_semi.12d (ULEN 1 m: T = Re x rho g, io/wamit_qtf.cpp),
// and the option in a time-domain run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/simulation.hpp"
#include "analysis/slender_drift.hpp"
#include "hydro/dispersion.hpp"
#include "io/case_file.hpp"
#include "io/wamit_qtf.hpp"
#include "support/capture_sink.hpp"
#include "support/cylinder_mean_drift.hpp"

namespace fowt {
namespace {

namespace fs = std::filesystem;

const fs::path kOc4 = fs::path(FOWT_SOURCE_DIR) / "cases" / "oc4";
const std::string kQtf = std::string(FOWT_REFERENCE_DIR) + "/oc4semi/HydroData/marin_semi.12d";

fs::path temp_dir(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("fowt_slender_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// OC4 with the flexible tower and the mooring, a JONSWAP sea (Hs 6 m, Tp 10 s, head seas) for the
/// drag linearisation of the RAOs, the slender-body drift on `frequencies`.
io::LoadedCase oc4_case(const fs::path& dir, const std::string& frequencies) {
  std::ofstream(dir / "oc4.yaml") << "fowtsim: 1\n"
                                     "environment: {water_depth: 200, waves: [{type: jonswap, hs: 6, tp: 10, cutoff_hz: [0.03, 0.35]}]}\n"
                                     "platform: {file: " << (kOc4 / "oc4_platform.yaml").string()
                                  << ", wave_drift: {source: slender_body, terms: all, frequencies_hz: " << frequencies << "}}\n"
                                     "tower: " << (kOc4 / "../../turbines/nrel5mw/tower_oc4.yaml").string() << "\n"
                                     "mooring: " << (kOc4 / "oc4_mooring.yaml").string() << "\n"
                                     "simulation: {dt: 0.05, t_end: 10}\n";
  return io::load_case((dir / "oc4.yaml").string());
}

TEST(SlenderDriftCase, Oc4MeanSurgeDriftAgainstWamit) {
  const fs::path dir = temp_dir("oc4");
  const hydro::DriftCoefficients wamit = io::read_wamit_mean_drift(kQtf, 1.0, 1025.0, 9.80665);
  ASSERT_EQ(wamit.headings.size(), 1u);
  const auto& W = wamit.headings[0];  // heading 0 (head seas along +x), 57 periods 2.09 ... 25.1 s
  std::string freqs = "[";
  for (std::size_t i = 0; i < W.omega_rads.size(); ++i) freqs += (i ? ", " : "") + std::to_string(W.omega_rads[i] / (2 * kPi));
  freqs += "]";
  coupling::SystemDefinition sys = oc4_case(dir, freqs).system;
  const double rhog = sys.sea.density_kgm3 * sys.sea.gravity_ms2;
  // (a) The case's hull (plain Morison members, as the time domain).
  const hydro::DriftCoefficients plain = analysis::slender_body_drift(sys, {0.0}, false);
  // (b) The same with MacCamy-Fuchs on the four columns above the base columns (the diffraction
  //     phase of their inertia load: on a single cylinder 0.8-1.13 x the exact drift for kR <= 1,
  //     tests/hydro/slender_body_drift_test.cpp).
  for (auto& m : sys.hull.members)
    if (m.name == "Main Column" || m.name.rfind("Upper Column", 0) == 0) m.maccamy_fuchs = true;
  const hydro::DriftCoefficients mcf = analysis::slender_body_drift(sys, {0.0}, false);
  const auto& P = plain.headings[0];
  const auto& M = mcf.headings[0];
  ASSERT_EQ(P.omega_rads.size(), W.omega_rads.size());
  // Context: the exact drift of the four columns each alone (bottom-mounted, no interaction).
  auto isolated = [&](double w) {
    const double k = hydro::wavenumber(w, 200.0, 9.80665);
    double s = 0.0;
    for (double R : {6.0, 6.0, 6.0, 3.25}) s += R * test::cylinder_mean_drift_exact(k * R, k * 200.0);
    return s;
  };
  std::printf("OC4 mean surge drift T11 / (rho g) [m], head seas (WAMIT marin_semi.12d vs slender body)\n");
  std::printf("%8s %10s %10s %10s %12s\n", "T [s]", "WAMIT", "slender", "slender+MF", "4 cyl exact");
  double band_w = 0.0, band_m = 0.0, band_i = 0.0;
  for (std::size_t i = 0; i < W.omega_rads.size(); ++i) {
    const double w = W.omega_rads[i], T = 2 * kPi / w;
    const double tw = W.coefficient[i](0) / rhog, tp = P.coefficient[i](0) / rhog, tm = M.coefficient[i](0) / rhog;
    std::printf("%8.3f %10.4f %10.4f %10.4f %12.4f\n", T, tw, tp, tm, isolated(w));
    if (T >= 4.5 && T <= 8.0) {  // plain strip theory has no diffraction drift: at most 1.7 % of WAMIT (4-11 m)
      EXPECT_LT(std::abs(tp), 0.02 * tw) << "T " << T;
    }
    if (T >= 4.3 && T <= 9.0) {  // the diffraction band of the 12 m columns, kR 0.3 ... 1.3
      EXPECT_GT(tm, 0.0) << "T " << T;
      if (i > 0) {
        const double dw = W.omega_rads[i] - W.omega_rads[i - 1];
        band_w += tw * dw;
        band_m += tm * dw;
        band_i += isolated(w) * dw;
      }
    }
  }
  // The band's drift (frequency integral over T 4.3 ... 9 s) with the MacCamy-Fuchs phase within
  // a factor 1.5 of WAMIT's: per frequency the column interaction (WAMIT's dip at 6 s) is not in a
  // sum of isolated members.
  std::printf("band 4.3-9 s: WAMIT %.4f, slender+MF %.4f (ratio %.3f), 4 columns alone %.4f\n", band_w, band_m,
              band_m / band_w, band_i);
  EXPECT_GT(band_m / band_w, 1.0 / 1.5);
  EXPECT_LT(band_m / band_w, 1.5);
  // Against the exact drift of the four columns each alone: the single cylinder's 0.8 ... 1.13.
  EXPECT_GT(band_m / band_i, 0.8);
  EXPECT_LT(band_m / band_i, 1.2);
}

TEST(SlenderDriftCase, RunsInTheTimeDomainAndIsZeroInStillWater) {
  // OC4 platform alone (rigid, no tower), moored; a regular wave H 2 m, T 8 s; motions from the
  // linear model. After the ramp the drift channel is the constant a^2 T(w) of the coefficients.
  const fs::path dir = temp_dir("run");
  auto write = [&](const std::string& name, const std::string& waves) {
    std::ofstream(dir / name) << "fowtsim: 1\n"
                                 "environment: {water_depth: 200" << waves << "}\n"
                                 "platform: {file: " << (kOc4 / "oc4_platform.yaml").string()
                              << ", wave_drift: {source: slender_body, frequencies_hz: {min: 0.1, max: 0.15, n: 6}}}\n"
                                 "mooring: " << (kOc4 / "oc4_mooring.yaml").string() << "\n"
                                 "simulation: {dt: 0.05, t_end: 20, ramp: {type: half_cosine, duration: 8}}\n"
                                 "outputs: {channels: [Time, HydroDriftFxi, HydroDriftFzi, HydroDriftMyi]}\n";
    return io::load_case((dir / name).string());
  };
  const io::LoadedCase waves = write("waves.yaml", ", waves: [{type: regular, height: 2, period: 8}]");
  analysis::Simulation sim(waves.system);
  test::CaptureSink out;
  sim.run(out);
  // One regular component: the run sums the field exactly (no cache), so its default terms leave
  // out motion_gradient too (coupling/slender_drift.hpp).
  const hydro::DriftCoefficients c = analysis::slender_body_drift(waves.system, {0.0}, true);
  const Vec6 T = hydro::WaveDrift::coefficient(c.headings[0], 2 * kPi / 8.0);
  const auto& last = out.rows.back();
  ASSERT_NE(T(0), 0.0);
  EXPECT_NEAR(last[1], T(0), 1e-9 * std::abs(T(0)));  // a = 1 m
  EXPECT_NEAR(last[2], T(2), 1e-9 * std::abs(T(2)));
  EXPECT_NEAR(last[3], T(4), 1e-9 * std::abs(T(4)));
  EXPECT_NE(last[1], 0.0);
  const io::LoadedCase still = write("still.yaml", "");
  analysis::Simulation sim2(still.system);
  test::CaptureSink out2;
  sim2.run(out2);
  for (const auto& row : out2.rows)
    for (std::size_t j = 1; j < row.size(); ++j) EXPECT_EQ(row[j], 0.0);
}

// Which terms a run adds (docs/second_order.md, "Overlap with the time domain"): without `terms:`,
// not those the strip model already carries on its instantaneous wetted geometry
// (relative_elevation, motion_gradient and load_rotation: tests/hydro/slender_body_motion_test.cpp
// reproduces them from hydro::Hull::evaluate; waterline_wedge: its buoyancy's waterline cut, taken
// off along the axis only), motion_gradient only when the kinematics are exact (the cache reads
// them at the strips' initial positions); `terms: all` and a list as written.
TEST(SlenderDriftCase, DefaultTermsAreThoseTheStripModelLacks) {
  const fs::path dir = temp_dir("terms");
  auto terms = [&](const std::string& t, bool exact) {
    std::ofstream(dir / "t.yaml") << "fowtsim: 1\n"
                                     "environment: {water_depth: 200}\n"
                                     "platform: {file: " << (kOc4 / "oc4_platform.yaml").string()
                                  << ", wave_drift: {source: slender_body, frequencies_hz: [0.1, 0.2]" << t << "}}\n"
                                     "simulation: {dt: 0.05, t_end: 1}\n";
    return analysis::slender_terms(*io::load_case((dir / "t.yaml").string()).system.slender_drift, exact);
  };
  using T = hydro::SlenderTerm;
  const hydro::SlenderTermSet cached = terms("", false), exact = terms("", true);
  for (T t : {T::convective, T::axial_divergence, T::rainey_rotation, T::end_loads, T::surface_intersection}) {
    EXPECT_TRUE(cached.has(t) && exact.has(t)) << hydro::slender_term_name(t);
  }
  for (T t : {T::relative_elevation, T::waterline_wedge, T::load_rotation}) {
    EXPECT_FALSE(cached.has(t) || exact.has(t)) << hydro::slender_term_name(t);
  }
  EXPECT_TRUE(cached.has(T::motion_gradient));
  EXPECT_FALSE(exact.has(T::motion_gradient));
  const hydro::SlenderTermSet all = terms(", terms: all", true), two = terms(", terms: [end_loads, load_rotation]", true);
  for (int i = 0; i < hydro::kSlenderTermCount; ++i) {
    const T t = static_cast<T>(i);
    EXPECT_TRUE(all.has(t)) << hydro::slender_term_name(t);
    EXPECT_EQ(two.has(t), t == T::end_loads || t == T::load_rotation) << hydro::slender_term_name(t);
  }
}

TEST(SlenderDriftCase, BadKeysNameTheKey) {
  const fs::path dir = temp_dir("bad");
  auto message = [&](const std::string& drift) {
    std::ofstream(dir / "bad.yaml") << "fowtsim: 1\n"
                                       "environment: {water_depth: 200}\n"
                                       "platform: {file: " << (kOc4 / "oc4_platform.yaml").string() << ", wave_drift: " << drift << "}\n"
                                       "simulation: {dt: 0.05, t_end: 1}\n";
    try {
      io::load_case((dir / "bad.yaml").string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string at = (dir / "bad.yaml").string() + ":3: platform.wave_drift.";
  std::string m = message("{source: slender_body, frequencies_hz: {min: 0.2, max: 0.1}}");
  EXPECT_NE(m.find(at + "frequencies_hz.max: must exceed min (an empty frequency range)"), std::string::npos) << m;
  m = message("{source: slender_body, frequencies_hz: []}");
  EXPECT_NE(m.find(at + "frequencies_hz: expected at least 2 frequencies"), std::string::npos) << m;
  m = message("{source: slender_body}");
  EXPECT_NE(m.find(at + "frequencies_hz: missing"), std::string::npos) << m;
  m = message("{source: slender_body, frequencies_hz: [0.1, 0.2], terms: [convection]}");
  EXPECT_NE(m.find(at + "terms: unknown term 'convection'; expected some of convective,"), std::string::npos) << m;
  m = message("{source: slender_body, frequencies_hz: [0.1, 0.2], terms: most}");
  EXPECT_NE(m.find(at + "terms:"), std::string::npos) << m;
  EXPECT_NE(m.find("all"), std::string::npos) << m;
  m = message("{source: slender_body, frequencies_hz: [0.1, 0.2], qtf: x.12d}");
  EXPECT_NE(m.find(at + "qtf: not with source: slender_body"), std::string::npos) << m;
  m = message("{source: panel, qtf: x.12d}");
  EXPECT_NE(m.find(at + "source:"), std::string::npos) << m;
}

}  // namespace
}  // namespace fowt
