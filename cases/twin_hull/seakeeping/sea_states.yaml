fowtsim_sweep: 1
title: Twin-hull semi, ITTC sea states SS4, SS5, SS6 in seven headings, 1 h each (issue #10)
# The model test's irregular programme at full scale: ITTC two-parameter seas SS4 (H1/3 1.88 m,
# T1 8.8 s), SS5 (3.25 m, 9.7 s), SS6 (5.00 m, 12.4 s), headings 0 (following) to 180 (head) in
# 30 deg steps (fowtsim's direction_deg for the bow at +x, see regular_wave.yaml): 21 runs of 1 h
# on the four lumped-mass lines. Each run's statistics after 300 s, its spectral peak, mean
# zero-crossing period and most probable 3 h maximum (<ch>_mpm3h_<unit>) are in the summary, and
# the runs' .out files are kept in OUTPUT/designs/ for `fowtsim stats --exceedance` and `fowtsim psd`.
# Run: build/bin/fowtsim sweep cases/twin_hull/seakeeping/sea_states.yaml -o out/seas
# (21 h of simulated time on lumped-mass lines: 16.4 min on 2 cores, bench/seakeeping_studies.sh).
base: ittc_sea.yaml
parameters:
  - name: sea_state
    set: environment.waves
    values: [[{type: ittc, h13: 1.88, t1: 8.8}], [{type: ittc, h13: 3.25, t1: 9.7}], [{type: ittc, h13: 5.00, t1: 12.4}]]
  - name: heading_deg
    set: environment.waves.0.direction_deg
    values: [0, 30, 60, 90, 120, 150, 180]
stages:
  time_domain:
    start: 300
    keep_outputs: true
    channels: [Wave1Elev, PtfmSurge, PtfmSway, PtfmHeave, PtfmRoll, PtfmPitch, PtfmYaw, FAIRTEN1, FAIRTEN2, FAIRTEN3, FAIRTEN4]
