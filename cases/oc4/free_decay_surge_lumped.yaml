fowtsim: 1
title: OC4 DeepCwind semi, free decay in surge with lumped-mass mooring lines
# Same as free_decay_surge.yaml with the three chains as lumped-mass dynamic lines (20 segments
# each, MoorDyn-style: data/oc4semi/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat,
# Cd 2.0 / Ca 0.8 normal, 0.4 / 0.25 axial, seabed 3e6 Pa/m, 3e5 Pa s/m, BA/-zeta = -1).
# What to look at: PtfmSurge against free_decay_surge.yaml (line drag adds damping; the period is
# nearly the same), FAIRTEN1..3 (dynamic tension above the quasi-static one).
environment:
  water_depth: 200
  water_density: 1025
  gravity: 9.80665
platform: oc4_platform.yaml
tower: ../../turbines/nrel5mw/tower_oc4.yaml
mooring:
  model: lumped_mass
  n_segments: 20
  seabed_friction: 1.0
  line_types:
    - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8, cd: 2.0, ca: 0.8, cd_axial: 0.4, ca_axial: 0.25}
  lines:
    - {name: line1, type: chain, anchor: [418.8, 725.383, -200], fairlead: [20.434, 35.393, -14], length: 835.35}
    - {name: line2, type: chain, anchor: [-837.6, 0, -200], fairlead: [-40.868, 0, -14], length: 835.35}
    - {name: line3, type: chain, anchor: [418.8, -725.383, -200], fairlead: [20.434, -35.393, -14], length: 835.35}
simulation:
  dt: 0.05
  t_end: 600
  integrator: {type: hht, alpha: -0.05}
  initial: {surge: 10.0}
outputs:
  channels: [Time, PtfmSurge, PtfmSway, PtfmHeave, PtfmPitch, PtfmYaw, FAIRTEN1, FAIRTEN2, FAIRTEN3, ANCHTEN2]
