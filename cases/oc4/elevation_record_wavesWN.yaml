fowtsim: 1
title: NREL 5 MW on the OC4 semi with WAMIT data in the r-test 5MW_OC4Semi_WSt_WavesWN's own waves (8 m/s)
# ../oc4_wamit/white_noise_8mps.yaml with the sea replaced by the one OpenFAST's baseline ran in:
# its Wave1Elev (the incident-wave elevation at the origin, 0.0125 s, 0-60 s; data/openfast_r_test/,
# from the r-test's .outb) as an `elevation_series` sea (docs/case_format.md, README "Waves from a
# measured elevation"). The two codes then see the same waves wave for wave, not just the same
# spectrum, so PtfmHeave, PtfmPitch, FAIRTEN* ... of this run and the baseline can be compared in
# time. What still differs is listed in ../oc4_wamit/white_noise_8mps.yaml (mooring model,
# flexible blades, the excitation's state-space fit).
# The record's 4801 samples are its period (60.0125 s; the run is 60 s, so it never repeats).
# No cut-off: all 2400 components, which reproduce every sample exactly. HydroDyn's WvLowCOff /
# WvHiCOff (0.05 - 0.25 Hz) would leave 12 components of a 60 s record (1/60 Hz apart) and change
# the elevation by up to 0.18 m (0.02 m inside 5-55 s); a cut at 1 Hz (cutoff_hz: [0, 1]) keeps 60
# and is within 2 mm inside 5-55 s, 0.075 m at the ends (the record's ends differ by 0.11 m).
# The components reach the record's Nyquist frequency (40 Hz), so the default kinematics-table step
# (a tenth of the shortest period, 2.5 ms) would make a 460 MB table; `wave_cache_dt: 0.0125`, the
# record's own step, keeps it at 100 MB (1.6 s of CPU for the run, against 0.75 s for the white-noise
# case it replays); the table still holds the exact sums at its samples.
environment:
  water_depth: 200
  water_density: 1025
  gravity: 9.80665
  waves:
    - {type: elevation_series, file: ../../data/openfast_r_test/OC4Semi_WSt_WavesWN_Wave1Elev.txt, direction_deg: 0}
wind: {type: steady, speed_mps: 8, reference_height_m: 90, shear_exponent: 0}
platform: ../oc4_wamit/oc4_wamit_platform.yaml
tower: ../../turbines/nrel5mw/tower_oc4.yaml
rotor:
  blade: ../../turbines/nrel5mw/NRELOffshrBsline5MW_AeroDyn_blade.dat
  airfoils: [../../turbines/nrel5mw/Airfoils/Cylinder1.dat, ../../turbines/nrel5mw/Airfoils/Cylinder2.dat,
             ../../turbines/nrel5mw/Airfoils/DU40_A17.dat, ../../turbines/nrel5mw/Airfoils/DU35_A17.dat,
             ../../turbines/nrel5mw/Airfoils/DU30_A17.dat, ../../turbines/nrel5mw/Airfoils/DU25_A17.dat,
             ../../turbines/nrel5mw/Airfoils/DU21_A17.dat, ../../turbines/nrel5mw/Airfoils/NACA64_A17.dat]
  air_density: 1.225
  bem: {tip_loss: true, hub_loss: true, tangential_induction: true, skew_correction: true}
  drivetrain: {gearbox_ratio: 97, generator_inertia: 534.116, generator_efficiency: 0.944}
  controller: {type: baseline, preset: nrel5mw_oc3_floating}
  initial: {rotor_speed_rpm: 9.0, pitch_deg: 0.0}
mooring: oc4_mooring.yaml
simulation:
  dt: 0.025
  t_end: 60
  wave_cache_dt: 0.0125
  integrator: {type: hht, alpha: -0.05}
  initial: {surge: 5.0, pitch_deg: 1.9}
outputs:
  channels: [Time, Wave1Elev, Wind1VelX, PtfmSurge, PtfmSway, PtfmHeave, PtfmRoll, PtfmPitch, PtfmYaw,
             RotSpeed, GenSpeed, BldPitch1, GenTq, GenPwr, RotThrust, RotTorq, TTDspFA, TTDspSS,
             TwrBsFxt, TwrBsMyt, YawBrTAxp, FAIRTEN1, FAIRTEN2, FAIRTEN3]
