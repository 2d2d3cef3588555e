fowtsim: 1
title: Heave-plate study (issue #9) - base case of the grid and draft sweeps, design 3 with the floating DTU 10 MW operating at the site
# The base case of grid_screening.yaml and draft_study.yaml: design3_operational.yaml's whole system
# (design 3 sized for the turbine and the site mooring, the DTU 10 MW operating in 10.5 m/s with shear,
# JONSWAP Hs 5 m Tp 10.5 s, current 0.78 m/s, tide +3.5 m; README.md for every assumption), with a
# `linear:` section for the screening stage and a 600 s run for the time-domain stage.
#  - Mass: the platform carries 14,710 t with the turbine (13,153.9 t of structure and ballast), and
#    the draft is solved for it plus the lines' vertical pull (design3_platform.yaml). A sweep that
#    changes the heave plate keeps that mass and re-solves the draft; draft_study.yaml sets the draft
#    and lets the ballast follow.
#  - Linear: the equilibrium in the mean wind, thrust and current, the rotor's aerodynamic damping and
#    stiffness linearised about it (docs/linear.md), the drag linearised for the site sea; RAOs in
#    the site's wave heading only (wind, waves and current are aligned along +x).
environment: site.yaml
wind: {type: steady, speed_mps: 10.5, reference_height_m: 118.04, shear_exponent: 0.14, surface_level_m: 3.5}
platform: design3_platform.yaml
tower: ../../turbines/dtu10mw/tower_nautilus.yaml
rotor: ../../turbines/dtu10mw/rotor_floating.yaml
mooring: mooring.yaml
simulation:
  dt: 0.025
  t_end: 600
  seed: 20261214
  ramp: {type: exponential, duration: 30}
  integrator: {type: hht, alpha: -0.05}
  initial: {equilibrium: true}
linear:
  frequencies_hz: {min: 0.005, max: 0.35, n: 200}
  headings_deg: [0]
outputs:
  channels: [Time, Wave1Elev, PtfmSurge, PtfmHeave, PtfmPitch, RotSpeed, GenPwr, RotThrust, TwrBsMyt,
             FAIRTEN1, FAIRTEN2, FAIRTEN3]
  decimation: 2
