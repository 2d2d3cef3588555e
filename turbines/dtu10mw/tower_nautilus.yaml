# DTU 10 MW floating tower of the NAUTILUS-10 semi (TowerBsHt 7.667 m above the SWL, TowerHt 114.667 m:
# 107 m long) with the rotor-nacelle assembly as a rigid body on top; hub 118.04 m above the SWL.
# A `tower:` section (docs/case_format.md); paths are relative to this file. Every number is from the
# LIFES50+ FAST v8.16 deck of the DTU 10 MW on NAUTILUS-10 [NAU] (DTU Wind Energy, 2018;
# data/dtu10mw/platform/nautilus10/.../0_static/DTU_10MW_NAUTILUS_GoM_ElastoDyn.dat and
# Tower/DTU_10MW_NAUTILUS_GoM_ElastoDyn_Tower.dat; turbines/dtu10mw/README.md):
#  - tower: 30 stations, 11,145 -> 5,412 kg/m, 879.4 t (LIFES50+ D4.2: 879,381 kg), 1.9 % / 10 % damping;
#  - RNA: as the land tower's (tower_land.yaml) except NacMass 446,006.25 kg ([NAU]; [B8] has 446,036.25).
#    The blade file is [B8]'s: the same BMassDen as [NAU]'s blade file (only the damping differs).
# On another platform put the base where its deck is: `tower: {file: .../tower_nautilus.yaml, base: [0, 0, z]}`.
table: DTU_10MW_NAUTILUS_GoM_ElastoDyn_Tower.dat
base: [0, 0, 7.667]       # tower base in the platform body frame [m] (TowerBsHt)
height: 107.0             # tower base to tower top [m] (TowerHt - TowerBsHt = 114.667 - 7.667)
n_elements: 20
modes: {fore_aft: 2, side_side: 2}
# damping_ratio: from the table's TwrFADmp / TwrSSDmp (1.9 % first modes, 10 % second modes)
rna:
  elastodyn:
    twr2shft: 2.75
    overhang: -7.1
    shaft_tilt_deg: -5
    precone_deg: -2.5
    n_blades: 3
    blade_file: DTU_10MW_ElastoDyn_Blades.dat
    hub_radius: 2.8
    tip_radius: 89.2
    hub_mass: 105520
    hub_inertia: 325670.9
    nacelle_mass: 446006.25
    nacelle_cm: [2.687, 0, 2.45]
    nacelle_yaw_inertia: 7326346.45
