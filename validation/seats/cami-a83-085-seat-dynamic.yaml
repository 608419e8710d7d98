# docs/validation.md §1.2, the seat's mass: samples/seats/cami-a83-085-seat.yaml with
# `coupling: dynamic` instead of SOM-TA's massless quasi-static seat. Everything else is that
# file's (tests/validation checks that it stays so).
#
# The CAMI A83-085 triple-place transport seat, modified by Simula with inversion-tube energy
# absorbers: the SOM-TA validation seat of Figures 42 and 43 (26 nodes, 33 beam elements,
# 8 cross-sections). Decoded listing: /work/shared/digest/somta.md §7.4.1; this file transcribes
# tests/fe/cami_a83_085_seat.h (the FE module's builder of the same seat) value for value.
#
# UNITS: english (in, lbf, psi, lbf*s^2/in^4). Include this file only from a deck with
# `units: english`: its plain numbers take the including deck's default units.
#
# Axes: the sled frame S (x forward, y to the occupant's left, z up), origin on the floor at the
# aft rear-leg fitting line (nodes 13 and 22 at x = 0). The aisle side is -y, the window side +y.
# Occupant places (digest §7.4.1, medium confidence):
#   place 1 (aisle):  pan nodes 3, 7 (rear) / 1, 5 (front);   back 3, 7 / 4, 8;   belt 3, 7
#   place 2 (centre): pan nodes 7, 16 / 5, 14;                 back 7, 16 / 8, 17; belt 7, 16
#   place 3 (window): pan nodes 16, 25 / 14, 23;               back 16, 25 / 17, 26; belt 16, 25
# Floor fittings: 9 (front aisle), 13 (rear aisle), 18 (front window), 22 (rear window).
#
# Every value marked ASSUMED is illegible in the OCR or absent from the listing; docs/seat-fe.md
# and docs/validation.md give the reasoning.
type: fe
name: CAMI A83-085 triple transport seat with inversion-tube EAs (SOM-TA Figure 43)
coupling: dynamic             # the seat's 6.41 kg lumped on its nodes (docs/seat-fe.md, "The dynamic seat")

materials: !include ../../samples/seats/cami-a83-085/materials.yaml
sections: !include ../../samples/seats/cami-a83-085/sections.yaml
nodes: !include ../../samples/seats/cami-a83-085/nodes.yaml
elements: !include ../../samples/seats/cami-a83-085/elements.yaml
absorbers: !include ../../samples/seats/cami-a83-085/absorbers.yaml

supports:
  # Listing codes X Y Z thX thY thZ with 1 = fixed, 0 = free, 2 = prescribed:
  #   9: 1 1 2 0 1 0, Z prescribed -2.68 in;   13, 18, 22: 1 1 1 0 1 0.
  # Roll (thX) and yaw (thZ) are free at the modified track fittings; pitch is released by the
  # leg end releases. Floor warping (CAMI: aisle side pitched down 10 deg) = node 9 moved down
  # 2.68 in = 15.21 tan 10 deg; the window-side 10 deg roll needs no displacement because the
  # fittings release roll (SOM-TA 5.3).
  # ASSUMED: the warp is applied over 0.1 s before t = 0 (the report says only "before the test";
  # the builder ramps it over the first 1 ms instead).
  - {node: 9, fixed: "111010", displacement: [0, 0, -2.68], warp_duration: 0.1}
  - {node: 13, fixed: "111010"}
  - {node: 18, fixed: "111010"}
  - {node: 22, fixed: "111010"}

# Springback after the pulse (docs/structure.md): the permanent set of the centre place's pan
# front (front-tube nodes 5 and 14) and of the two inner seat-back tops (8, 17), reported without
# limits: SOM-TA and the CAMI report give none, so 25.562(c)(8) stays "not assessed".
permanent_set:
  points:
    - {name: "pan front, left of centre", node: 5}
    - {name: "pan front, right of centre", node: 14}
    - {name: "back top, left of centre", node: 8}
    - {name: "back top, right of centre", node: 17}
