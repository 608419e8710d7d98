# 14 CFR 25.562(b)(2) Test 2 with the seat row ahead: one lap-belted Part 572 50th passenger in
# the centre place of the triple transport seat of ../far25-562-test2 (the same seat, pulse, floor
# deformation, cushions, belt and ASSUMED values, documented there), and the seat back in front at
# a 32 in row pitch (environment.seat_in_front; docs/seat-in-front.md). Under the lap belt alone
# the torso jackknifes and the head strikes the back ahead: 25.562(c)(5) asks for HIC where head
# contact can occur, computed over the contact (AC 25.562-1B); the report draws the head path over
# the outline of the seat in front.
title: 14 CFR 25.562 Test 2 - head strike on the seat in front at 32 in pitch
description: >
  Longitudinal dynamic test of 14 CFR 25.562(b)(2) (44 ft/s, 16 g, 10 deg yaw, floor pitched
  10 deg and rolled 10 deg) of the CAMI A83-085 triple seat with one lap-belted Part 572 50th in
  the centre place and the seat back in front at 32 in pitch: head strike, HIC over the head
  contact, head path and the 25.562(c) verdicts.
units: english

occupants:
  # Initial position and placement as the centre occupant of ../far25-562-test2 (SOM-TA Figure 43).
  - name: passenger
    model: somta-part572-50th-3d
    place: 2
    position:
      pelvis: [7.07, 0.0, 23.15]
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

seat: !include ../seats/cami-a83-085-seat.yaml

environment:
  # The seat back in front (SOM-TA 4.1.7): the row ahead is this seat moved 32 in forward, so its
  # back pivots about the line of this back's lower nodes (3, 7, 16, 25: x = 3.2 in, z = 11.63 in)
  # moved 32 in ahead; it leans 16 deg aft and is 28.5 in long, as this seat's back (nodes 3 -> 4:
  # 7.85 in aft over 27.37 in up). The centre back only: under the 10 deg yaw the head stays on it.
  # Force laws ASSUMED (a seat back's padded shell is not in the sources): a crushing rear face,
  # 300 lbf at 0.4 in, a 450 lbf plateau to 2 in, stiffening to 2,000 lbf at 3 in, unloading at
  # 2,000 lbf/in; the stowed tray table stiffer (a 600 lbf plateau); the pan frame and armrest ends
  # metal (a stiff 2,000 lbf/in spring). The back does not break over here.
  seat_in_front:
    pitch: 32 in
    pivot: [3.2, 0, 11.63]
    back_angle: 16 deg
    back_height: 28.5 in
    break_over_moment: 9000 in*lbf
    law:
      type: tabulated
      loading: [[0, 0], [0.4, 300], [2.0, 450], [3.0, 2000]]
      hysteresis_slope: 2000
      damping: 0.5
    laws:
      tray_table:
        type: tabulated
        loading: [[0, 0], [0.3, 400], [1.5, 600], [2.5, 2500]]
        hysteresis_slope: 2500
        damping: 0.5
      pan_frame: &metal {type: linear, stiffness: 2000, damping: 4}
      armrest_left: *metal
      armrest_right: *metal

surfaces:
  # The centre place's pan and back (../far25-562-test2), the sled floor and the footrest.
  - {name: pan_center, kind: cushion, seat_nodes: [16, 7, 5, 14], thickness: 2.40}
  - {name: back_center, kind: cushion, seat_nodes: [7, 16, 17, 8], thickness: 2.40}
  - name: floor
    kind: floor
    corners: [[-10, -40, 0], [60, -40, 0], [60, 40, 0]]
  - name: footrest
    kind: footrest
    corners: [[33, 40, 0], [33, -40, 0], [29, -40, 4]]

contacts:
  # The laws of ../far25-562-test2 (SOM-TA eqs. 40-44 cushions, ASSUMED floor and chest-knee).
  - name: pan_center
    bodies: [passenger.hip_left, passenger.hip_right, passenger.thigh_left, passenger.thigh_right]
    surface: pan_center
    law: {type: exponential, A: 170, b: 0.50, C0: 1.5}
    friction: {coefficient: 0.3, slip_speed: 12}
  - name: back_center
    bodies: [passenger.lower_torso, passenger.upper_torso]
    surface: back_center
    law: {type: exponential, A: 760, b: 0.0150, C0: 3.10}
  - name: floor
    bodies: [passenger.foot_left, passenger.foot_right]
    surface: floor
    law: &floor_law {type: linear, stiffness: 2000, damping: 4}
    friction: {coefficient: 0.5, slip_speed: 12}
  - name: footrest
    bodies: [passenger.foot_left, passenger.foot_right]
    surface: footrest
    law: *floor_law
  - name: chest_knee
    bodies: [passenger.upper_torso]
    other: [passenger.knee_left, passenger.knee_right, passenger.thigh_left, passenger.thigh_right]
    law: &chest_knee {type: exponential, A: 20, b: 1.5, C0: 2}
    predict_impact: true
  # Head-legs contact (not in SOM-TA, which has chest-knee only): a lap-belted occupant jackknifes
  # and the head reaches the knees and shins; without it the head passes through the legs and only
  # the neck stops it. ASSUMED: the chest-knee law (the knee flesh is the soft side).
  - name: head_legs
    bodies: [passenger.head]
    other: [passenger.knee_left, passenger.knee_right, passenger.thigh_left, passenger.thigh_right, passenger.lower_leg_left, passenger.lower_leg_right]
    law: *chest_knee
    predict_impact: true

belts:
  # The centre lap belt of ../far25-562-test2 (anchors on seat nodes 7 and 16, CAMI webbing).
  - name: lap
    occupant: passenger
    type: lap
    anchors:
      lap_right: {position: [5.5, -7.9, 13.75], attached_to: "node:7"}
      lap_left: {position: [5.5, 7.9, 13.75], attached_to: "node:16"}
    webbing:
      loading: [[0, 0], [0.0403, 550], [0.1048, 1300], [0.1613, 2250]]
      slack: 0

pulse:
  # The generated triangle meeting the minima (docs/pulses.md): 16 g, 44 ft/s, seat yawed 10 deg
  # to the left (yaw_right: true for the other side).
  standard: {name: far25.562-test2}

solver:
  t_end: 0.3
  # Bogacki-Shampine 3(2): the seat caps the step at dt_max anyway, where a third-order pair with
  # looser tolerances takes half of dopri5's evaluations; against dopri5 at half the step its peaks
  # are as close as dopri5's at this one (docs/solver.md, "Integrators").
  integrator: bs3
  rtol: 1.0e-4
  atol: 1.0e-6
  dt: 1.0e-4
  # The FE seat is solved at the accepted steps and stands still in between: a lag of one step
  # that the error estimate does not see. 0.1 ms (SOM-TA's smallest step) converges it
  # (docs/solver.md, "Seat coupling and the step"); 0.5 ms moves the strokes by 9 %.
  dt_max: 1.0e-4

output:
  print_interval: 0.01
  views:
    - {name: left, preset: left}

criteria:
  regulation: far25.562
