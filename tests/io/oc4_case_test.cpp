// The OC4 DeepCwind case files (cases/oc4/) as a user runs them, against published and WAMIT
// reference values (data/oc4semi/).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/simulation.hpp"
#include "hydro/hull.hpp"
#include "io/case_file.hpp"

using namespace fowt;

namespace {

const std::string kCases = std::string(FOWT_SOURCE_DIR) + "/cases/oc4/";
constexpr double kRho = 1025.0, kG = 9.80665;

// WAMIT marin_semi.1, zero-frequency limit (PER = -1), redimensionalised with rho (L = 1).
constexpr double kA11 = kRho * 8.526887e3, kA33 = kRho * 1.462155e4, kA55 = kRho * 7.440574e6,
                 kA66 = kRho * 6.273170e6;
// WAMIT marin_semi.hst, redimensionalised with rho g.
constexpr double kC33 = kRho * kG * 3.800615e2, kC55 = kRho * kG * -3.787527e4;

}  // namespace

TEST(Oc4Case, HydrostaticsMatchWamitAndPtfmVol0) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const hydro::Hydrostatics hs = hull.hydrostatics(RigidMotion{});
  // HydroDyn PtfmVol0 = 13,917 m^3 (from WAMIT's panel model): the strip members overlap at the
  // joints (not removed, as HydroDyn's JointOvrlp = 0), hence a small excess.
  EXPECT_NEAR(hs.volume_m3, 13917.0, 0.01 * 13917.0);
  const LinearContribution lc = hull.linearise(RigidMotion{});
  EXPECT_NEAR(lc.stiffness(2, 2), kC33, 0.01 * kC33);
  EXPECT_NEAR(lc.stiffness(4, 4), kC55, 0.02 * std::abs(kC55));
  EXPECT_NEAR(lc.stiffness(3, 3), kC55, 0.02 * std::abs(kC55));  // roll = pitch by symmetry (.hst)
}

// The case's strip coefficients (cases/oc4/oc4_platform.yaml): Ca = 1 on slender members, thin-disc
// axial added mass on the heave plates (physical), base-column transverse Ca calibrated to WAMIT's
// A11. Heave and pitch are therefore independent checks; surge is the calibration.
TEST(Oc4Case, LowFrequencyAddedMassVsWamit) {
  const io::LoadedCase c = io::load_case(kCases + "free_decay_heave.yaml");
  const hydro::Hull hull(c.system.hull, c.system.sea);
  const Mat6 A = hull.linearise(RigidMotion{}).mass;
  std::printf("OC4 case added mass: A11 %.4e (WAMIT %.4e)  A33 %.4e (%.4e)  A55 %.4e (%.4e)  A66 %.4e (%.4e)\n",
              A(0, 0), kA11, A(2, 2), kA33, A(4, 4), kA55, A(5, 5), kA66);
  EXPECT_NEAR(A(0, 0), kA11, 0.01 * kA11);   // calibrated
  EXPECT_NEAR(A(2, 2), kA33, 0.10 * kA33);   // issue #2: within 10%
  EXPECT_NEAR(A(4, 4), kA55, 0.10 * kA55);   // issue #2: within 10%
  EXPECT_NEAR(A(5, 5), kA66, 0.10 * kA66);
}
