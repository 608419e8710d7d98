# expect: pulse_not_monotonic.yaml:41:22: pulse.acceleration.x: table x values must increase: point 2 does not come after point 1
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
    x: {x: [0, 0.05, 0.04], y: [0, -14, 0], y_unit: g}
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
#=== file: ../two_link.yaml
# A small test occupant (not a standard one): a pelvis with a torso on a ball joint and a head
# on a hinge. Used by the deck tests.
occupant:
  name: two-link-test
  description: Test occupant for the deck loader
  units: SI
  kind: dummy
  segments:
    - name: pelvis
      parent: ~
      mass: 20
      com: [0, 0, 0]
      inertia: [0.2, 0.15, 0.2]
      ellipsoids:
        - {name: pelvis, semi_axes: [0.12, 0.16, 0.1], region: pelvis}
    - name: torso
      parent: pelvis
      mass: 30
      com: [0, 0, 0.2]
      inertia: [0.8, 0.7, 0.4]
      joint:
        name: lumbar
        type: ball
        in_parent: [0, 0, 0.1]
        in_child: [0, 0, 0]
        resistance: {model: linear, stiffness: 200, damping: 5}
      ellipsoids:
        - {name: chest, center: [0, 0, 0.2], semi_axes: [0.12, 0.17, 0.2], region: torso}
    - name: head
      parent: torso
      weight: "10 lbf"
      com: [0, 0, 0.1]
      inertia: [0.02, 0.025, 0.015]
      joint:
        name: neck
        type: hinge
        axis: [0, 1, 0]
        in_parent: [0, 0, 0.45]
        in_child: [0, 0, 0]
      ellipsoids:
        - {name: head, center: [0, 0, 0.1], semi_axes: [0.1, 0.08, 0.11], region: head}
  accelerometers:
    - {name: head, segment: head, point: [0, 0, 0.1]}
    - {name: chest, segment: torso, point: [0, 0, 0.2]}
