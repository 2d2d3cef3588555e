fowtsim: 1
title: OC4 DeepCwind semi (flexible tower, parked rigid RNA), JONSWAP Hs 6 m Tp 10 s, 1 h, with the second-order slow drift of the WAMIT QTF
# irregular_jonswap.yaml with the mean-drift coefficients of the OC4 WAMIT model
# (data/oc4semi/HydroData/marin_semi.12d, ULEN 1 m, heading 0 only: the sea travels
# along +x) and Newman's approximation for the slowly varying part (docs/case_format.md,
# platform.wave_drift). What to look at: PtfmSurge's mean and its low-frequency content (the surge
# mode at 113 s) against irregular_jonswap.yaml without the drift; HydroDriftFxi (mean and slow
# variation), FAIRTEN2 (the up-wave line, -x, carries the drift). Compare with
# `fowtsim psd OUT -c PtfmSurge` of both runs.
environment:
  water_depth: 200
  water_density: 1025
  gravity: 9.80665
  waves:
    - {type: jonswap, hs: 6.0, tp: 10.0, direction_deg: 0, cutoff_hz: [0.03, 0.35]}
  wave_repeat_period: 3600
platform: {file: oc4_platform.yaml, wave_drift: {qtf: ../../data/oc4semi/HydroData/marin_semi.12d, ulen: 1}}
tower: ../../turbines/nrel5mw/tower_oc4.yaml
mooring: oc4_mooring.yaml
simulation:
  dt: 0.05
  t_end: 3600
  seed: 20260101
  ramp: {type: exponential, duration: 30}
  integrator: {type: hht, alpha: -0.05}
outputs:
  channels: [Time, Wave1Elev, PtfmSurge, PtfmHeave, PtfmPitch, HydroDriftFxi, HydroDriftMyi, FAIRTEN1, FAIRTEN2, FAIRTEN3]
  decimation: 2
