title: SOM-TA 2-D Part 572 50th seated, 20 g vertical pulse, no belt
description: >
  The SOM-TA 2-D occupant (planar x-z root, arc-beam lumbar spine and neck) settled on a rigid seat with
  a floor, then a +Gz sled pulse (20 g peak, 80 ms triangle, 7.8 m/s): the case SOM-TA's 2-D model and
  its e1, e2 offsets were made for (spinal loading, SOM-TA 2.2). tests/solver/occupant_2d_test.cpp.
  Placement: in the reference posture at pelvis z = 0.7 m the hip spheres reach down to z = 0.46902 m,
  the foot spheres to 0.06160 m and the lower torso's back to x = -0.1143 m; the seat back is 15 mm
  behind it, so the occupant sits free of it (the spine's static load is the weight above it).
occupants:
  - name: occ
    model: somta-part572-50th-2d
    position: {pelvis: [0, 0, 0.7]}
    seating: {method: settle, duration: 1.5, residual_speed: 0.0005}
seat:
  type: rigid
  places: [{place: 1, pan_height: 0.468, back_x: -0.1293, width: 0.5, pan_depth: 0.6, back_height: 0.8}]
surfaces:
  - {name: floor, kind: floor, corners: [[-0.5, -0.6, 0.0606], [1.5, -0.6, 0.0606], [1.5, 0.6, 0.0606]]}
contacts:
  - {name: pan, bodies: [occ.lower_torso, occ.hip_left, occ.hip_right, occ.thigh_left, occ.thigh_right, occ.knee_left, occ.knee_right],
     surface: seat_pan_1, law: {type: exponential, A: 200, b: 40, C0: 500}, friction: {coefficient: 0.4}}
  - {name: back, bodies: [occ.lower_torso, occ.upper_torso, occ.shoulder_left, occ.shoulder_right], surface: seat_back_1,
     law: {type: exponential, A: 200, b: 40, C0: 500}}
  - {name: floor, bodies: [occ.foot_left, occ.foot_right, occ.lower_leg_left, occ.lower_leg_right], surface: floor,
     law: {type: exponential, A: 500, b: 100, C0: 500}, friction: {coefficient: 0.5}}
pulse:
  initial_velocity: [0, 0, -7.84]
  acceleration:
    z: {x: [0, 0.04, 0.08], y: [0, 196, 0]}
solver: {t_end: 0.15, integrator: rk4, dt: 1e-4}
output: {channel_interval: 1e-3, print_interval: 0.01, frames: false, animation: false, report: false}
criteria: {regulation: none}
