# docs/validation.md §1.2.1, the elastic-plastic CAMI seat: samples/seats/cami-a83-085/elements.yaml
# without `elastic: true`, so every beam (all but the two EAs) follows the listing's trilinear
# material cards. Everything else is that file's (tests/validation checks that it stays so).
# English units; include only from a deck with `units: english`.
- {id: 1, nodes: [1, 2], section: pan support front, material: 2024-T3 Al, reference_node: 5}
- {id: 2, nodes: [2, 3], section: pan support rear, material: 2024-T3 Al, reference_node: 6}   # ASSUMED ref 6 (OCR "6?")
- {id: 3, nodes: [5, 6], section: pan support front, material: 2024-T3 Al, reference_node: 11}
- {id: 4, nodes: [6, 7], section: pan support rear, material: 2024-T3 Al, reference_node: 15}
- {id: 5, nodes: [14, 15], section: pan support front, material: 2024-T3 Al, reference_node: 20}
- {id: 6, nodes: [15, 16], section: pan support rear, material: 2024-T3 Al, reference_node: 24}
- {id: 7, nodes: [23, 24], section: pan support front, material: 2024-T3 Al, reference_node: 20}
- {id: 8, nodes: [24, 25], section: pan support rear, material: 2024-T3 Al, reference_node: 15}
# Rear tube (9-13) and front tube (14-18).
- {id: 9, nodes: [3, 12], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 1}
- {id: 10, nodes: [12, 7], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 5}
- {id: 11, nodes: [7, 21], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 11}
- {id: 12, nodes: [21, 16], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 14}
- {id: 13, nodes: [16, 25], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 20}
- {id: 14, nodes: [1, 11], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 3}
- {id: 15, nodes: [11, 5], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 7}
- {id: 16, nodes: [5, 20], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 12}
- {id: 17, nodes: [20, 14], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 16}
- {id: 18, nodes: [14, 23], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 21}
# Rear legs, pinned (My released) at both ends.
- {id: 19, nodes: [12, 13], section: 0.75 sq x 0.035 rear leg, material: 2024-T3 Al, reference_node: 16, release_i: "000010", release_j: "000010"}
- {id: 20, nodes: [21, 22], section: 0.75 sq x 0.035 rear leg, material: 2024-T3 Al, reference_node: 25, release_i: "000010", release_j: "000010"}
# 21: aisle EA (diagonal, front floor fitting 9 to rear tube 12): ball at the floor, My and Mz
# released at the rear tube. Its axial law is absorber 21 below.
- {id: 21, nodes: [9, 12], section: aisle EA tube, material: EA data (fictitious), reference_node: 18, release_i: "000111", release_j: "000011"}
# Aisle front leg, steel: pinned at the floor (22) and at the front tube (23).
- {id: 22, nodes: [9, 10], section: front leg lower, material: 4130 steel, reference_node: 18, release_i: "000010"}
- {id: 23, nodes: [10, 11], section: front leg upper, material: 4130 steel, reference_node: 19, release_j: "000010"}   # ASSUMED ref 19 (OCR "?")
# 24: window EA (18 to 21), same releases as 21. Its axial law is absorber 24 below.
- {id: 24, nodes: [18, 21], section: window EA tube, material: EA data (fictitious), reference_node: 9, release_i: "000111", release_j: "000011"}
# Window front leg.
- {id: 25, nodes: [18, 19], section: front leg lower, material: 4130 steel, reference_node: 9, release_i: "000010"}
- {id: 26, nodes: [19, 20], section: front leg upper, material: 4130 steel, reference_node: 10, release_j: "000010"}
# Seat-back posts (27-30) and top tube (31-33).
- {id: 27, nodes: [3, 4], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 7}
- {id: 28, nodes: [7, 8], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 12}
- {id: 29, nodes: [16, 17], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 21}
- {id: 30, nodes: [25, 26], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 21}
- {id: 31, nodes: [4, 8], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 3}
- {id: 32, nodes: [8, 17], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 7}
- {id: 33, nodes: [17, 26], section: 1.75 x 0.065 tube, material: 2024-T3 Al, reference_node: 16}
