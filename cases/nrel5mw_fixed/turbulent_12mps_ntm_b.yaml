fowtsim: 1
title: Land-based NREL 5 MW in IEC class B normal turbulence at 12 m/s (fowtsim's own generator), baseline controller
# The wind of OpenFAST's 5 MW WTurb decks (TurbSim 90m_12mps_twr.inp: IECKAI, class B, NTM, 12 m/s at
# 90 m, power law 0.2), generated in memory by fowtsim (docs/wind.md, type: turbulent): the grid
# covers the rotor (2.3 R square, 31 x 31 points, with the tower line), the field spans t_end plus
# the grid's convection time. The same statistics as TurbSim's field, not the same samples.
# What to look at: Wind1VelX (the hub-height u: TI about 17 %), GenPwr, BldPitch1, TwrBsMyt, RootMyc1.
environment: {water_depth: 50, gravity: 9.80665}
wind: {type: turbulent, speed_mps: 12, turbulence_class: B, shear_exponent: 0.2, seed: 13428}
tower: ../../turbines/nrel5mw/tower_land.yaml
rotor: ../../turbines/nrel5mw/rotor_land.yaml
simulation:
  dt: 0.025
  t_end: 60
  integrator: {type: hht, alpha: -0.05}
  initial: {equilibrium: true}
outputs:
  channels: [Time, RotSpeed, GenSpeed, BldPitch1, GenTq, GenPwr, RotThrust, RtVAvgxh, Azimuth, TTDspFA, TwrBsMyt, RootMyc1, Wind1VelX, Wind1VelY, Wind1VelZ]
