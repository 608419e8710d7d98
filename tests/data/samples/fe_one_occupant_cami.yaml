# Regression deck (tests/samples/fe_cami_run_test.cpp): one occupant, lap belt on nodes 3 and 7 of
# the CAMI seat, the A83-085 pulse. It once showed the staggered FE-seat coupling's defect: the
# seat loads alternated between two states from one accepted step to the next (absorber forces
# -1204 / -291 lbf, the lap-belt load 1000 lbf / 0 every other sample) until the seat solve
# failed at t = 0.2032 s; with a stiff webbing anchored to a compliant seat node the fixed-point
# map seat -> anchor -> belt -> seat has a gain above 1. The coupled seat solve
# (fe::ConfigurationLoad, docs/seat-fe.md) removed it.
title: one occupant on the CAMI seat (FE coupling regression)
units: english
occupants:
  - name: aisle
    model: somta-part572-50th-3d
    place: 1
    position:
      pelvis: [7.07, -19.3, 23.15]
      orientation: [0, -16, 0]
      joints:
        hip_left: [0, 10.7, 0]
        hip_right: [0, 10.7, 0]
        knee_left: -2.7
        knee_right: -2.7
        torso_neck: [0, 16, 0]
        head_neck: -7
        elbow_left: -30
        elbow_right: -30
    seating: {method: settle, duration: 0.5}
seat: !include ../../../samples/seats/cami-a83-085-seat.yaml
surfaces:
  - {name: pan_aisle, kind: cushion, seat_nodes: [7, 3, 1, 5], thickness: 2.40}
  - {name: back_aisle, kind: cushion, seat_nodes: [3, 7, 8, 4], thickness: 2.40}
  - {name: floor, kind: floor, corners: [[-10, -40, 0], [60, -40, 0], [60, 40, 0]]}
contacts:
  - {name: pan_aisle, bodies: [aisle.hip_left, aisle.hip_right, aisle.thigh_left, aisle.thigh_right], surface: pan_aisle, law: {type: exponential, A: 170, b: 0.50, C0: 1.5}, friction: {coefficient: 0.3}}
  - {name: back_aisle, bodies: [aisle.lower_torso, aisle.upper_torso], surface: back_aisle, law: {type: exponential, A: 760, b: 0.0150, C0: 3.10}}
  - {name: floor, bodies: [aisle.foot_left, aisle.foot_right], surface: floor, law: {type: linear, stiffness: 2000, damping: 4}, friction: {coefficient: 0.5}}
belts:
  - name: lap_aisle
    occupant: aisle
    type: lap
    anchors:
      lap_right: {position: [5.5, -29.0, 13.75], attached_to: "node:3"}
      lap_left: {position: [5.5, -11.4, 13.75], attached_to: "node:7"}
    webbing: &cami_webbing
      loading: [[0, 0], [0.0403, 550], [0.1048, 1300], [0.1613, 2250]]
      slack: 0
pulse:
  # Figure 43: initial velocity V_XA = 49 ft/s (the test: 9 g, 50 ft/s); the 16-point sled
  # deceleration table (digest §7.4.1, medium confidence). Illegible entries read as the digest
  # does: 0.00625 s "-3", 0.10833 s "-7.5", 0.1413 s "-7.2", "?17" = 0.197 s, 0.2208 s "-1.8",
  # 0.264 s "0"; the 16th point is illegible and left out (the table holds zero after 0.264 s).
  # The table's delta-v is 49.09 ft/s, so the sled stops.
  initial_velocity: ["49 ft/s", 0, 0]
  acceleration:
    x:
      x: [0, 0.00625, 0.0335, 0.0583, 0.0667, 0.092, 0.10833, 0.1333, 0.1413, 0.153, 0.178, 0.197, 0.201, 0.2208, 0.264]
      y: [0, -3, -9.3, -8.6, -9.9, -6.5, -7.5, -6, -7.2, -7.8, -5.5, -5.3, -6.9, -1.8, 0]
      y_unit: g

solver:
  t_end: 0.3
output:
  frames: false
  report: false
criteria:
  regulation: none
