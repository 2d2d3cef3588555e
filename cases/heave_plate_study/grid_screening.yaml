fowtsim_sweep: 1
title: 10 MW semi (heave-plate study design 3) with the DTU 10 MW operating at the site, heave-plate diameter x thickness grid, linear screening then 600 s runs
# Issue #9's wider grid around the published designs: heave-plate (base column) diameter 20-32 m x
# thickness 6-20 % of the column height h, on design 3 (h 30 m, offset columns 12 m at 41 m) carrying
# the floating DTU 10 MW, moored, at the site (site_screening.yaml: 10.5 m/s with shear, JONSWAP
# Hs 5 m Tp 10.5 s, current 0.78 m/s, tide +3.5 m). The system's 14,710 t is held: each design's
# draft is solved, the ballast adjusts. 7 x 8 = 56 designs.
# Linear stage: the operating point, natural periods (rotor damping included), RAO peaks
# (0.005-0.35 Hz, the site's heading) and significant responses in the site sea. Designs whose heave
# and pitch periods stay above 20 s (out of the wave band), whose significant heave is below 1.5 m
# and whose mean pitch is downwind go on to a 600 s coupled run at the site (statistics after 100 s).
# Small plates cannot float the system (rows `failed: ... it sinks`), and some thin ones have no
# operating equilibrium (the thrust pitches a column top to the waterline: `failed: static
# equilibrium did not converge`, as design 5 in README.md).
# Run: build/bin/fowtsim sweep cases/heave_plate_study/grid_screening.yaml -o out/grid --plot --threads 2
# (linear stage ~1 s per design; each time-domain run ~1 min on one core)
# What to look at: out/grid/summary.csv and summary.png / summary_contours.png: period_heave_s and
# sig_heave_m against the plate diameter and thickness; which designs passed to the time domain and
# their PtfmHeave/PtfmPitch std, TwrBsMyt and fairlead tension maxima.
base: site_screening.yaml
parameters:
  - name: plate_diameter_m
    set: platform.semi.offset_columns.base.diameter
    values: [20, 22, 24, 26, 28, 30, 32]
  - name: plate_height_fraction
    set: platform.semi.offset_columns.base.height_fraction
    values: [0.06, 0.08, 0.10, 0.12, 0.14, 0.16, 0.18, 0.20]
  - name: fairleads   # fixed to the structure, where design 3 has them (z = -14 m at its 26.2 m draft)
    set: platform.semi.fairleads
    values: [{above_keel: 12.2}]
stages:
  linear: {}
  time_domain:
    t_end: 600
    start: 100
    channels: [PtfmSurge, PtfmHeave, PtfmPitch, TwrBsMyt, FAIRTEN2]
    # equilibrium_pitch_deg >= 0: the thrust pitches the platform downwind; designs with little
    # freeboard also have an equilibrium pitched upwind with a column top under water (found by the
    # static solve for some of them), not one a platform reaches from rest.
    when: ["period_heave_s >= 20", "period_pitch_s >= 20", "sig_heave_m <= 1.5", "equilibrium_pitch_deg >= 0"]
