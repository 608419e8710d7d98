# SOM-TA standard occupant: 50th-percentile Part 572 (Subpart B) dummy (ref. 9), 3-D 12-segment model.
occupant:
  name: somta-part572-50th-3d
  description: >
    SOM-TA (DOT/FAA/CT-86/25-I, 1986) 3-D occupant: 12 rigid segments, 29 DOF; frames at the segment mass
    centres, all axes parallel in the seated reference posture of SOM-TA figure 2 (x forward, y left, z up).
    Lengths, inertias and contact radii from SOM-TA Tables 1, 3, 4, 6. SOM-TA Table 2 (weights, CG locations)
    and LS, LH are missing from the OCR: those values are assumed (see each segment's note).
  source: "somta.md §1.1, §2 (Table 6), §4 (Tables 1, 3, 4), §8.1 (Appendix A); seed 000_1b997b16c6ca287f.txt"
  units: english
  kind: dummy
  frames: com
  total_weight: { value: "164 lbf", assumed: true, note: "Part 572 Subpart B 50th dummy total weight, about 164 lb (somta.md §4.3, external fact)" }
  lateral_spacing:
    LS: { value: 7.4, assumed: true, note: "shoulder joint half-spacing; not in the OCR. Hybrid III value (0.188 m, madymo-hybrid3.md §3)" }
    LH: { value: 3.15, assumed: true, note: "hip joint half-spacing; not in the OCR. Hybrid III value (0.080 m)" }
  e3: { value: 1.17, note: "head CG forward of the neck axis (SOM-TA 2.2, from Part 572 drawings; used in 3-D and 2-D)" }
  mass_distribution_note: "segment weights = the Hybrid III 50th segment masses (madymo-hybrid3.md §3) regrouped to SOM-TA segments (spine into lower torso, feet into lower legs) and scaled by 164 lb / 165.906 lb; the Part 572 (Hybrid II) distribution itself is in SOM-TA Table 2, which is missing"
  load_cells:
    # Load cells (seatsim, not in the source): where the lumbar, upper-neck and femur loads are read.
    - { name: lumbar, joint: back, mount: child, axis: [0, 0, 1] }
    - { name: neck, joint: head_neck, mount: child, axis: [0, 0, 1] }
    - { name: femur_left, joint: knee_left, mount: parent }
    - { name: femur_right, joint: knee_right, mount: parent }
  belt_zones:
    # Where the belts must stay (14 CFR 25.562(c)(3), (c)(4); docs/belts.md "Belt position"), in the
    # segment frames. Not in SOM-TA: ASSUMED.
    shoulder:
      segment: upper_torso
      neck: [0, 2.0, 5.75]
      tip: [0, 7.4, 5.75]
      assumed: true
      note: "the shoulder line z = L2/2 (the shoulder joints); neck side = Table 4 neck radius 2.0 in; tip = the shoulder joint LS = 7.4 in"
    pelvis:
      segment: lower_torso
      thigh: [4.5, 0, -5.25]
      iliac_crest: [4.5, 0, -2.42]
      assumed: true
      note: "thigh = the hip-joint axis (H-point) height; iliac crest = the anterior superior iliac spines 0.30 x 0.24 m = 72 mm (2.83 in) above the hip-joint centres (Bell and Brand's regression, inter-ASIS distance 0.24 m assumed); on the ellipsoid's front (a = 4.5 in)"
  segments:
    - name: lower_torso
      number: 1
      parent: ~
      weight: { value: 49.77, assumed: true }
      inertia: [1.1538, 0.76, 1.0376]
      assumed: true
      note: "abdomino-pelvic incl. mid torso; L1 = 10.5 in (Table 1); CG rho1 = L1/2 = 5.25 in above the hip axis (assumed, Table 2 missing); Table 3 row (4.03, 0.76, 2.323) violates the triangle inequality; Ix, Iz recomputed from Iy by the SOM-TA 2.5.3 ellipsoid ratio method with semi-axes a = 4.5 (Table 4), b = LH + hip radius = 6.71, c = L1/2 = 5.25"
      ellipsoids:
        - { name: lower_torso, shape: ellipsoid, semi_axes: [4.5, 6.71, 5.25], center: [0, 0, 0], assumed: true, note: "a = Table 4 radius; b = LH + hip radius; c = L1/2 (figure 16 not in OCR)" }
        - { name: hip_right, shape: sphere, radius: 3.56, center: [0, -3.15, -5.25], note: "Table 4 hip radius, at the hip joint" }
        - { name: hip_left, shape: sphere, radius: 3.56, center: [0, 3.15, -5.25], note: "Table 4 hip radius, at the hip joint" }
    - name: upper_torso
      number: 2
      parent: lower_torso
      weight: { value: 35.06, assumed: true }
      inertia: [2.37, 0.926, 1.7]
      assumed: true
      note: "L2 = 11.5 in; CG rho2 = L2/2 = 5.75 in above joint 1 (assumed)"
      joint:
        name: back
        number: 1
        type: ball
        in_parent: [0, 0, 5.25]
        in_child: [0, 0, -5.75]
        limit_angle: 40 deg
        resistance: { model: somta_dummy, hold: { g: 2 }, damping: { value: "5.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "30 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: upper_torso, shape: ellipsoid, semi_axes: [4.5, 7.4, 5.75], center: [0, 0, 0], assumed: true, note: "a = Table 4 radius; b = LS (somta.md §10 #11); c = L2/2" }
        - { name: shoulder_right, shape: sphere, radius: 2.0, center: [0, -7.4, 5.75], note: "Table 4 shoulder radius (contact surface 25)" }
        - { name: shoulder_left, shape: sphere, radius: 2.0, center: [0, 7.4, 5.75], note: "Table 4 shoulder radius (contact surface 26)" }
    - name: neck
      number: 12
      parent: upper_torso
      weight: { value: 3.23, assumed: true }
      inertia: [0.0177, 0.0177, 0.0167]
      assumed: true
      note: "N = 4.88 in; CG at mid-length (assumed); Table 3 gives Iy only; Ix = Iy (cylinder along z), Iz = m r^2/2 with r = Table 4 neck radius"
      joint:
        name: torso_neck
        number: 2
        type: ball
        in_parent: [0, 0, 5.75]
        in_child: [0, 0, -2.44]
        limit_angle: 60 deg
        resistance: { model: somta_dummy, hold: { g: 2 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "50 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: neck, shape: cylinder, radius: 2.0, half_length: 2.44, center: [0, 0, 0], note: "Table 4 neck radius (circumference/2 pi); half length N/2" }
    - name: head
      number: 3
      parent: neck
      weight: { value: 9.88, assumed: true }
      inertia: [0.16, 0.266, 0.233]
      assumed: true
      note: "L3 = 8.35 in; CG e3 = 1.17 in forward of the neck axis (SOM-TA 2.2), 1.97 in above the head-neck joint (assumed, Hybrid III 0.050 m)"
      joint:
        name: head_neck
        number: 11
        type: hinge
        axis: [0, -1, 0]
        coordinate: alpha12
        reference_angle: 90 deg
        in_parent: [0, 0, 2.44]
        in_child: [-1.17, 0, -1.97]
        limit_angle: { value: "60 deg", assumed: true, note: "joint 11 has no Table 6 entry; the neck value used" }
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "50 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
        note: "SOM-TA: neck orientation = T3 H_k(alpha12); in this tree the head is the child, so its hinge axis is -y"
      ellipsoids:
        - { name: head, shape: ellipsoid, semi_axes: [3.44, 2.752, 4.175], center: [0, 0, 0], assumed: true, note: "a = Table 4 head radius (taken as half the head length); b = 0.8 a and c = L3/2 assumed" }
    - name: upper_arm_right
      number: 4
      parent: upper_torso
      weight: { value: 4.54, assumed: true }
      inertia: [0.131, 0.135, 0.022]
      assumed: true
      note: "L4 = 11.3 in; CG 5.9293 in below the shoulder (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed)"
      joint:
        name: shoulder_right
        number: 3
        type: ball
        in_parent: [0, -7.4, 5.75]
        in_child: [0, 0, 5.9293]
        limit_angle: 180 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "170 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: upper_arm_right, shape: cylinder, radius: 1.95, half_length: 5.65, center: [0, 0, 0.2793], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: elbow_right, shape: sphere, radius: 1.85, center: [0, 0, -5.3707], note: "at the elbow; lower-arm radius reused (assumed)" }
    - name: forearm_right
      number: 5
      parent: upper_arm_right
      weight: { value: 5.05, assumed: true }
      inertia: [0.105, 0.185, 0.195]
      assumed: true
      note: "includes the hand; L5 = 13.3 in (elbow to hand CG); CG 5.748 in from the elbow (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed)"
      joint:
        name: elbow_right
        number: 4
        type: hinge
        axis: [0, -1, 0]
        coordinate: alpha5
        reference_angle: 90 deg
        in_parent: [0, 0, -5.3707]
        in_child: [-5.748, 0, 0]
        limit_angle: 142 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "132 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: forearm_right, shape: cylinder, radius: 1.85, half_length: 6.65, center: [0.902, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: hand_right, shape: sphere, radius: 1.85, center: [7.552, 0, 0], note: "at the link end (hand CG); lower-arm radius reused (assumed)" }
    - name: upper_arm_left
      number: 6
      parent: upper_torso
      weight: { value: 4.54, assumed: true }
      inertia: [0.131, 0.135, 0.022]
      assumed: true
      note: "L4 = 11.3 in; CG 5.9293 in below the shoulder (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed)"
      joint:
        name: shoulder_left
        number: 5
        type: ball
        in_parent: [0, 7.4, 5.75]
        in_child: [0, 0, 5.9293]
        limit_angle: 180 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "170 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: upper_arm_left, shape: cylinder, radius: 1.95, half_length: 5.65, center: [0, 0, 0.2793], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: elbow_left, shape: sphere, radius: 1.85, center: [0, 0, -5.3707], note: "at the elbow; lower-arm radius reused (assumed)" }
    - name: forearm_left
      number: 7
      parent: upper_arm_left
      weight: { value: 5.05, assumed: true }
      inertia: [0.105, 0.185, 0.195]
      assumed: true
      note: "includes the hand; L5 = 13.3 in (elbow to hand CG); CG 5.748 in from the elbow (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed)"
      joint:
        name: elbow_left
        number: 6
        type: hinge
        axis: [0, -1, 0]
        coordinate: alpha7
        reference_angle: 90 deg
        in_parent: [0, 0, -5.3707]
        in_child: [-5.748, 0, 0]
        limit_angle: 142 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "132 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: forearm_left, shape: cylinder, radius: 1.85, half_length: 6.65, center: [0.902, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: hand_left, shape: sphere, radius: 1.85, center: [7.552, 0, 0], note: "at the link end (hand CG); lower-arm radius reused (assumed)" }
    - name: thigh_right
      number: 8
      parent: lower_torso
      weight: { value: 13.56, assumed: true }
      inertia: [0.2336, 1.22, 1.22]
      assumed: true
      note: "L8 = 16.5 in; CG 9.9393 in from the hip (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed); Table 3 row (0.212, 1.22, 0.873) violates the triangle inequality; recomputed from Iy as a solid cylinder along x (r = 3.1, L = 16.5): Iz = Iy, Ix = Iy (r^2/2)/(r^2/4 + L^2/12)"
      joint:
        name: hip_right
        number: 7
        type: ball
        in_parent: [0, -3.15, -5.25]
        in_child: [-9.9393, 0, 0]
        limit_angle: 30 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "20 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: thigh_right, shape: cylinder, radius: 3.1, half_length: 8.25, center: [-1.6893, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: knee_right, shape: sphere, radius: 2.3, center: [6.5607, 0, 0], note: "at the knee; lower-leg radius reused (assumed)" }
    - name: lower_leg_right
      number: 9
      parent: thigh_right
      weight: { value: 9.88, assumed: true }
      inertia: [1.28, 0.994, 0.505]
      assumed: true
      note: "includes the foot; L9 = 18.0 in; CG 9.7178 in below the knee (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed)"
      joint:
        name: knee_right
        number: 8
        type: hinge
        axis: [0, 1, 0]
        coordinate: alpha9
        reference_angle: 90 deg
        in_parent: [6.5607, 0, 0]
        in_child: [0, 0, 9.7178]
        limit_angle: 125 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "115 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: lower_leg_right, shape: cylinder, radius: 2.3, half_length: 9, center: [0, 0, 0.7178], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: foot_right, shape: sphere, radius: 1.6, center: [0, 0, -8.2822], note: "Table 4 foot radius, at the distal link end (Appendix A)" }
    - name: thigh_left
      number: 10
      parent: lower_torso
      weight: { value: 13.56, assumed: true }
      inertia: [0.2336, 1.22, 1.22]
      assumed: true
      note: "L8 = 16.5 in; CG 9.9393 in from the hip (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed); Table 3 row (0.212, 1.22, 0.873) violates the triangle inequality; recomputed from Iy as a solid cylinder along x (r = 3.1, L = 16.5): Iz = Iy, Ix = Iy (r^2/2)/(r^2/4 + L^2/12)"
      joint:
        name: hip_left
        number: 9
        type: ball
        in_parent: [0, 3.15, -5.25]
        in_child: [-9.9393, 0, 0]
        limit_angle: 30 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "20 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: thigh_left, shape: cylinder, radius: 3.1, half_length: 8.25, center: [-1.6893, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: knee_left, shape: sphere, radius: 2.3, center: [6.5607, 0, 0], note: "at the knee; lower-leg radius reused (assumed)" }
    - name: lower_leg_left
      number: 11
      parent: thigh_left
      weight: { value: 9.88, assumed: true }
      inertia: [1.28, 0.994, 0.505]
      assumed: true
      note: "includes the foot; L9 = 18.0 in; CG 9.7178 in below the knee (Hybrid III CG fraction (madymo-hybrid3.md §3), assumed)"
      joint:
        name: knee_left
        number: 10
        type: hinge
        axis: [0, 1, 0]
        coordinate: alpha11
        reference_angle: 90 deg
        in_parent: [6.5607, 0, 0]
        in_child: [0, 0, 9.7178]
        limit_angle: 125 deg
        resistance: { model: somta_dummy, hold: { g: 1 }, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, cubic_start: { value: "115 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "figure 9 values not in OCR; sensitivity parameter" } }
      ellipsoids:
        - { name: lower_leg_left, shape: cylinder, radius: 2.3, half_length: 9, center: [0, 0, 0.7178], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: foot_left, shape: sphere, radius: 1.6, center: [0, 0, -8.2822], note: "Table 4 foot radius, at the distal link end (Appendix A)" }
  accelerometers:
    - { name: head, segment: head, point: [0, 0, 0], note: "head CG (HIC)" }
    - { name: chest, segment: upper_torso, point: [0, 0, 0], assumed: true }
    - { name: pelvis, segment: lower_torso, point: [0, 0, 0], assumed: true }
  reference_posture:
    description: "SOM-TA figure 2 seated reference: torso and head upright, upper arms parallel to the torso, elbows and knees at 90 deg (alpha = 90 deg), all Euler angles 0"
    mode: joint
