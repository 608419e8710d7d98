# SOM-TA 2.2 two-dimensional Part 572 50th dummy: 11 segments, deformable lumbar spine and neck beams (x-z plane).
occupant:
  name: somta-part572-50th-2d
  description: >
    SOM-TA 2-D occupant (section 2.2, Appendix B): 11 rigid segments in the x-z plane, every joint a hinge about y,
    no neck segment; the lumbar spine and the neck are circular-arc beam elements, axially deformable. The solver runs it
    with a planar root (docs/solver.md); the beam stiffness coefficients are not in the OCR and are assumed inputs. Contact surfaces as the
    3-D file (the 2-D neck, a massless beam, has none).
  source: "somta.md §1.2 (2-D model), §2 (Table 6), §4 (Tables 1, 3, 4), §8.2 (Appendix B)"
  units: english
  kind: dummy
  planar: xz
  frames: com
  total_weight: { value: "164 lbf", assumed: true, note: "as somta-part572-50th-3d" }
  lateral_spacing:
    LS: { value: 7.4, assumed: true, note: "as the 3-D file" }
    LH: { value: 3.15, assumed: true, note: "as the 3-D file" }
  rho_derivation: >
    rho1 + rho2 = seated height - R1 - S - N - L3/2 = 36.0 - 4.5 - 10.85 - 4.88 - 4.175 = 11.595 in
    (SOM-TA eq. 59 with Table 1 and Table 4), split in the ratio L1 : L2 (assumed): rho1 = 5.534, rho2 = 6.061 in.
  load_cells:
    - { name: femur_left, joint: knee_left, mount: parent }
    - { name: femur_right, joint: knee_right, mount: parent }
  segments:
    - name: lower_torso
      number: 1
      parent: ~
      weight: { value: 49.77, assumed: true }
      inertia: [1.1538, 0.76, 1.0376]
      assumed: true
      note: "q1 = X1, q2 = Z1, q3 = theta1; CG e1 = 0.2 in forward of the spine end, rho1 = 5.534 in above the hip axis; weight and inertia as the 3-D file"
      ellipsoids:
        - { name: lower_torso, shape: ellipsoid, semi_axes: [4.5, 6.71, 5.25], center: [0, 0, 0], assumed: true, note: "as somta-part572-50th-3d (a = Table 4 radius, b = LH + hip radius, c = L1/2)" }
        - { name: hip_right, shape: sphere, radius: 3.56, center: [0, -3.15, -5.534], note: "Table 4 hip radius, at the hip joint" }
        - { name: hip_left, shape: sphere, radius: 3.56, center: [0, 3.15, -5.534], note: "Table 4 hip radius, at the hip joint" }
    - name: upper_torso
      number: 2
      parent: lower_torso
      weight: { value: 35.06, assumed: true }
      inertia: [2.37, 0.926, 1.7]
      assumed: true
      note: "q5 = theta2; CG e2 = 0.7 in forward of the spine end; shoulders and neck base rho2 = 6.061 in above the spine top"
      joint:
        name: lumbar_spine
        number: 1
        type: arc_beam
        in_parent: [-0.2, 0, 0]
        in_child: [-0.7, 0, 0]
        beam: { arc_length: { value: 10.85, note: "S, Table 1 (calculated); generalized coordinate q4" }, offset_parent: { value: 0.2, note: "e1 (SOM-TA 2.2, from +Gz simulations)" }, offset_child: { value: 0.7, note: "e2" }, axial: { model: exponential, A: { value: "1000 lbf", assumed: true }, b: { value: "5 1/in", assumed: true }, C0: { value: "5 lbf*s/in", assumed: true }, note: "F = A(exp(b d) - 1): 5000 lbf/in initial; SOM-TA 2.5.6 coefficients not in OCR" }, bending: { model: exponential, A: { value: "26000 lbf*in", assumed: true }, b: { value: "1 1/rad", assumed: true }, C0: { value: "20 lbf*in*s/rad", assumed: true }, note: "M = A(exp(b theta) - 1): initial 26000 lbf*in/rad, the Hybrid III lumbar flexion slope 2978 N*m/rad (madymo-hybrid3.md §4.3)" } }
        limit_angle: 40 deg
      ellipsoids:
        - { name: upper_torso, shape: ellipsoid, semi_axes: [4.5, 7.4, 5.75], center: [0, 0, 0], assumed: true, note: "as somta-part572-50th-3d (b = LS, c = L2/2)" }
        - { name: shoulder_right, shape: sphere, radius: 2.0, center: [-0.7, -7.4, 6.061], note: "Table 4 shoulder radius, at the shoulder joint" }
        - { name: shoulder_left, shape: sphere, radius: 2.0, center: [-0.7, 7.4, 6.061], note: "Table 4 shoulder radius, at the shoulder joint" }
    - name: head
      number: 3
      parent: upper_torso
      weight: { value: 13.11, assumed: true }
      inertia: [0.16, 0.266, 0.233]
      assumed: true
      note: "q7 = theta3; the neck weight of the 3-D file is lumped into the head (the 2-D neck is a massless beam; assumed)"
      joint:
        name: neck
        number: 2
        type: arc_beam
        in_parent: [-0.7, 0, 6.061]
        in_child: [-1.17, 0, 0]
        beam: { arc_length: { value: 4.88, note: "initial rho3 = N, Table 1; generalized coordinate q6" }, offset_parent: { value: 0.7 }, offset_child: { value: 1.17, note: "e3 (Part 572 drawings)" }, axial: { model: exponential, A: { value: "200 lbf", assumed: true }, b: { value: "5 1/in", assumed: true }, C0: { value: "1 lbf*s/in", assumed: true }, note: "1000 lbf/in initial, assumed" }, bending: { model: exponential, A: { value: "227 lbf*in", assumed: true }, b: { value: "3 1/rad", assumed: true }, C0: { value: "2 lbf*in*s/rad", assumed: true }, note: "initial 681 lbf*in/rad, the Hybrid III neck flexion secant 30 N*m at 0.39 rad, stiffening" } }
        limit_angle: 60 deg
      ellipsoids:
        - { name: head, shape: ellipsoid, semi_axes: [3.44, 2.752, 4.175], center: [0, 0, 0], assumed: true, note: "as somta-part572-50th-3d (a = Table 4 head radius; b = 0.8 a, c = L3/2)" }
    - name: upper_arm_right
      number: 4
      parent: upper_torso
      weight: { value: 4.54, assumed: true }
      inertia: [0.131, 0.135, 0.022]
      assumed: true
      note: "q8 = theta4 (left copies right); L4 = 11.3, rho4 = 5.9293 in"
      joint:
        name: shoulder_right
        type: hinge
        axis: [0, 1, 0]
        in_parent: [-0.7, -7.4, 6.061]
        in_child: [0, 0, 5.9293]
        limit_angle: 180 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "170 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: upper_arm_right, shape: cylinder, radius: 1.95, half_length: 5.65, center: [0, 0, 0.2793], assumed: true, note: "as somta-part572-50th-3d" }
        - { name: elbow_right, shape: sphere, radius: 1.85, center: [0, 0, -5.3707], assumed: true, note: "as somta-part572-50th-3d" }
    - name: forearm_right
      number: 5
      parent: upper_arm_right
      weight: { value: 5.05, assumed: true }
      inertia: [0.105, 0.185, 0.195]
      assumed: true
      note: "q9 = theta5 (absolute angle about +Y, Appendix B); L5 = 13.3, rho5 = 5.748 in"
      joint:
        name: elbow_right
        type: hinge
        axis: [0, 1, 0]
        in_parent: [0, 0, -5.3707]
        in_child: [-5.748, 0, 0]
        limit_angle: 142 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "132 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: forearm_right, shape: cylinder, radius: 1.85, half_length: 6.65, center: [0.902, 0, 0], orientation: { rotations: [[y, 90 deg]] }, assumed: true, note: "as somta-part572-50th-3d" }
        - { name: hand_right, shape: sphere, radius: 1.85, center: [7.552, 0, 0], assumed: true, note: "as somta-part572-50th-3d" }
    - name: upper_arm_left
      number: 6
      parent: upper_torso
      weight: { value: 4.54, assumed: true }
      inertia: [0.131, 0.135, 0.022]
      assumed: true
      note: "q8 = theta4 (left copies right); L4 = 11.3, rho4 = 5.9293 in"
      joint:
        name: shoulder_left
        type: hinge
        axis: [0, 1, 0]
        in_parent: [-0.7, 7.4, 6.061]
        in_child: [0, 0, 5.9293]
        limit_angle: 180 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "170 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: upper_arm_left, shape: cylinder, radius: 1.95, half_length: 5.65, center: [0, 0, 0.2793], assumed: true, note: "as somta-part572-50th-3d" }
        - { name: elbow_left, shape: sphere, radius: 1.85, center: [0, 0, -5.3707], assumed: true, note: "as somta-part572-50th-3d" }
    - name: forearm_left
      number: 7
      parent: upper_arm_left
      weight: { value: 5.05, assumed: true }
      inertia: [0.105, 0.185, 0.195]
      assumed: true
      note: "q9 = theta5 (absolute angle about +Y, Appendix B); L5 = 13.3, rho5 = 5.748 in"
      joint:
        name: elbow_left
        type: hinge
        axis: [0, 1, 0]
        in_parent: [0, 0, -5.3707]
        in_child: [-5.748, 0, 0]
        limit_angle: 142 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "132 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: forearm_left, shape: cylinder, radius: 1.85, half_length: 6.65, center: [0.902, 0, 0], orientation: { rotations: [[y, 90 deg]] }, assumed: true, note: "as somta-part572-50th-3d" }
        - { name: hand_left, shape: sphere, radius: 1.85, center: [7.552, 0, 0], assumed: true, note: "as somta-part572-50th-3d" }
    - name: thigh_right
      number: 8
      parent: lower_torso
      weight: { value: 13.56, assumed: true }
      inertia: [0.2336, 1.22, 1.22]
      assumed: true
      note: "q10 = theta8; L8 = 16.5, rho8 = 9.9393 in"
      joint:
        name: hip_right
        type: hinge
        axis: [0, 1, 0]
        in_parent: [0, -3.15, -5.534]
        in_child: [-9.9393, 0, 0]
        limit_angle: 30 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "20 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: thigh_right, shape: cylinder, radius: 3.1, half_length: 8.25, center: [-1.6893, 0, 0], orientation: { rotations: [[y, 90 deg]] }, assumed: true, note: "as somta-part572-50th-3d" }
        - { name: knee_right, shape: sphere, radius: 2.3, center: [6.5607, 0, 0], assumed: true, note: "as somta-part572-50th-3d" }
    - name: lower_leg_right
      number: 9
      parent: thigh_right
      weight: { value: 9.88, assumed: true }
      inertia: [1.28, 0.994, 0.505]
      assumed: true
      note: "q11 = theta9; L9 = 18.0, rho9 = 9.7178 in"
      joint:
        name: knee_right
        type: hinge
        axis: [0, 1, 0]
        in_parent: [6.5607, 0, 0]
        in_child: [0, 0, 9.7178]
        limit_angle: 125 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "115 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: lower_leg_right, shape: cylinder, radius: 2.3, half_length: 9, center: [0, 0, 0.7178], assumed: true, note: "as somta-part572-50th-3d" }
        - { name: foot_right, shape: sphere, radius: 1.6, center: [0, 0, -8.2822], note: "Table 4 foot radius, at the distal link end (Appendix A)" }
    - name: thigh_left
      number: 10
      parent: lower_torso
      weight: { value: 13.56, assumed: true }
      inertia: [0.2336, 1.22, 1.22]
      assumed: true
      note: "q10 = theta8; L8 = 16.5, rho8 = 9.9393 in"
      joint:
        name: hip_left
        type: hinge
        axis: [0, 1, 0]
        in_parent: [0, 3.15, -5.534]
        in_child: [-9.9393, 0, 0]
        limit_angle: 30 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "20 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: thigh_left, shape: cylinder, radius: 3.1, half_length: 8.25, center: [-1.6893, 0, 0], orientation: { rotations: [[y, 90 deg]] }, assumed: true, note: "as somta-part572-50th-3d" }
        - { name: knee_left, shape: sphere, radius: 2.3, center: [6.5607, 0, 0], assumed: true, note: "as somta-part572-50th-3d" }
    - name: lower_leg_left
      number: 11
      parent: thigh_left
      weight: { value: 9.88, assumed: true }
      inertia: [1.28, 0.994, 0.505]
      assumed: true
      note: "q11 = theta9; L9 = 18.0, rho9 = 9.7178 in"
      joint:
        name: knee_left
        type: hinge
        axis: [0, 1, 0]
        in_parent: [6.5607, 0, 0]
        in_child: [0, 0, 9.7178]
        limit_angle: 125 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "115 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true } }
      ellipsoids:
        - { name: lower_leg_left, shape: cylinder, radius: 2.3, half_length: 9, center: [0, 0, 0.7178], assumed: true, note: "as somta-part572-50th-3d" }
        - { name: foot_left, shape: sphere, radius: 1.6, center: [0, 0, -8.2822], note: "Table 4 foot radius, at the distal link end (Appendix A)" }
  accelerometers:
    - { name: head, segment: head, point: [0, 0, 0], note: "head CG (HIC)" }
    - { name: chest, segment: upper_torso, point: [0, 0, 0], assumed: true }
    - { name: pelvis, segment: lower_torso, point: [0, 0, 0], assumed: true }
  reference_posture:
    description: "SOM-TA figure 2 seated reference; all absolute angles theta_n = 0 (Appendix B), spine and neck straight"
    mode: joint
