fowtsim: 1
title: OC4 DeepCwind semi (flexible tower, parked rigid RNA), JONSWAP Hs 6 m Tp 10 s, 1 h, with the second-order slow drift of the full WAMIT QTF
# irregular_jonswap_drift.yaml with `method: full`: the off-diagonal difference-frequency terms
# of the OC4 WAMIT QTF (data/oc4semi/HydroData/marin_semi.12d, ULEN 1 m, heading 0
# only: the sea travels along +x) instead of Newman's approximation (docs/case_format.md,
# platform.wave_drift). Same sea (seed) as irregular_jonswap_drift.yaml: compare PtfmSurge's mean
# (the same mean drift) and standard deviation, HydroDriftFxi, and `fowtsim psd OUT -c PtfmSurge`
# (the 113 s surge mode) of the two runs.
environment:
  water_depth: 200
  water_density: 1025
  gravity: 9.80665
  waves:
    - {type: jonswap, hs: 6.0, tp: 10.0, direction_deg: 0, cutoff_hz: [0.03, 0.35]}
  wave_repeat_period: 3600
platform: {file: oc4_platform.yaml, wave_drift: {qtf: ../../data/oc4semi/HydroData/marin_semi.12d, ulen: 1, method: full}}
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
