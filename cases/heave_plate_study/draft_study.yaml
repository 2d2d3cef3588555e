fowtsim_sweep: 1
title: 10 MW semi (heave-plate study design 3) with the DTU 10 MW operating at the site, draft 17-21 m with the ballast from the draft, linear screening then 600 s runs
# Issue #9's draft study of the best design, design 3, carrying the floating DTU 10 MW, moored, at the
# site (site_screening.yaml). The base case solves the draft for the system's 14,710 t (26.2 m at the
# site); here the draft is the parameter and the water ballast follows from it:
#   ballast = rho V(draft) - structure - payload,
# with design3_platform.yaml's structure (3,760.9 t, its cog and radii) and payload (tower, RNA and
# the lines' vertical pull, 1,845.5 t), so `mass: {ballast: from_draft, ...}` replaces the base case's
# mass block. A shallower draft means less ballast (a lighter system) and a higher centre of gravity.
# Run: build/bin/fowtsim sweep cases/heave_plate_study/draft_study.yaml -o out/draft --plot --threads 2
# What to look at: out/draft/summary.csv: period_heave_s, period_pitch_s, sig_heave_m, sig_pitch_deg,
# equilibrium_pitch_deg (the mean pitch in the thrust) against draft_m; PtfmHeave_std_m,
# PtfmPitch_std_deg, TwrBsMyt_max, FAIRTEN2_max from the runs.
base: site_screening.yaml
parameters:
  - name: draft_m
    set: platform.semi.offset_columns.draft
    values: [17, 18, 19, 20, 21]
  - name: mass
    set: platform.semi.mass
    values: [{ballast: from_draft, payload: 1845464,
              structure: {mass: 3760937, cog_above_keel: 10.632, radii_of_gyration: [36.63, 36.63, 47.13]}}]
  - name: fairleads   # fixed to the structure, where design 3 has them (z = -14 m at its 26.2 m draft)
    set: platform.semi.fairleads
    values: [{above_keel: 12.2}]
stages:
  linear: {}
  time_domain:
    t_end: 600
    start: 100
    channels: [PtfmSurge, PtfmHeave, PtfmPitch, TwrBsMyt, FAIRTEN2]
