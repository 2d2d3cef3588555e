# NREL 5 MW rotor, drivetrain and the floating (OC3-Hywind detuned) baseline controller: a `rotor:` section.
# Geometry (hub radius 1.5 m, precone -2.5 deg, shaft tilt -5 deg, apex) comes from the tower
# section's `rna.elastodyn`; the rotor inertia about the shaft from its blades and hub.
# Sources: Jonkman et al. 2009, NREL/TP-500-38060 (gearbox 97:1, generator inertia 534.116 kg m^2
# on the HSS, efficiency 94.4 %, controller ch. 7); AeroDyn blade and airfoil files of OpenFAST's
# r-test (data/nrel5mw/README.md).
blade: NRELOffshrBsline5MW_AeroDyn_blade.dat
airfoils: [Airfoils/Cylinder1.dat, Airfoils/Cylinder2.dat, Airfoils/DU40_A17.dat, Airfoils/DU35_A17.dat,
           Airfoils/DU30_A17.dat, Airfoils/DU25_A17.dat, Airfoils/DU21_A17.dat, Airfoils/NACA64_A17.dat]
air_density: 1.225
bem: {tip_loss: true, hub_loss: true, tangential_induction: true, skew_correction: true}
drivetrain: {gearbox_ratio: 97, generator_inertia: 534.116, generator_efficiency: 0.944}
controller: {type: baseline, preset: nrel5mw_oc3_floating}
