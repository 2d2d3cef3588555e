# Twin-hull semi: the four three-segment lines of four_lines.yaml (same anchors, fairleads, segments
# and line types; see there for the sources of every number) as lumped-mass dynamic lines
# (mooring/lumped_mass_line.hpp; MoorDyn's formulation). The quasi-static file and this one differ
# only in `model`, the lumped-mass options, the per-segment element counts and the line types'
# hydrodynamic coefficients (unused by the quasi-static model).
#
# Hydrodynamic coefficients (NOT given by the source; assumed, on the volume-equivalent diameter):
#   chain: Cd 2.0, Ca 0.8, axial 0.4 / 0.25 (the OC4 MoorDyn deck's chain,
#     data/oc4semi/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat);
#   polyester and fibre link: Cd 1.6, Ca 1.0, axial 0.05 / 0 (the rope of MoorDyn's documented
#     sample line type, docs/inputs.rst of FloatingArrayDesign/MoorDyn).
# Elements: chain 2, polyester 4, fibre link 2 per line (n_elements). The polyester's EA (4.40e11 N,
# from the source's 17.6e5 kN/m) makes it the stiffest element by far and sets the sub-step:
# 0.9 x 2 / sqrt(4 k / m) = 2.8e-4 s with these counts (k = EA / 62.5 m, m = 10.948 x 62.5 kg; halving
# the polyester's element length halves it). BA/-zeta = -1.
model: lumped_mass
seabed_friction: 1.0
internal_damping: -1.0
relaxation_time: 60
line_types:
  - {name: chain, diameter: 0.18370, mass_per_length: 208.18, ea: 9.51e10, cd: 2.0, ca: 0.8, cd_axial: 0.4, ca_axial: 0.25}
  - {name: polyester, diameter: 0.10050, mass_per_length: 10.948, ea: 4.40e11, cd: 1.6, ca: 1.0, cd_axial: 0.05}
  - {name: fibre_link, diameter: 0.09701, mass_per_length: 8.4262, ea: 7.64e7, cd: 1.6, ca: 1.0, cd_axial: 0.05}
lines:
  - name: L1
    anchor: [224.702, 223.702, -150]
    fairlead: [33.5, 32.5, -8.3]
    segments:
      - {type: chain, length: 30, n_elements: 2}
      - {type: polyester, length: 250, n_elements: 4}
      - {type: fibre_link, length: 25, n_elements: 2}
  - name: L2
    anchor: [-224.702, 223.702, -150]
    fairlead: [-33.5, 32.5, -8.3]
    segments:
      - {type: chain, length: 30, n_elements: 2}
      - {type: polyester, length: 250, n_elements: 4}
      - {type: fibre_link, length: 25, n_elements: 2}
  - name: L3
    anchor: [-224.702, -223.702, -150]
    fairlead: [-33.5, -32.5, -8.3]
    segments:
      - {type: chain, length: 30, n_elements: 2}
      - {type: polyester, length: 250, n_elements: 4}
      - {type: fibre_link, length: 25, n_elements: 2}
  - name: L4
    anchor: [224.702, -223.702, -150]
    fairlead: [33.5, -32.5, -8.3]
    segments:
      - {type: chain, length: 30, n_elements: 2}
      - {type: polyester, length: 250, n_elements: 4}
      - {type: fibre_link, length: 25, n_elements: 2}
