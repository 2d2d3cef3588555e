// Øye's dynamic-stall decomposition (aero/dynamic_stall.hpp) of the eight NREL 5 MW polars
// (data/nrel5mw/Airfoils): f_st in [0, 1], Cl_fs continuous and bounded, the static
// polar recovered exactly in the steady state, alpha0 within 0.7 deg of the files' UA data (and
// Cl_alpha, the largest secant slope, within 25 % of their C_nalpha); the cylinders
// (Cl = 0) have no dynamic stall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aero/dynamic_stall.hpp"
#include "io/aerodyn_airfoil.hpp"

using namespace fowt;
using namespace fowt::aero;

namespace {
const std::string kRef = std::string(FOWT_REFERENCE_DIR) + "/nrel5mw/";
}

TEST(Nrel5mwDynamicStall, SeparationFunctionAndFullySeparatedLift) {
  const auto list = io::read_aerodyn_airfoil_list(kRef + "NRELOffshrBsline5MW_OC3Hywind_AeroDyn.dat");
  const auto afs = io::read_aerodyn_airfoils(list, kRef + "Airfoils");
  ASSERT_EQ(afs.size(), 8u);
  int active = 0;
  std::printf("  airfoil            alpha0 [deg] (file)   Cl_alpha [1/rad] (file C_nalpha)   max|Cl_fs|  max step\n");
  for (const auto& a : afs) {
    const AirfoilPolar p = a.polar();
    const SeparationPolar sp(p, DynamicStallOptions{});
    double max_fs = 0.0, max_step = 0.0, max_cl = 0.0, prev = sp.at(-kPi).cl_fs;
    for (int i = -36000; i <= 36000; ++i) {  // 0.005 deg samples
      const double al = i * 0.005 * kDegToRad;
      const SeparationValues v = sp.at(al);
      ASSERT_GE(v.f_st, 0.0) << p.name() << " " << al * kRadToDeg;
      ASSERT_LE(v.f_st, 1.0) << p.name() << " " << al * kRadToDeg;
      ASSERT_TRUE(std::isfinite(v.cl_fs));
      max_fs = std::max(max_fs, std::abs(v.cl_fs));
      max_step = std::max(max_step, std::abs(v.cl_fs - prev));
      max_cl = std::max(max_cl, std::abs(p.at(al).cl));
      prev = v.cl_fs;
    }
    for (std::size_t i = 0; i < p.alpha_rad().size(); ++i) {
      const SeparationValues v = sp.at(p.alpha_rad()[i]);
      // Steady state (f = f_st): the static polar; where f_st in (0, 1) also Øye's form exactly.
      EXPECT_NEAR(SeparationPolar::dynamic_cl(p.cl()[i], v.f_st, v), p.cl()[i], 1e-14);
      if (v.f_st > 0.0 && v.f_st < 1.0) {
        EXPECT_NEAR(v.f_st * v.cl_inv + (1.0 - v.f_st) * v.cl_fs, p.cl()[i], 1e-12) << p.name();
      }
    }
    std::printf("  %-18s %7.2f (%6.2f)        %6.3f (%6.3f)                     %6.3f     %.4f\n", p.name().substr(p.name().rfind('/') + 1).c_str(),
                sp.alpha0_rad() * kRadToDeg, a.ua.alpha0_rad * kRadToDeg, sp.cl_alpha_per_rad(), a.ua.c_nalpha_per_rad, max_fs,
                max_step);
    const bool lifting = std::any_of(p.cl().begin(), p.cl().end(), [](double c) { return std::abs(c) > 1e-9; });
    if (!lifting) {
      EXPECT_FALSE(sp.active()) << p.name();  // the cylinders
      continue;
    }
    ASSERT_TRUE(sp.active()) << p.name();
    ++active;
    // NACA64_A17: the file gives alpha0 = -4.43 deg, its table crosses Cl = 0 at -3.84 deg.
    EXPECT_NEAR(sp.alpha0_rad(), a.ua.alpha0_rad, 0.7 * kDegToRad) << p.name();
    EXPECT_NEAR(sp.cl_alpha_per_rad(), a.ua.c_nalpha_per_rad, 0.25 * a.ua.c_nalpha_per_rad) << p.name();
    EXPECT_LT(max_fs, 1.5 * max_cl) << p.name();  // bounded by the static lift
    EXPECT_LT(max_step, 0.01) << p.name();         // continuous: no jump between 0.005 deg samples
  }
  EXPECT_EQ(active, 6);
}
