# Site mooring of the heave-plate study [issue #9] as a `mooring:` section: three catenary chains, one
# from each of platform.semi's generated fairleads (`spread: {fairleads: semi}`: 14 m below the SWL
# on the offset columns' outer surface, on the column headings 60, 180, 300 deg), anchors on the
# seabed at 837.6 m from the platform centre on the same headings. Quasi-static.
# Sources and choices:
#  - chain: the NAUTILUS-10 MoorDyn deck of the DTU 10 MW [NAU] (data/dtu10mw/platform/
#    nautilus10/.../Mooring/DTU_10MW_NAUTILUS_GoM_MoorDyn.dat): D 0.097 m, 188.18 kg/m, EA 8.035e8 N,
#    Cdn 2.4, Can 1.0, Cdt 1.5, Cat 0.5 (drag and added mass are used only by `model: lumped_mass`);
#  - layout: that deck is for 130 m of water, so the OC4 DeepCwind's 200 m layout is used instead
#    (anchor radius 837.6 m, unstretched length 835.35 m; data/oc4semi MAP deck; the
#    NAUTILUS anchors are at 837.5 m with 833.24 m lines, nearly the same), seabed friction 1.0 (MAP CB).
#  - At rest at the site (tide +3.5 m) each line holds about 1.5 MN at the fairlead; the three pull
#    the hull down by about 2.8 MN (in each design's mass.payload). Compare: NAUTILUS-10 406 kN (130 m).
model: quasi_static
seabed_friction: 1.0
line_types:
  - {name: chain, diameter: 0.097, mass_per_length: 188.18, ea: 8.035e8, cd: 2.4, ca: 1.0, cd_axial: 1.5, ca_axial: 0.5}
spread: {fairleads: semi, anchor_radius: 837.6, type: chain, length: 835.35}
