# expect: requirement_limit_on_unmodelled.yaml:53:32: criteria.requirements[0].limit: expected no limit: S6.1 is a paragraph seatsim does not model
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
  regulation: fmvss208
  requirements:
    - {paragraph: S6.1, limit: 10, source: none}
