fowtsim_sweep: 1
title: Heave-plate study (issue #9) at its site with the floating DTU 10 MW - designs 1, 2, 3, 5, 6 operating and parked, time domain
# The published heave-plate designs (design*_platform.yaml; design 4 cannot float the 14,710 t) x the
# two conditions of the issue, operational (rotor_floating.yaml, controller dtu10mw_nautilus_floating)
# and parked (rotor_parked.yaml: feathered, idling), at the site (site.yaml: 200 m, tide +3.5 m,
# JONSWAP Hs 5 m Tp 10.5 s, current 0.78 m/s; steady 10.5 m/s wind, shear 0.14) with the site mooring
# (mooring.yaml). 5 x 2 = 10 runs of 1000 s (0.5-1.5 min each on one core here), statistics after 200 s.
# Run:  build/bin/fowtsim sweep cases/heave_plate_study/site_study.yaml -o out/site --threads 2
# What to look at: out/site/summary.csv, one row per design and condition: PtfmSurge/Heave/Pitch
# mean, std, max and mpm3h (the most probable 3 h maximum); TwrBsMyt (tower-base fore-aft moment);
# FAIRTEN1..3 max (FAIRTEN2 is the upwind line); GenPwr, RotSpeed. Design 5 operating is expected to
# come out `failed`: with the operating thrust its downwind column tops reach the waterline (1.49 m
# freeboard) and no static equilibrium exists (README.md).
base: design3_operational.yaml
parameters:
  - name: platform
    set: platform
    values: [design1_platform.yaml, design2_platform.yaml, design3_platform.yaml, design5_platform.yaml, design6_platform.yaml]
  - name: condition
    set: rotor
    values: [../../turbines/dtu10mw/rotor_floating.yaml, ../../turbines/dtu10mw/rotor_parked.yaml]
stages:
  time_domain:
    t_end: 1000
    start: 200
    channels: [PtfmSurge, PtfmHeave, PtfmPitch, TwrBsMyt, FAIRTEN1, FAIRTEN2, FAIRTEN3, RotSpeed, BldPitch1, GenPwr, RotThrust]
