# tests/study/certification_matrix_test.cpp: the 25.562 certification matrix of the triple seat of
# samples/far25-562-test2 (docs/studies.md, "Certification matrix"): the five tests the rule
# requires for each of two occupant files and three seat places of the measured occupant.
# The floor warp sets the seat's whole support list: no displacement (level), the window-side
# (left, y > 0) front fitting or the aisle-side (right) front fitting 2.68 in down, which is
# 10 deg of pitch over the 15.21 in between the fittings (samples/seats/cami-a83-085-seat.yaml).
title: 14 CFR 25.562 certification matrix of the CAMI A83-085 triple seat
base: ../../../samples/far25-562-test2/deck.yaml
design:
  type: certification_matrix
  rule: "25.562"
  floor_warp:
    key: seat.supports
    level: >-
      [{node: 9, fixed: "111010"}, {node: 13, fixed: "111010"}, {node: 18, fixed: "111010"},
       {node: 22, fixed: "111010"}]
    left: >-
      [{node: 9, fixed: "111010"}, {node: 13, fixed: "111010"},
       {node: 18, fixed: "111010", displacement: [0, 0, -2.68], warp_duration: 0.1}, {node: 22, fixed: "111010"}]
    right: >-
      [{node: 9, fixed: "111010", displacement: [0, 0, -2.68], warp_duration: 0.1}, {node: 13, fixed: "111010"},
       {node: 18, fixed: "111010"}, {node: 22, fixed: "111010"}]
factors:
  - {name: occupant, key: occupants.1.model, levels: [somta-part572-50th-3d, hybrid3-50th]}
  - {name: place, key: occupants.1.place, levels: [1, 2, 3]}
responses:
  - {name: lumbar, criterion: lumbar_load, occupant: center, unit: N}
  - {name: verdict, summary: /verdict}
