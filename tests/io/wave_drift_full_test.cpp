// Slow drift from the FULL difference-frequency QTF of the OC4 WAMIT file
// data/oc4semi/HydroData/marin_semi.12d (`platform.wave_drift: {method: full}`, issue
// #10): the file read back in SI units (x rho g ULEN for forces, rho g ULEN^2 for moments, the
// values typed from its rows), a regular wave's mean drift = the file's diagonal x A^2 for full and
// newman alike, bichromatic seas against the closed form
//   F = a1^2 Q11 + a2^2 Q22 + 2 Re[A1 conj(A2) Q12 e^{i (w1 - w2) t}]
// with Q12 the file's tabulated pair (convention: hydro/drift_qtf.hpp), an irregular sea against
// the definition's double sum, the mean of a narrow-band sea = sum a_i^2 Q_ii, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "analysis/simulation.hpp"
#include "hydro/drift_qtf.hpp"
#include "hydro/sea_state.hpp"
#include "hydro/wave_drift.hpp"
#include "io/case_file.hpp"
#include "io/wamit_qtf.hpp"
#include "support/capture_sink.hpp"

using namespace fowt;
namespace fs = std::filesystem;
using cd = std::complex<double>;

namespace {
const std::string kQtf = std::string(FOWT_REFERENCE_DIR) + "/oc4semi/HydroData/marin_semi.12d";
constexpr double kRho = 1025.0, kG = 9.80665, kRhoG = kRho * kG;
double w_of(double period_s) { return 2.0 * kPi / period_s; }

const hydro::DriftQtf& oc4_qtf() {
  static const hydro::DriftQtf q = io::read_wamit_qtf(kQtf, 1.0, kRho, kG);
  return q;
}

/// Sea of JONSWAP components along +x (heading 0, the file's), `repeat` s repeat period.
std::vector<hydro::WaveComponent> jonswap(double hs, double tp, double gamma, double w_lo, double w_hi, double repeat) {
  hydro::WaveSystem s;
  s.kind = hydro::WaveKind::jonswap;
  s.height_m = hs;
  s.period_s = tp;
  s.gamma = gamma;
  s.omega_min_rads = w_lo;
  s.omega_max_rads = w_hi;
  hydro::SeaEnvironment env;
  env.depth_m = 200.0;
  return hydro::discretise({s}, env, {repeat, 11});
}
}  // namespace

TEST(WaveDriftFull, ReadsTheWholeQtfInSiUnits) {
  const hydro::DriftQtf& q = oc4_qtf();
  ASSERT_EQ(q.omega_rads.size(), 56u);  // periods 25.133 ... 2.0944 s (0.25 ... 3.0 rad/s)
  EXPECT_DOUBLE_EQ(q.omega_rads.front(), w_of(25.133));
  EXPECT_DOUBLE_EQ(q.omega_rads.back(), w_of(2.0944));
  ASSERT_EQ(q.blocks.size(), 1u);  // BETA1 = BETA2 = 0 only
  const auto& b = q.blocks[0];
  // Row "0.78540E+01 0.89760E+01 0 0 I |F| phase Re Im": I = 1 Re 2.50443 Im -0.189086,
  // I = 3 3.51663 -0.0989204, I = 5 23.8399 41.6474 (x rho g, ULEN = 1 m).
  auto v = q.value(b, w_of(7.854), w_of(8.976));
  EXPECT_NEAR(std::abs(v[0] - kRhoG * cd(2.50443, -0.189086)), 0.0, 1e-9 * kRhoG);
  EXPECT_NEAR(std::abs(v[2] - kRhoG * cd(3.51663, -0.0989204)), 0.0, 1e-9 * kRhoG);
  EXPECT_NEAR(std::abs(v[4] - kRhoG * cd(23.8399, 41.6474)), 0.0, 1e-8 * kRhoG);
  // The mirror pair (PER1 = 8.976, PER2 = 7.854) is not in the file (WAMIT writes PER1 <= PER2):
  // the conjugate.
  const auto m = q.value(b, w_of(8.976), w_of(7.854));
  for (int d = 0; d < 6; ++d) EXPECT_EQ(m[d], std::conj(v[d]));
  // Corner "0.20944E+01 0.25133E+02": I = 1 18.5767 + 5.94979i, I = 5 -24.2185 + 6.97717i.
  v = q.value(b, w_of(2.0944), w_of(25.133));
  EXPECT_NEAR(std::abs(v[0] - kRhoG * cd(18.5767, 5.94979)), 0.0, 1e-9 * kRhoG);
  EXPECT_NEAR(std::abs(v[4] - kRhoG * cd(-24.2185, 6.97717)), 0.0, 1e-8 * kRhoG);
  // ULEN = 2 m: forces x rho g ULEN, moments x rho g ULEN^2.
  const hydro::DriftQtf q2 = io::read_wamit_qtf(kQtf, 2.0, kRho, kG);
  v = q2.value(q2.blocks[0], w_of(7.854), w_of(8.976));
  EXPECT_NEAR(v[0].real(), 2.0 * kRhoG * 2.50443, 1e-9 * kRhoG);
  EXPECT_NEAR(v[4].imag(), 4.0 * kRhoG * 41.6474, 1e-8 * kRhoG);
}

TEST(WaveDriftFull, RegularWaveMeanDriftEqualsTheDiagonalForFullAndNewman) {
  // a = 1 m at T = 7.854 s: the constant a^2 Q(w, w), "0.78540E+01 0.78540E+01": surge 4.06066,
  // heave 4.34934, pitch 31.3052 (x rho g).
  std::vector<hydro::WaveComponent> c(1);
  c[0] = {1.0, w_of(7.854), 0.0, 0.3, 0.0};
  const hydro::WaveDrift full(oc4_qtf(), c, 100.0, 0.05);
  const hydro::WaveDrift newman(io::read_wamit_mean_drift(kQtf, 1.0, kRho, kG), c, 100.0, 0.05);
  for (double t : {0.0, 12.3, 99.0}) {
    EXPECT_NEAR(full.loads(t)(0), kRhoG * 4.06066, 1e-12 * kRhoG);
    EXPECT_NEAR(full.loads(t)(2), kRhoG * 4.34934, 1e-12 * kRhoG);
    EXPECT_NEAR(full.loads(t)(4), kRhoG * 31.3052, 1e-11 * kRhoG);
    for (int d : {0, 2, 4}) EXPECT_NEAR(full.loads(t)(d), newman.loads(t)(d), 1e-12 * kRhoG);
  }
}

TEST(WaveDriftFull, BichromaticSeasMatchTheClosedFormWithTheFilesPair) {
  // a1 = 1 m at T1 = 7.854 s (w1 = 0.8 rad/s), phase 0.3; a2 = 0.7 m, phase -1.1, at
  //  (a) T2 = 8.976 s (0.7 rad/s; commensurate with w1: the FFT path, a refined table step), rows
  //      "7.854 7.854" (4.06066 | 31.3052), "8.976 8.976" (1.00537 | 18.5614),
  //      "7.854 8.976" (2.50443 - 0.189086i | 23.8399 + 41.6474i) for surge | pitch;
  //  (b) T2 = 9.6664 s (0.65 rad/s, not commensurate to 1e-10: the direct phasor sum), rows
  //      "9.6664 9.6664" (0.305172 | 11.0670), "7.854 9.6664" (2.02362 - 0.578148i | 17.9783 + 65.8647i).
  struct Case {
    double t2, q22[2];
    cd q12[2];
    bool fft;
  };
  for (const Case& k : {Case{8.976, {1.00537, 18.5614}, {cd(2.50443, -0.189086), cd(23.8399, 41.6474)}, true},
                        Case{9.6664, {0.305172, 11.0670}, {cd(2.02362, -0.578148), cd(17.9783, 65.8647)}, false}}) {
    std::vector<hydro::WaveComponent> c(2);
    c[0] = {1.0, w_of(7.854), 0.0, 0.3, 0.0};
    c[1] = {0.7, w_of(k.t2), 0.0, -1.1, 0.0};
    const hydro::WaveDrift d(oc4_qtf(), c, 400.0, 0.05);
    if (k.fft) EXPECT_LT(d.step_s(), 0.05);
    else EXPECT_EQ(d.step_s(), 0.05);
    const cd A1 = std::polar(1.0, 0.3), A2 = std::polar(0.7, -1.1);
    const double q11[2] = {4.06066, 31.3052};
    for (int step : {0, 17, 400, 3999, 7000}) {
      const double t = step * d.step_s();
      for (int j = 0; j < 2; ++j) {
        const double ref = kRhoG * (q11[j] + 0.49 * k.q22[j] +
                                    2.0 * (A1 * std::conj(A2) * k.q12[j] * std::polar(1.0, (c[0].omega_rads - c[1].omega_rads) * t)).real());
        EXPECT_NEAR(d.loads(t)(j == 0 ? 0 : 4), ref, 1e-11 * kRhoG * 100.0) << k.t2 << " t " << t;
      }
    }
  }
}

TEST(WaveDriftFull, IrregularSeaMatchesTheDoubleSumOfTheDefinition) {
  // JONSWAP Hs 6 m Tp 10 s on 0.25 ... 1.6 rad/s, 500 s repeat period (108 components; FFT path)
  // against F(t) = Re sum_i sum_j A_i conj(A_j) Q(w_i, w_j) e^{i (w_i - w_j) t} over all ordered
  // pairs, at times past the repeat period too.
  const auto comps = jonswap(6.0, 10.0, 0.0, 0.25, 1.6, 500.0);
  const hydro::DriftQtf& q = oc4_qtf();
  const hydro::WaveDrift d(q, comps, 1300.0, 0.25);
  ASSERT_LT(d.step_s(), 0.25);
  Vec6 worst = Vec6::Zero(), scale = Vec6::Zero();
  for (int step : {0, 1001, 2222, 2500, 5003}) {
    const double t = step * d.step_s();
    Eigen::Matrix<double, 6, 1> ref = Eigen::Matrix<double, 6, 1>::Zero();
    for (const auto& a : comps)
      for (const auto& b : comps) {
        const auto Q = q.value(q.blocks[0], a.omega_rads, b.omega_rads);
        const cd f = std::polar(a.amplitude_m * b.amplitude_m, a.phase_rad - b.phase_rad + (a.omega_rads - b.omega_rads) * t);
        for (int k = 0; k < 6; ++k) ref(k) += (f * Q[k]).real();
      }
    worst = worst.cwiseMax((d.loads(t) - ref).cwiseAbs());
    scale = scale.cwiseMax(ref.cwiseAbs());
  }
  EXPECT_GT(scale(0), 1e5);
  // Rounding only (measured ~1e-13 of each DOF's largest value).
  for (int k = 0; k < 6; ++k) EXPECT_LT(worst(k), 1e-11 * scale(k)) << k << " scale " << scale(k);
}

TEST(WaveDriftFull, NarrowBandMeanIsTheSumOfTheDiagonalTermsAsNewmans) {
  // A peaked JONSWAP (Hs 4 m, Tp 9 s, gamma 7, 0.55 ... 0.9 rad/s), 1200 s repeat period: over one
  // repeat period the difference-frequency terms average out, so the mean is sum a_i^2 T(w_i) with
  // T the file's diagonal (the mean-drift reader and Newman's interpolation, independent of the
  // full QTF's code), for both methods.
  const auto comps = jonswap(4.0, 9.0, 7.0, 0.55, 0.9, 1200.0);
  const hydro::DriftCoefficients diag = io::read_wamit_mean_drift(kQtf, 1.0, kRho, kG);
  const hydro::WaveDrift full(oc4_qtf(), comps, 1200.0, 0.25);
  const hydro::WaveDrift newman(diag, comps, 1200.0, full.step_s());
  const auto n = static_cast<int>(std::lround(1200.0 / full.step_s()));
  Vec6 sum = Vec6::Zero();
  for (const auto& c : comps) sum += c.amplitude_m * c.amplitude_m * hydro::WaveDrift::coefficient(diag.headings[0], c.omega_rads);
  Vec6 mf = Vec6::Zero(), mn = Vec6::Zero();
  double var_f = 0.0, var_n = 0.0;
  for (int k = 0; k < n; ++k) {
    mf += full.loads(k * full.step_s()) / n;
    mn += newman.loads(k * full.step_s()) / n;
  }
  for (int k = 0; k < n; ++k) {
    var_f += std::pow(full.loads(k * full.step_s())(0) - mf(0), 2) / n;
    var_n += std::pow(newman.loads(k * full.step_s())(0) - mn(0), 2) / n;
  }
  for (int d : {0, 2, 4}) {
    EXPECT_NEAR(mf(d), sum(d), 1e-9 * std::abs(sum(d))) << d;
    EXPECT_NEAR(mn(d), sum(d), 1e-9 * std::abs(sum(d))) << d;
  }
  EXPECT_GT(sum(0), 1e4);
  std::printf("narrow band: mean surge drift %.4g N; slow-drift std full %.4g N, newman %.4g N\n", sum(0),
              std::sqrt(var_f), std::sqrt(var_n));
}

TEST(WaveDriftFull, CaseLevelRunAndBadInput) {
  const fs::path src = fs::path(FOWT_SOURCE_DIR) / "cases" / "oc4";
  const fs::path dir = fs::temp_directory_path() / ("fowt_drift_full_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string plat = (src / "oc4_platform.yaml").string();
  auto write_case = [&](const std::string& name, const std::string& waves, const std::string& drift, double t_end) {
    std::ofstream(dir / name) << "fowtsim: 1\n"
                                 "environment: {water_depth: 200, waves: [" << waves << "]}\n"
                                 "platform: {file: " << plat << ", wave_drift: " << drift << "}\n"
                                 "mooring: " << (src / "oc4_mooring.yaml").string() << "\n"
                                 "simulation: {dt: 0.05, t_end: " << t_end << ", ramp: {type: half_cosine, duration: 10}}\n"
                                 "outputs: {channels: [Time, HydroDriftFxi]}\n";
    return (dir / name).string();
  };
  const std::string regular = "{type: regular, height: 2, period: 7.854}";
  // A regular wave through the case reader and the run: after the ramp, rho g A^2 Q(w, w) =
  // 10,052 x 4.06066 N (marin_semi.12d).
  {
    const io::LoadedCase lc = io::load_case(write_case("ok.yaml", regular, "{qtf: " + kQtf + ", method: full}", 20.0));
    analysis::Simulation sim(lc.system);
    test::CaptureSink out;
    sim.run(out);
    EXPECT_NEAR(out.rows.back()[1], kRhoG * 4.06066, 1e-9 * kRhoG);
  }
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto has = [](const std::string& m, const std::string& part) {
    EXPECT_NE(m.find(part), std::string::npos) << "missing '" << part << "' in: " << m;
  };
  // The file's headings (0 only) do not cover a sea travelling towards 30 deg.
  {
    const io::LoadedCase lc = io::load_case(write_case("dir.yaml", "{type: regular, height: 2, period: 7.854, direction_deg: 30}",
                                                       "{qtf: " + kQtf + ", method: full}", 10.0));
    const std::string m = message([&] { analysis::Simulation s(lc.system); });
    has(m, kQtf + " (platform.wave_drift.qtf, method full): no QTF for waves travelling towards 30 deg; the file has the headings 0 deg");
  }
  // An unknown method.
  {
    const std::string f = write_case("method.yaml", regular, "{qtf: " + kQtf + ", method: fulll}", 10.0);
    has(message([&] { io::load_case(f); }), f + ":3: platform.wave_drift.method: unknown value 'fulll'; expected one of: newman, full");
  }
  // A file with the diagonal only (the first six rows of marin_semi.12d: T = 25.133 s).
  {
    std::ifstream in(kQtf);
    std::ofstream o(dir / "diag.12d");
    std::string line;
    for (int k = 0; k < 7 && std::getline(in, line); ++k) o << line << "\n";
  }
  {
    const std::string f = write_case("diag.yaml", regular, "{qtf: diag.12d, method: full}", 10.0);
    const std::string m = message([&] { io::load_case(f); });
    has(m, f + ":3: platform.wave_drift.qtf: " + (dir / "diag.12d").string() + ": no off-diagonal pairs (PER1 != PER2)");
    // ... which newman reads.
    EXPECT_NO_THROW(io::load_case(write_case("diag_newman.yaml", regular, "{qtf: diag.12d}", 10.0)));
  }
  // A pair missing in both orders.
  std::ofstream(dir / "gap.12d") << "title\n"
                                    "10 10 0 0 1 1 0 1 0\n"
                                    "8 8 0 0 1 1 0 1 0\n"
                                    "6 6 0 0 1 1 0 1 0\n"
                                    "8 10 0 0 1 1 0 1 0\n"
                                    "6 8 0 0 1 1 0 1 0\n";
  {
    const std::string f = write_case("gap.yaml", regular, "{qtf: gap.12d, method: full}", 10.0);
    has(message([&] { io::load_case(f); }), ": no QTF entry for PER1 = 10 s, PER2 = 6 s, BETA1 = 0 deg, BETA2 = 0 deg, nor for its mirror pair");
  }
  // max_difference is for method full only.
  {
    const std::string f = write_case("cut.yaml", regular, "{qtf: " + kQtf + ", max_difference: 0.5}", 10.0);
    has(message([&] { io::load_case(f); }), f + ":3: platform.wave_drift.max_difference: applies to method: full only");
  }
  fs::remove_all(dir);
}
