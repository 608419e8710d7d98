# docs/validation.md §3, convergence in the step: samples/helicopter-troop-seat/deck.yaml with
# dt_max 0.25 ms instead of the sample's 0.1 ms. Everything but the title and dt_max is the sample's
# (tests/validation checks that it stays so).
#
# Vertical crash of a stroking helicopter troop seat (digest /work/shared/digest/helicopter-seat.md,
# Mhaskar 2008: Simula troop seat PM 1047W-1 with a graphite/epoxy crash-tube energy absorber).
#
# The thesis analyses the seat with a mass block for the occupant and gives the seat's dimensions
# only in a figure that is not in the OCR (Fig. 3.2). What is from the source:
# * the crash tube's idealised law (Fig. 2.5, Table 2.2, App. B.2): linear to 8,902.39 N at
#   0.762 mm (k1 = 11,682,933.7 N/m), then a constant 8,902.39 N (2,000 lb) to 0.254 m (10 in);
# * the layout: an H-shaped C/Ep back frame (the "I-frame", [+45/-45]2S, t = 5.08 mm, equivalent
#   in-plane E = 2.391e10 Pa, G = 7e9 Pa, 1600 kg/m^3) running vertically in roller bearings on
#   the cabin structure; the EA between the frame's steel upper connection and a fixed profile;
#   an aluminium cushion frame (E 7.5e10 Pa, 2697.7 kg/m^3); steel 2e11 Pa, 7850 kg/m^3;
# * the occupant: a 50th-percentile, 170 lb aviator; the criterion: lumbar load 6.67 kN.
# Everything else (the frame's dimensions and sections, cushion and belt data) is ASSUMED, and
# the occupant is the SOM-TA Part 572 50th dummy instead of the thesis's mass block (its
# recommendation 3).
#
# Pulse: 14 CFR 27.562(b)(1) Test 1 (30 g, 30 ft/s, seat 30 deg nose-down; the thesis's
# Table 1.2 civil column). MIL-S-58095A Test 1 (46-51 g, 50 ft/s) is not run: a one-mass estimate
# with this EA (74 kg stroking at 8.9 kN, 12.2 g) needs 0.34 m of stroke, more than the tube's
# 0.254 m, whereas 27.562 Test 1 needs about 0.09 m. Judged as the sample is (14 CFR 27.562(c)
# with the MIL-S-85510 requirements).
title: Helicopter troop seat - dt_max 0.25 ms (validation variant)
description: >
  Stroking troop seat after Mhaskar (2008): C/Ep back frame sliding in roller bearings, a
  fixed-load crash tube (8.9 kN, 0.254 m stroke) between the frame and the cabin structure, a
  50th-percentile Part 572 dummy with a four-point harness, 14 CFR 27.562 Test 1 pulse, lumbar
  load judged against 6.67 kN.
units: SI

occupants:
  # Upright on a level pan: the pelvis ellipsoid (a = 4.5 in) touches the back-cushion face at
  # x = -0.02 m; the hip spheres (r = 3.56 in) the unloaded pan-cushion face at z = 0.41 m; thighs
  # horizontal, lower legs vertical, feet (r = 1.6 in) 3 mm above the floor (reference posture).
  - name: trooper
    model: somta-part572-50th-3d
    place: 1
    seat_pan_node: 9
    position:
      pelvis: [0.0943, 0.0, 0.6338]
      joints: {elbow_left: -30, elbow_right: -30}
    seating: {method: settle, duration: 0.5}

seat:
  type: fe
  name: Stroking troop seat (after Simula PM 1047W-1), ASSUMED dimensions
  # The seat's own mass (lumped from the element densities) moves by explicit dynamics. A massless
  # (quasi-static, SOM-TA) seat on a stroking tube with 0.05 % hardening is nearly a mechanism:
  # its stroke depended on the step and on the Newton path (docs/validation.md section 3); with
  # its mass it is converged in the step.
  coupling: dynamic
  materials:
    # Thesis App. A.2 equivalent in-plane E, 1600 kg/m^3, elastic. ASSUMED G = E/2.6: the beam
    # material is isotropic (nu = E/2G - 1 must lie in (-1, 0.5)); the laminate G values of the
    # thesis (7e9, 3.819e10 Pa) give nu = 0.71 or below -0.5.
    - {name: C/Ep laminate, E: 2.391e10, G: 9.196e9, density: 1600}
    - {name: aluminium alloy, E: 7.5e10, G: 2.82e10, density: 2697.7}  # Table 3.1 (nu 0.33), elastic
    - {name: steel, E: 2.0e11, G: 7.69e10, yield1: 2.5e8, tangent1: 2.0e9, density: 7850}  # Table 3.1; yield 250 MPa (thesis criterion); ASSUMED tangent 1 % of E
  sections:
    # ASSUMED sizes (Fig. 3.2 not in the OCR): the I-frame posts as 50 x 30 mm boxes of the
    # laminate's 5.08 mm; the cushion frame 25.4 x 1.6 mm tubes; the upper connection a steel
    # channel of the thesis's original 2.54 mm sheet, 157.5 mm web (Table 4.1) with 25 mm flanges.
    - {name: I-frame post, shape: rect_tube, width: 0.050, depth: 0.030, thickness: 0.00508}
    - {name: cushion frame tube, shape: tube, diameter: 0.0254, thickness: 0.0016}
    - {name: upper connection, shape: general, area: 5.26e-4, Iy: 1.7e-7, Iz: 1.2e-6, J: 1.1e-9, cy: 0.079, cz: 0.020}
    - {name: crash tube, shape: tube, diameter: 0.060, thickness: 0.002}
  nodes:
    # Frame posts at x = -0.05 m, y = +-0.20 m: bearing nodes at z = 0.20 and 1.10 m, pan level
    # at z = 0.36 m. Pan front at x = 0.40 m. Upper connection centre (EA top) node 9; the EA's
    # fixed lower end node 10, 0.30 m below (0.254 m of stroke and the crushed tube's length).
    - {id: 1, position: [-0.05, 0.20, 0.20]}
    - {id: 2, position: [-0.05, 0.20, 0.36]}
    - {id: 3, position: [-0.05, 0.20, 1.10]}
    - {id: 4, position: [-0.05, -0.20, 0.20]}
    - {id: 5, position: [-0.05, -0.20, 0.36]}
    - {id: 6, position: [-0.05, -0.20, 1.10]}
    - {id: 7, position: [0.40, 0.20, 0.36]}
    - {id: 8, position: [0.40, -0.20, 0.36]}
    - {id: 9, position: [-0.05, 0.0, 0.36]}
    - {id: 10, position: [-0.05, 0.0, 0.06]}
  elements:
    - {id: 1, nodes: [1, 2], section: I-frame post, material: C/Ep laminate, reference_node: 7}
    - {id: 2, nodes: [2, 3], section: I-frame post, material: C/Ep laminate, reference_node: 7}
    - {id: 3, nodes: [4, 5], section: I-frame post, material: C/Ep laminate, reference_node: 8}
    - {id: 4, nodes: [5, 6], section: I-frame post, material: C/Ep laminate, reference_node: 8}
    - {id: 5, nodes: [2, 7], section: cushion frame tube, material: aluminium alloy, reference_node: 3}
    - {id: 6, nodes: [5, 8], section: cushion frame tube, material: aluminium alloy, reference_node: 6}
    - {id: 7, nodes: [7, 8], section: cushion frame tube, material: aluminium alloy, reference_node: 2}
    - {id: 8, nodes: [2, 9], section: upper connection, material: steel, reference_node: 7}
    - {id: 9, nodes: [9, 5], section: upper connection, material: steel, reference_node: 8}
    - {id: 10, nodes: [3, 6], section: cushion frame tube, material: aluminium alloy, reference_node: 2}
    # The crash tube, ball-ended (as the CAMI EAs): its axial law is the absorber below.
    - {id: 11, nodes: [10, 9], section: crash tube, material: aluminium alloy, reference_node: 7, release_i: "000111", release_j: "000011"}
  absorbers:
    # Thesis Fig. 2.5 / Table 2.2: elastic k1 = 11,682,933.7 N/m to 8,902.39 N at 0.762 mm, then
    # constant 8,902.39 N over the stroke, which ends at 0.254 m. The thesis's COMBIN39 unloads
    # elastically along the curve (KEYOPT(1) = 0); the absorber here keeps its stroke (crushing is
    # permanent). ASSUMED, in the table (a tabulated absorber takes its law from the table only):
    # the load rises by 0.05 % of k1 per metre of stroke (+1.5 kN over 0.254 m), so the massless
    # seat is not a mechanism while the tube strokes (the thesis's plateau is flat). At 0.254 m the
    # tube bottoms (max_stroke): it strokes no further and compresses elastically at k1.
    - element: 11
      type: tabulated
      curve: [[0.0, 8902.39], [0.254, 10386.3]]
      stiffness: 11682933.7
      max_stroke: 0.254
  supports:
    # Roller bearings (thesis Figs. 3.11-3.12: the frame restrained in X and Z of its model, free
    # vertically): x and y held at the four bearing nodes, free along z; rotations follow from
    # the two bearings per post. The EA's lower end is fixed to the cabin structure.
    - {node: 1, fixed: "110000"}
    - {node: 3, fixed: "110000"}
    - {node: 4, fixed: "110000"}
    - {node: 6, fixed: "110000"}
    - {node: 10, fixed: "111111"}

surfaces:
  # Pan (rigid base at z = 0.36 m) and back (front face of the frame posts), carried by the seat
  # nodes. ASSUMED cushions 50 mm (pan) and 30 mm (back) thick.
  - {name: pan, kind: cushion, seat_nodes: [2, 5, 8, 7], thickness: 0.050}
  - {name: back, kind: cushion, seat_nodes: [5, 2, 3, 6], thickness: 0.030}
  - name: floor
    kind: floor
    corners: [[-0.5, -0.6, 0], [1.2, -0.6, 0], [1.2, 0.6, 0]]

contacts:
  # ASSUMED cushion laws (not in the source): pan stiffer than a transport cushion (a thin troop
  # seat cushion): SOM-TA exponential law with A = 400 N, b = 70 /m (0.85 W at 13 mm, 8.9 kN at 45 mm),
  # C0 = 400 N*s/m; back A = 200 N, b = 50 /m, C0 = 200 N*s/m.
  - name: pan
    bodies: [trooper.hip_left, trooper.hip_right, trooper.thigh_left, trooper.thigh_right]
    surface: pan
    law: {type: exponential, A: 400, b: 70, C0: 400}
    friction: {coefficient: 0.3}
  - name: back
    bodies: [trooper.lower_torso, trooper.upper_torso]
    surface: back
    law: {type: exponential, A: 200, b: 50, C0: 200}
  - name: floor
    bodies: [trooper.foot_left, trooper.foot_right]
    surface: floor
    law: {type: linear, stiffness: 350000, damping: 700}
    friction: {coefficient: 0.5}

belts:
  # ASSUMED four-point harness anchored to the frame (lap at the pan-level post nodes, shoulder
  # straps at the top bearing nodes), with the CAMI webbing (SOM-TA Figure 43: 550, 1300,
  # 2250 lb at 4.03, 10.48, 16.13 % strain); the thesis gives no restraint data.
  - name: harness
    occupant: trooper
    type: harness
    anchors:
      lap_left: {position: [0.0, 0.20, 0.40], attached_to: "node:2"}
      lap_right: {position: [0.0, -0.20, 0.40], attached_to: "node:5"}
      shoulder_left: {position: [-0.05, 0.10, 1.10], attached_to: "node:3"}
      shoulder_right: {position: [-0.05, -0.10, 1.10], attached_to: "node:6"}
    webbing:
      loading: [[0, 0], [0.0403, "550 lbf"], [0.1048, "1300 lbf"], [0.1613, "2250 lbf"]]

pulse:
  standard: {name: far27.562-test1}

solver:
  t_end: 0.15
  integrator: dopri5
  dt: 1.0e-4
  # The sample's 0.1 ms step cap changed: the dynamic seat holds the occupants' loads over each
  # step, an O(h) staggering error, so the three caps show the sample converged in the step.
  dt_max: 2.5e-4

output:
  print_interval: 0.01
  views:
    - {name: left, preset: left}
    - {name: front, preset: front}
    - {name: oblique, preset: oblique, projection: perspective}

criteria:
  regulation: far27.562
  requirements:
    - {rule: mil-s-85510, paragraph: deceleration}  # seat pan and occupant, 14.5 G
    - {rule: mil-s-85510, paragraph: stroke}        # 12 in available (cabin), and no bottoming
    - {rule: mil-s-85510, paragraph: DRI}           # reported
