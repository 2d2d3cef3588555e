fowtsim_sweep: 1
title: NREL 5 MW on the OC4 DeepCwind semi, IEC class IB - DLC 1.2 (6 wind bins x 3 seeds, fatigue) and DLC 6.1 (parked, 50-year)
# docs/load_cases.md. Each design is rated_jonswap.yaml with its wind (turbulence generated in
# memory by fowtsim, IEC Kaimal + exponential coherence, 31 x 31 grid), its sea (the JONSWAP's Hs and
# Tp from the conditional table below) and its seeds; DLC 6.1 parks the rotor (feathered, idling).
# 700 s runs, statistics and DELs over the last 600 s (t > 100 s). See README.md beside this file.
base: ../rated_jonswap.yaml
load_cases:
  turbine_class: I              # V_ref 50 m/s: V_ave 10 m/s (Rayleigh bins), V_e50 70 m/s (EWM)
  turbulence_class: B
  hub_height_m: 90
  cut_in_mps: 3                 # NREL 5 MW (Jonkman et al. 2009, NREL/TP-500-38060, table 1-1)
  cut_out_mps: 25
  design_life_years: 20
  wind: {shear_exponent: 0.14}  # IEC 61400-3 offshore
  # Conditional Hs and Tp against the hub-height wind: the example metocean table of WEIS's DLC
  # driver (WISDEM/WEIS docs/dlc_generator.rst, Apache-2.0: wind 1..29 m/s every 2 m/s, values
  # at the speeds below interpolated linearly between its entries), and its 50-year sea.
  metocean:
    wind_mps: [3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25]
    hs_m:     [0.84, 0.87, 0.99, 1.15, 1.34, 1.58, 1.82, 2.08, 2.34, 2.66, 2.98, 3.28]
    tp_s:     [8.3, 8.3, 7.7, 7.1, 6.3, 6.1, 6.2, 6.2, 6.7, 7.1, 7.1, 7.7]
    hs_50yr_m: 9.7
    tp_50yr_s: 13.6
  dlcs:
    - {dlc: "1.2", wind_mps: [4, 8, 12, 16, 20, 24], seeds: 3}   # probability: Rayleigh, edges 3, 6, 10, 14, 18, 22, 25
    - {dlc: "6.1", seeds: 3}                                     # turbulent EWM50 (sigma 0.11 V_hub, shear 0.11), Hs 9.7 m, Tp 13.6 s
fatigue:
  m: [3, 4, 10]                 # welded steel 3-4 (tower, mooring 3), composite blades 10
  channels: [TwrBsMyt, RootMyc1, FAIRTEN2]
  # DNV-OS-E301 studless chain: n = 6.0e10 s^-3, s [MPa] on the two bars of a 76.6 mm link
  # (2 pi d^2 / 4 = 9.217e-3 m^2: 1 MPa = 9217 N); README.md beside this file.
  sn: [{channel: FAIRTEN2, m: 3, s_ref: 9217, n_ref: 6.0e10}]
extremes: {channels: [TwrBsMyt, RootMyc1, FAIRTEN2, PtfmPitch], gumbel: true, quantile: 0.5}
stages:
  time_domain:
    t_end: 700
    start: 100
    channels: [Wind1VelX, PtfmSurge, PtfmPitch, GenPwr, BldPitch1, TwrBsMyt, RootMyc1, FAIRTEN1, FAIRTEN2]
threads: 2
