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
