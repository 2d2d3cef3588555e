# OC4 DeepCwind mooring: three catenary chains 120 deg apart, quasi-static.
# Source: data/oc4semi/NRELOffshrBsline5MW_OC4DeepCwindSemi_MAP.dat and _MoorDyn.dat
# (positions, 835.35 m unstretched, D 0.0766 m, 113.35 kg/m in air, EA 7.536e8 N); seabed friction
# 1.0 (MAP deck, CB). Zero-offset stiffness from this model: K11 = 7.07e4 N/m, K33 = 1.91e4 N/m,
# K55 = 8.74e7 N m/rad (DEFINITION.md: 7.08e4, 1.91e4, 8.73e7).
model: quasi_static
seabed_friction: 1.0
line_types:
  - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}
lines:
  - {name: line1, type: chain, anchor: [418.8, 725.383, -200], fairlead: [20.434, 35.393, -14], length: 835.35}
  - {name: line2, type: chain, anchor: [-837.6, 0, -200], fairlead: [-40.868, 0, -14], length: 835.35}
  - {name: line3, type: chain, anchor: [418.8, -725.383, -200], fairlead: [20.434, -35.393, -14], length: 835.35}
