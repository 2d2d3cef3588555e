fowtsim_sweep: 1
title: Twin-hull semi, regular-wave RAOs in seven headings at the model test's seven wavelengths (issue #10)
# The published 1:100 model-test programme at full scale: regular waves of height 3.25 m at
# lambda/L = 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0 with L = 104.5 m (deep water: T = sqrt(2 pi lambda / g); omega = 1.086,
# 0.887, 0.768, 0.687, 0.627, 0.580, 0.543 rad/s, i.e. T = 2 pi / omega below; the source tabulates
# the model-scale 10.86 ... 5.43 rad/s), headings 0 (following) to 180 (head) in 30 deg steps
# (= fowtsim's direction_deg for the bow at +x, regular_wave.yaml). 49 time-domain runs on the
# four lumped-mass lines, each fitted over whole periods from 150 s to 400 s.
# Run: build/bin/fowtsim sweep cases/twin_hull/seakeeping/rao_study.yaml -o out/rao --plot
# (3.8 minutes on 2 cores: bench/seakeeping_studies.sh). Table: out/rao/summary.csv, per design <channel>_rao_<unit>/m,
# <channel>_h1_phase_deg (lead over the wave at the origin) and FAIRTEN<k>_rao_N/m; compare with
# `fowtsim linear cases/twin_hull/seakeeping/regular_wave.yaml --set linear.headings_deg=[0,30,60,90,120,150,180]`.
base: regular_wave.yaml
parameters:
  - name: period_s
    set: environment.waves.0.period
    values: [5.7859, 7.0863, 8.1825, 9.1483, 10.0215, 10.8245, 11.5718]   # T = sqrt(2 pi lambda / g), lambda = (0.5 ... 2.0) x 104.5 m
  - name: heading_deg
    set: environment.waves.0.direction_deg
    values: [0, 30, 60, 90, 120, 150, 180]
stages:
  linear: {}        # the linear RAO at each design's wave (rao_<dof>_<unit>), dashed in summary_rao.png
  time_domain:
    start: 150
    channels: [PtfmSurge, PtfmSway, PtfmHeave, PtfmRoll, PtfmPitch, PtfmYaw, FAIRTEN1, FAIRTEN2, FAIRTEN3, FAIRTEN4]
