# 14 CFR 25.561(b)(3)(ii) emergency-landing ultimate static load, forward 9.0 g, on the CAMI
# A83-085 triple transport seat (the FE model of SOM-TA Figure 43, level floor, inversion-tube
# energy absorbers stroking at 1,400 and 2,800 lbf): a seat-only static analysis to collapse
# (seat.static_collapse, docs/seat-fe.md). The reference loads ARE the ultimate loads, so the
# limit load factor is the seat's margin: at least 1 means the seat carries them.
#
# Loads (ASSUMED, a simplified body block): each place's occupant, 170 lb (14 CFR 25.561(b)
# "occupant of 170 pounds"), at 9.0 g forward = 1,530 lbf, brought in through its two lap-belt
# anchor nodes, half on each (place 1: nodes 3 and 7; place 2: 7 and 16; place 3: 16 and 25), at
# the nodes themselves (the anchors sit 2.1 in above and 2.3 in ahead of them on the deck's belt
# cards; that arm is neglected here). Not applied: the 1.33 fitting factor of 14 CFR 25.785(f)(2)
# for the attachments, and the seat's own 9 g inertia (massless seat, as SOM-TA).
# Driven: node 7 (centre rear pan, where the load is largest) pushed 3 in forward (about an
# inversion tube's useful stroke) in 60 steps. Result (docs/validation.md §4): the EAs start to
# stroke at their set loads below the ultimate load, and the seat reaches the ultimate load while
# stroking; there is no limit point within the 3 in (the stroking EAs harden at 1 % of their
# elastic slope, and the legs' rotation stiffens the frame).
title: 14 CFR 25.561 forward 9 g ultimate load - triple transport seat to collapse
description: >
  Static analysis to collapse of the CAMI A83-085 triple seat (FE model) under the 14 CFR 25.561
  forward 9 g ultimate inertia loads of three 170 lb occupants, brought in at the lap-belt anchor
  nodes; the limit load factor is the margin over the ultimate load.
units: english

seat:
  type: fe
  name: CAMI A83-085 triple transport seat with inversion-tube EAs (SOM-TA Figure 43), level floor
  materials: !include ../seats/cami-a83-085/materials.yaml
  sections: !include ../seats/cami-a83-085/sections.yaml
  nodes: !include ../seats/cami-a83-085/nodes.yaml
  elements: !include ../seats/cami-a83-085/elements.yaml
  absorbers: !include ../seats/cami-a83-085/absorbers.yaml
  supports:
    # The track fittings of the listing (as ../seats/cami-a83-085-seat-level.yaml).
    - {node: 9, fixed: "111010"}
    - {node: 13, fixed: "111010"}
    - {node: 18, fixed: "111010"}
    - {node: 22, fixed: "111010"}
  static_collapse:
    loads:
      - {node: 3, direction: x, force: 765}
      - {node: 7, direction: x, force: 1530}
      - {node: 16, direction: x, force: 1530}
      - {node: 25, direction: x, force: 765}
    node: 7
    direction: x
    to: 3
    steps: 60

pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.06, integrator: rk4, dt: 1.0e-4}
output:
  print_interval: 0.01
  views:
    - {name: left, preset: left}
    - {name: oblique, preset: oblique, projection: perspective}
criteria: {regulation: none}
#=== file: ../seats/cami-a83-085/materials.yaml
# CAMI A83-085 seat (SOM-TA Figure 43): materials. Part of ../cami-a83-085-seat.yaml; english units
# (in, lbf, psi, lbf*s^2/in^4) - include only from a deck with `units: english`.
# Field order of the listing ASSUMED (density, E, sigma_y1, E*1, ?, sigma_y2, nu, ?, E*2),
# digest §7.4.1. Densities check: 0.283/386 = 7.33e-4 and 0.1/386 = 2.59e-4 lbf*s^2/in^4.
# G = E/(2(1 + nu)) with nu = 0.3 (steel) and 0.33 (aluminium), as the builder.
# The yield data are kept as listed; the elements (elements.yaml) carry SOM-TA's flag 1, elastic,
# so they use only E, G and the density.
- name: 4130 steel
  E: 30.0e6
  G: 11.538e6
  yield1: 70000
  tangent1: 10.0e6
  yield2: 90000
  tangent2: 1.25e6
  density: 7.324e-4
- name: 2024-T3 Al
  E: 10.0e6
  G: 3.7594e6
  yield1: 44600
  tangent1: 4.9e5
  yield2: 62000
  tangent2: 0.41e6
  density: 2.588e-4
# Material 3 of the listing, the "fictitious" E/A material of beams 21 and 24. Their axial
# behaviour is replaced by the absorbers below; with both ends' moments and end i's torque
# released these beams carry nothing else, so this material only completes the element cards.
# ASSUMED: density "?.25E-4" read 2.5e-4 (illegible leading digit); nu missing, 0.3 taken.
- name: EA data (fictitious)
  E: 10.0e6
  G: 3.846e6
  yield1: 41600
  tangent1: 1.0e6
  yield2: 90000
  tangent2: 0.1e6
  density: 2.5e-4
#=== file: ../seats/cami-a83-085/sections.yaml
# CAMI A83-085 seat (SOM-TA Figure 43): sections. Part of ../cami-a83-085-seat.yaml; english units
# (in, lbf, psi, lbf*s^2/in^4) - include only from a deck with `units: english`.
# 1, 2: forged seat-pan supports, general sections from the listed A, J, Iy, Iz; extreme fibres
# from their plate points. ASSUMED: section 1 J = 0.0144 (OCR ".01?4"), Iz = Iy (Iz illegible).
- {name: pan support front, shape: general, area: 0.490, Iy: 0.0265, Iz: 0.0265, J: 0.0144, cy: 0.513, cz: 0.455}
- {name: pan support rear, shape: general, area: 0.6085, Iy: 0.0873, Iz: 0.0366, J: 0.0676, cy: 0.445, cz: 0.455}
# 3: 1.75 in OD x 0.065 tube (front and rear tubes, back posts and top tube). Check: A = 2 pi r t
# = 0.344, I = pi r^3 t = 0.122 (listing .3314, .122). Local buckling with K = 0.5 (FE header).
- {name: 1.75 x 0.065 tube, shape: tube, diameter: 1.75, thickness: 0.065, local_buckling: true}
# 4, 5, 8: square tubes from the listed plate points (mid-lines 0.75, 1.49, 1.49 in); their
# areas match the listing (0.105, 0.054, 0.0268). 5 and 8 are the EA tubes (ASSUMED square).
# The builder also applies local buckling to rectangular tubes (circumscribing diameter); the
# deck offers it for round tubes only, so these sections do not buckle here.
- {name: 0.75 sq x 0.035 rear leg, shape: rect_tube, width: 0.785, depth: 0.785, thickness: 0.035}
- {name: window EA tube, shape: rect_tube, width: 1.499, depth: 1.499, thickness: 0.009}
# 6, 7: formed-sheet front legs as closed rectangles of the listed points (mid-lines
# 1.82 x 1.57 and 2.616 x 1.57 in; A matches .1695, .2093). ASSUMED: section 6 y half-width 0.91.
- {name: front leg lower, shape: rect_tube, width: 1.845, depth: 1.595, thickness: 0.025}
- {name: front leg upper, shape: rect_tube, width: 2.641, depth: 1.595, thickness: 0.025}
- {name: aisle EA tube, shape: rect_tube, width: 1.4945, depth: 1.4945, thickness: 0.0045}
#=== file: ../seats/cami-a83-085/nodes.yaml
# CAMI A83-085 seat (SOM-TA Figure 43): nodes. Part of ../cami-a83-085-seat.yaml; english units
# (in, lbf, psi, lbf*s^2/in^4) - include only from a deck with `units: english`.
- {id: 1, position: [15.21, -29.0, 12.75]}
- {id: 2, position: [8.71, -29.0, 12.00]}
- {id: 3, position: [3.2, -29.0, 11.63]}
- {id: 4, position: [-4.65, -29.0, 39.0]}
- {id: 5, position: [15.21, -9.6, 12.75]}
- {id: 6, position: [8.71, -9.6, 12.00]}
- {id: 7, position: [3.2, -9.6, 11.63]}
- {id: 8, position: [-4.65, -9.6, 39.0]}
# ASSUMED: node 9 X = 15.21 (OCR "11,21"), fixed by the warp check 15.21 tan 10 deg = 2.68 in.
- {id: 9, position: [15.21, -14.06, 0.0]}
- {id: 10, position: [15.21, -14.06, 6.63]}
- {id: 11, position: [15.21, -14.06, 12.75]}
- {id: 12, position: [3.2, -14.06, 11.63]}
- {id: 13, position: [0.0, -14.06, 0.0]}
- {id: 14, position: [15.21, 9.6, 12.75]}
- {id: 15, position: [8.71, 9.6, 12.00]}
- {id: 16, position: [3.2, 9.6, 11.63]}
- {id: 17, position: [-4.65, 9.6, 39.0]}
- {id: 18, position: [15.21, 6.72, 0.0]}
- {id: 19, position: [15.21, 6.72, 6.63]}
- {id: 20, position: [15.21, 6.72, 12.75]}
- {id: 21, position: [3.2, 6.72, 11.63]}
- {id: 22, position: [0.0, 6.72, 0.0]}
- {id: 23, position: [15.21, 29.0, 12.75]}
- {id: 24, position: [8.71, 29.0, 12.0]}
- {id: 25, position: [3.2, 29.0, 11.63]}
- {id: 26, position: [-4.65, 29.0, 39.0]}
#=== file: ../seats/cami-a83-085/elements.yaml
# CAMI A83-085 seat (SOM-TA Figure 43): elements. Part of ../cami-a83-085-seat.yaml; english units
# (in, lbf, psi, lbf*s^2/in^4) - include only from a deck with `units: english`.
# Release codes: six per end, 1 = released (Fx Fy Fz Mx My Mz). Elements not listed with
# releases are rigidly connected.
# `elastic: true` is the listing's element flag 1: SOM-TA 5.3 ran every element but the two EAs
# (flag 0) elastic, whatever the material cards say. With the trilinear data active instead, the
# warp alone yields the rear legs and the front tube and the seat collapses at t = 0.28 s
# (docs/validation.md, "Plastic seat").
# Forged pan supports (front half section 1, rear half section 2), aluminium.
- {id: 1, nodes: [1, 2], section: pan support front, material: 2024-T3 Al, elastic: true, reference_node: 5}
- {id: 2, nodes: [2, 3], section: pan support rear, material: 2024-T3 Al, elastic: true, reference_node: 6}   # ASSUMED ref 6 (OCR "6?")
- {id: 3, nodes: [5, 6], section: pan support front, material: 2024-T3 Al, elastic: true, reference_node: 11}
- {id: 4, nodes: [6, 7], section: pan support rear, material: 2024-T3 Al, elastic: true, reference_node: 15}
- {id: 5, nodes: [14, 15], section: pan support front, material: 2024-T3 Al, elastic: true, reference_node: 20}
- {id: 6, nodes: [15, 16], section: pan support rear, material: 2024-T3 Al, elastic: true, reference_node: 24}
- {id: 7, nodes: [23, 24], section: pan support front, material: 2024-T3 Al, elastic: true, reference_node: 20}
- {id: 8, nodes: [24, 25], section: pan support rear, material: 2024-T3 Al, elastic: true, reference_node: 15}
# Rear tube (9-13) and front tube (14-18).
- {id: 9, nodes: [3, 12], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 1}
- {id: 10, nodes: [12, 7], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 5}
- {id: 11, nodes: [7, 21], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 11}
- {id: 12, nodes: [21, 16], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 14}
- {id: 13, nodes: [16, 25], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 20}
- {id: 14, nodes: [1, 11], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 3}
- {id: 15, nodes: [11, 5], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 7}
- {id: 16, nodes: [5, 20], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 12}
- {id: 17, nodes: [20, 14], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 16}
- {id: 18, nodes: [14, 23], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 21}
# Rear legs, pinned (My released) at both ends.
- {id: 19, nodes: [12, 13], section: 0.75 sq x 0.035 rear leg, material: 2024-T3 Al, elastic: true, reference_node: 16, release_i: "000010", release_j: "000010"}
- {id: 20, nodes: [21, 22], section: 0.75 sq x 0.035 rear leg, material: 2024-T3 Al, elastic: true, reference_node: 25, release_i: "000010", release_j: "000010"}
# 21: aisle EA (diagonal, front floor fitting 9 to rear tube 12): ball at the floor, My and Mz
# released at the rear tube. Its axial law is absorber 21 below.
- {id: 21, nodes: [9, 12], section: aisle EA tube, material: EA data (fictitious), reference_node: 18, release_i: "000111", release_j: "000011"}
# Aisle front leg, steel: pinned at the floor (22) and at the front tube (23).
- {id: 22, nodes: [9, 10], section: front leg lower, material: 4130 steel, elastic: true, reference_node: 18, release_i: "000010"}
- {id: 23, nodes: [10, 11], section: front leg upper, material: 4130 steel, elastic: true, reference_node: 19, release_j: "000010"}   # ASSUMED ref 19 (OCR "?")
# 24: window EA (18 to 21), same releases as 21. Its axial law is absorber 24 below.
- {id: 24, nodes: [18, 21], section: window EA tube, material: EA data (fictitious), reference_node: 9, release_i: "000111", release_j: "000011"}
# Window front leg.
- {id: 25, nodes: [18, 19], section: front leg lower, material: 4130 steel, elastic: true, reference_node: 9, release_i: "000010"}
- {id: 26, nodes: [19, 20], section: front leg upper, material: 4130 steel, elastic: true, reference_node: 10, release_j: "000010"}
# Seat-back posts (27-30) and top tube (31-33).
- {id: 27, nodes: [3, 4], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 7}
- {id: 28, nodes: [7, 8], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 12}
- {id: 29, nodes: [16, 17], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 21}
- {id: 30, nodes: [25, 26], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 21}
- {id: 31, nodes: [4, 8], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 3}
- {id: 32, nodes: [8, 17], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 7}
- {id: 33, nodes: [17, 26], section: 1.75 x 0.065 tube, material: 2024-T3 Al, elastic: true, reference_node: 16}
#=== file: ../seats/cami-a83-085/absorbers.yaml
# CAMI A83-085 seat (SOM-TA Figure 43): absorbers. Part of ../cami-a83-085-seat.yaml; english units
# (in, lbf, psi, lbf*s^2/in^4) - include only from a deck with `units: english`.
# The compressive inversion-tube EAs replacing the diagonal braces (SOM-TA 5.1): window side
# strokes at 2,800 lb (two tubes), aisle side at 1,400 lb; both sections then carry
# 1400/0.02682 = 2800/0.05364 = 52.2 ksi. Elastic slope E*A/L of the fictitious material:
# E = 10e6 psi, L = |node 9 - node 12| = 16.72 in; A = 0.02682 in^2 -> 16,041 lb/in,
# A = 0.05364 in^2 -> 32,083 lb/in.
# ASSUMED: while stroking the load rises with 1 % of the elastic slope (the fictitious
# material's E*2/E = 0.1e6/10e6); a flat plateau would make the massless seat a mechanism once
# both EAs stroke. No bottoming stroke is given by the source (none set).
- {element: 21, type: constant, load: 1400, stiffness: 16041, stroke_hardening: 0.01}
- {element: 24, type: constant, load: 2800, stiffness: 32083, stroke_hardening: 0.01}
