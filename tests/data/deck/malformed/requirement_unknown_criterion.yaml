# expect: requirement_unknown_criterion.yaml:53:19: criteria.requirements[0].criterion: expected one of hic, hic15, hic36, head_si, head_peak, chest_a3ms, chest_si, pelvis_accel_z, dri, seat_pan_accel_z, lumbar_load, lumbar_tension, femur_left, femur_right, neck_tension, neck_compression, neck_flexion, neck_extension, nij, nij_nte, nij_ntf, nij_nce, nij_ncf, upper_torso_strap, upper_torso_strap_total, lap_belt, upper_torso_strap_on_shoulder, lap_belt_on_pelvis, seat_leg; found 'lumbar_laod'; did you mean 'lumbar_load'?
title: Deck loader base case
description: A valid deck that the malformed corpus varies one fault at a time.
units: SI
occupants:
  - name: center
    model: ../two_link.yaml
    position:
      pelvis: [0.1, 0, 0.35]
      joints: {neck: 5 deg}
seat:
  type: rigid
  places:
    - {place: 1, pan_height: 0.25, pan_angle: 5 deg, back_x: -0.05, back_angle: 10 deg}
surfaces:
  - name: seat_pan
    kind: cushion
    corners: [[-0.1, -0.25, 0.25], [0.4, -0.25, 0.25], [0.4, 0.25, 0.25]]
    thickness: 0.05
  - name: floor
    kind: floor
    corners: [[-0.5, -0.5, 0], [1.0, -0.5, 0], [1.0, 0.5, 0]]
contacts:
  - bodies: [center.pelvis]
    surface: seat_pan
    law: {type: exponential, A: 200, b: 40, C0: 500}
    friction: {coefficient: 0.4}
belts:
  - name: lap
    occupant: center
    type: lap
    anchors:
      lap_left: {position: [-0.05, 0.25, 0.2]}
      lap_right: {position: [-0.05, -0.25, 0.2]}
    webbing:
      loading: [[0, 0], [0.04, 2450], [0.10, 5780], [0.16, 10000]]
      slack: 5 mm
pulse:
  initial_velocity: [15, 0, 0]
  acceleration:
    x: {x: [0, 0.05, 0.1], y: [0, -14, 0], y_unit: g}
solver:
  t_end: 0.2
  integrator: rk4
  dt: 1e-4
output:
  print_interval: 0.01
  views:
    - {name: side, preset: left}
criteria:
  regulation: far25.562
  requirements:
    - {criterion: lumbar_laod}
