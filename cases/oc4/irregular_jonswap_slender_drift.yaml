fowtsim: 1
title: OC4 DeepCwind semi (flexible tower, parked rigid RNA), JONSWAP Hs 6 m Tp 10 s, 1 h, with the slender-body second-order slow drift of the hull's members
# irregular_jonswap_drift.yaml without panel data: the mean-drift coefficients from the slender-body
# expressions of strip theory on the hull's own members (Rainey 1989/1995; docs/second_order.md),
# for the sea's heading (0), with the platform's first-order motion from the linear model of
# `fowtsim linear` (drag linearised for this sea), and Newman's approximation for the slowly
# varying part (docs/case_format.md, platform.wave_drift). By default the drift adds only the terms
# the time-domain strip model lacks (its own wetted-length, wedge and rotation terms are in the hull
# loads already); `terms: all` gives the QTF-like total, to compare HydroDriftFxi with
# irregular_jonswap_drift.yaml's (WAMIT QTF). What to look at: PtfmSurge, HydroDriftFxi. The members here have no MacCamy-Fuchs correction, so
# the columns' diffraction drift (WAMIT: 1-10 rho g m^2/m^2 at 5-9 s) is absent: strip theory
# without diffraction gives 0.01-0.05 rho g in that band, and the slow drift comes from the
# motions near the heave and pitch resonances (README, "Slow drift"). `maccamy_fuchs: true` on the
# columns in a copy of oc4_platform.yaml adds the diffraction phase (band 4.3-9 s: 1.45 x WAMIT).
environment:
  water_depth: 200
  water_density: 1025
  gravity: 9.80665
  waves:
    - {type: jonswap, hs: 6.0, tp: 10.0, direction_deg: 0, cutoff_hz: [0.03, 0.35]}
  wave_repeat_period: 3600
platform:
  file: oc4_platform.yaml
  wave_drift: {source: slender_body, frequencies_hz: {min: 0.03, max: 0.35, n: 65}, motions: true}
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
