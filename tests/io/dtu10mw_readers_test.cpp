// The OpenFAST readers on the DTU 10 MW files as staged in turbines/dtu10mw/ (copied unchanged from
// data/dtu10mw/openfast_landbased/, [B8] = Bing008/DTU-10MW-Landbased-OpenFAST-v3.3.0;
// only Cylinder_Aerodyn15.dat renamed to the Cylinder_AeroDyn15.dat the AeroDyn main file lists):
// the 40-node AeroDyn blade with its prebend (BlCrvAC), the six AeroDyn15 polars, the ElastoDyn
// blade (a 17-column table, columns found by name) and the land tower.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"
#include "io/aerodyn_airfoil.hpp"
#include "io/aerodyn_blade.hpp"
#include "io/elastodyn_blade.hpp"
#include "io/elastodyn_tower.hpp"

using namespace fowt;

namespace {

const std::string kDtu = std::string(FOWT_SOURCE_DIR) + "/turbines/dtu10mw/";
const std::string kStaged = std::string(FOWT_REFERENCE_DIR) + "/dtu10mw/openfast_landbased/";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Dtu10mwReaders, AeroDynBladeWithPrebend) {
  const auto b = io::read_aerodyn_blade(kDtu + "DTU_10MW_AeroDyn15_blade.dat", 6);
  const auto& n = b.blade.nodes;
  ASSERT_EQ(n.size(), 40u);  // NumBlNds 40 (the last row has no line end)
  EXPECT_DOUBLE_EQ(n.front().span_m, 0.0);
  EXPECT_DOUBLE_EQ(n.back().span_m, 86.3999);  // TipRad - HubRad = 89.2 - 2.8 = 86.4 m
  EXPECT_NEAR(n.front().twist_rad, 14.5 * kDegToRad, 1e-12);
  EXPECT_NEAR(n.back().twist_rad, -3.4280 * kDegToRad, 1e-12);
  EXPECT_DOUBLE_EQ(n.back().crv_ac_m, -3.3315);  // prebend at the tip (README: -3.33 m)
  EXPECT_DOUBLE_EQ(n.back().chord_m, 0.6);
  double cmax = 0;
  for (const auto& x : n) cmax = std::max(cmax, x.chord_m);
  EXPECT_DOUBLE_EQ(cmax, 6.2030);  // at 23.27 m span
  EXPECT_EQ(n.front().airfoil, 0);  // cylinder
  EXPECT_EQ(n.back().airfoil, 5);   // FFA-W3-241
  EXPECT_NO_THROW(b.blade.validate(6));
}

TEST(Dtu10mwReaders, AirfoilsOfTheAeroDynMainFile) {
  // The main file lists Airfoils/Cylinder_AeroDyn15.dat; [B8]'s file is Cylinder_Aerodyn15.dat (the
  // trap of the staged README): on a case-sensitive file system the list as staged does not open.
  const auto list = io::read_aerodyn_airfoil_list(kStaged + "Rotor/DTU_10MW_RWT_AeroDyn15.dat");
  ASSERT_EQ(list.names.size(), 6u);
  EXPECT_EQ(list.names[0], "Airfoils/Cylinder_AeroDyn15.dat");
  // The copies in turbines/dtu10mw/Airfoils carry the listed names.
  const auto afs = io::read_aerodyn_airfoils(list, kDtu + "Airfoils");
  ASSERT_EQ(afs.size(), 6u);
  for (const auto& a : afs) {
    EXPECT_DOUBLE_EQ(a.alpha_deg.front(), -180.0);
    EXPECT_DOUBLE_EQ(a.alpha_deg.back(), 180.0);
    EXPECT_NO_THROW((void)a.polar());
  }
  EXPECT_DOUBLE_EQ(afs[5].reynolds_millions, 10.0);  // FFA_W3_241: Re 10 million
}

TEST(Dtu10mwReaders, ElastoDynBladeColumnsByName) {
  // BlFract PitchAxis StrcTwst BMassDen FlpStff EdgStff GJStff EAStff Alpha FlpIner ... (17 columns):
  // the reader takes the five it needs by name, not by position.
  const io::ElastoDynBlade b = io::read_elastodyn_blade(kDtu + "DTU_10MW_ElastoDyn_Blades.dat");
  ASSERT_EQ(b.span_fraction.size(), 51u);
  EXPECT_DOUBLE_EQ(b.adj_mass, 1.0);
  EXPECT_DOUBLE_EQ(b.mass_per_length_kgm.front(), 1189.5);
  EXPECT_DOUBLE_EQ(b.mass_per_length_kgm.back(), 15.424);
  EXPECT_DOUBLE_EQ(b.twist_deg[5], 42.78353);  // StrcTwst, row 6 (PitchAxis there is 0.02043)
  EXPECT_DOUBLE_EQ(b.flap_stiffness_Nm2.front(), 61872000000.0);
  EXPECT_DOUBLE_EQ(b.edge_stiffness_Nm2.front(), 61012000000.0);
  // Blade mass, trapezoidal over the 86.4 m blade: 41,739 kg (data/dtu10mw/README.md).
  double m = 0;
  for (std::size_t i = 1; i < b.span_fraction.size(); ++i)
    m += 0.5 * (b.mass_per_length_kgm[i] + b.mass_per_length_kgm[i - 1]) *
         (b.span_fraction[i] - b.span_fraction[i - 1]) * 86.4;
  EXPECT_NEAR(m, 41739.0, 1.0);
}

TEST(Dtu10mwReaders, ElastoDynBladeHeaderWithSomeNamesMissingIsAnError) {
  const std::string head =
      "------- ELASTODYN V1.00.* INDIVIDUAL BLADE INPUT FILE --------------------------\n"
      "test\n"
      "---------------------- BLADE PARAMETERS ----------------------------------------\n"
      "2   NBlInpSt    - Number of blade input stations (-)\n"
      "          1   AdjBlMs     - Factor to adjust blade mass density (-)\n"
      "---------------------- DISTRIBUTED BLADE PROPERTIES ----------------------------\n";
  const std::string p = write_temp("dtu_blade_bad_header.dat", head +
                                                                   "BlFract PitchAxis StrcTwst BMassDen FlpStff\n"
                                                                   "(-) (-) (deg) (kg/m) (Nm^2)\n"
                                                                   "0 0 0 100 1e9\n1 0 0 10 1e8\n");
  try {
    (void)io::read_elastodyn_blade(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("EdgStff"), std::string::npos) << e.what();
  }
  // Names in another order are followed.
  const std::string q = write_temp("dtu_blade_reordered.dat", head +
                                                                  "BlFract BMassDen EdgStff StrcTwst FlpStff\n"
                                                                  "(-) (kg/m) (Nm^2) (deg) (Nm^2)\n"
                                                                  "0 100 2e9 5 1e9\n1 10 2e8 1 1e8\n");
  const io::ElastoDynBlade b = io::read_elastodyn_blade(q);
  EXPECT_DOUBLE_EQ(b.mass_per_length_kgm[0], 100.0);
  EXPECT_DOUBLE_EQ(b.twist_deg[0], 5.0);
  EXPECT_DOUBLE_EQ(b.flap_stiffness_Nm2[1], 1e8);
  EXPECT_DOUBLE_EQ(b.edge_stiffness_Nm2[0], 2e9);
}

TEST(Dtu10mwReaders, LandTower) {
  const io::ElastoDynTower t = io::read_elastodyn_tower(kDtu + "DTU_10MW_ElastoDyn_Tower.dat");
  EXPECT_EQ(t.n_stations, 20);
  EXPECT_DOUBLE_EQ(t.fa_damping_pct[0], 1.9);
  EXPECT_DOUBLE_EQ(t.fa_damping_pct[1], 10.0);
  EXPECT_DOUBLE_EQ(t.mass_per_length_kgm.front(), 8383.7);
  EXPECT_DOUBLE_EQ(t.fa_stiffness_Nm2.front(), 1.76736e12);
  // Tower mass over 115.63 m, trapezoidal: about 628.4 t (README, derived).
  double m = 0;
  for (std::size_t i = 1; i < t.height_fraction.size(); ++i)
    m += 0.5 * (t.mass_per_length_kgm[i] + t.mass_per_length_kgm[i - 1]) *
         (t.height_fraction[i] - t.height_fraction[i - 1]) * 115.63;
  EXPECT_NEAR(m, 628443.0, 300.0);
}
