#pragma once
/// \file Tower-specific helpers on top of BeamModel: the section properties ElastoDyn does not give
/// (torsion, axial, polar inertia) from those it gives, and the rotor-nacelle assembly as a rigid
/// tip body from ElastoDyn's geometry and mass inputs.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "structure/beam_model.hpp"

namespace fowt::structure {

/// Material of a thin-walled circular steel tube. Defaults: the NREL 5 MW tower (Jonkman et al.
/// 2009, NREL/TP-500-38060, §6: E = 210 GPa, G = 80.8 GPa, effective density 8,500 kg/m^3 raised
/// from 7,850 for paint, bolts, welds and flanges).
struct TubeMaterial {
  double youngs_modulus_Pa = 210e9;
  double shear_modulus_Pa = 80.8e9;
  double density_kgm3 = 8500.0;
};

/// A thin-walled tube's section from its mass per length m and bending stiffness EI (ElastoDyn
/// gives only these): A = m/rho, I = EI/E, J = 2 I, so EA = E m/rho, GJ = 2 G EI/E, polar mass
/// inertia per length rho J = 2 rho EI/E. With the NREL 5 MW tower base (m = 5,590.87 kg/m,
/// EI = 6.14343e11 N m^2) this gives GJ = 4.73e11 N m^2, EA = 1.38e11 N and a bending mass
/// inertia of 24,866 kg m, the BModes tower table NREL distributes. Uses the mean of the two EIs
/// for J (they are equal for a circular tube).
BeamSection thin_tube_section(double mass_per_length_kgm, double ei_x_Nm2, double ei_y_Nm2,
                              const TubeMaterial& mat = {});

/// One blade of a rigid rotor, reduced to a straight line of mass from the apex.
struct RigidBladeLine {
  double mass_kg = 0.0;
  double first_moment_apex_kgm = 0.0;   ///< integral of m(r) r dr, r from the rotor apex [kg m]
  double second_moment_apex_kgm2 = 0.0; ///< integral of m(r) r^2 dr [kg m^2]
};

/// A blade's mass line from a piecewise-linear mass per length m(f) at span fractions f (0 root,
/// 1 tip) over [hub_radius, tip_radius] from the apex (ElastoDyn's BlFract, HubRad, TipRad):
/// the exact integrals of m, m r and m r^2 of the piecewise-linear table.
RigidBladeLine blade_mass_line(const std::vector<double>& span_fraction, const std::vector<double>& mass_per_length_kgm,
                               double hub_radius_m, double tip_radius_m);

/// Rotor-nacelle assembly in ElastoDyn's terms (tower-top frame: x downwind, z up, origin on the
/// tower axis at the tower top; ElastoDyn signs: overhang < 0 = upwind rotor, shaft tilt < 0 and
/// precone < 0 as the NREL 5 MW input files give them: upwind end up, blades coned upwind).
struct RnaInput {
  double twr2shft_m = 0.0;          ///< Twr2Shft: tower top to the shaft along the yaw axis [m]
  double overhang_m = 0.0;          ///< OverHang: yaw axis to the rotor apex along the shaft [m]
  double shaft_tilt_rad = 0.0;      ///< ShftTilt (ElastoDyn sign) [rad]
  double precone_rad = 0.0;         ///< PreCone (ElastoDyn sign), the same for all blades [rad]
  double hub_radius_m = 0.0;        ///< HubRad: apex to blade root [m] (where the blade's mass line starts)
  int n_blades = 3;
  RigidBladeLine blade;             ///< each blade
  double hub_mass_kg = 0.0;         ///< HubMass, at the apex + HubCM along the shaft
  double hub_cm_m = 0.0;            ///< HubCM: apex to the hub mass, downwind along the shaft [m]
  double hub_inertia_kgm2 = 0.0;    ///< HubIner: about the shaft [kg m^2]
  double nacelle_mass_kg = 0.0;     ///< NacMass
  Vec3 nacelle_cm_m = Vec3::Zero(); ///< (NacCMxn, NacCMyn, NacCMzn) [m]
  double nacelle_yaw_inertia_kgm2 = 0.0;  ///< NacYIner: about the yaw (tower) axis [kg m^2]
  std::string blade_file;           ///< BldFile, resolved (empty: none named); the elastic blades read it
  double tip_radius_m = 0.0;        ///< TipRad [m] (0: not given)
};

/// The RNA as one rigid body on the tower top, as ElastoDyn sees it with the rotor locked and
/// rigid: blades as mass lines on their coned axes (azimuths 0, 360/n, ...; the tensor is then
/// independent of azimuth for n >= 3), the hub a point mass plus HubIner about the shaft, the
/// nacelle a point mass plus (NacYIner - m_nac (x^2 + y^2)) about the vertical through its cm.
/// Returns the tip body with cog and inertia about it in tower-top axes.
TipBody rna_tip_body(const RnaInput& rna);

/// Rotor apex position from the tower top: (OverHang cos t, 0, Twr2Shft - OverHang sin t), t = |tilt|
/// with the ElastoDyn sign convention above; the NREL 5 MW gives (-5.0000, 0, 2.4000) m.
Vec3 rotor_apex_m(const RnaInput& rna);

}  // namespace fowt::structure
