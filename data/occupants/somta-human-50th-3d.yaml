# SOM-TA standard occupant: 50th-percentile human male (USAF manikin, CAMI ref. 8), 3-D 12-segment model.
occupant:
  name: somta-human-50th-3d
  description: >
    SOM-TA (DOT/FAA/CT-86/25-I, 1986) 3-D occupant: 12 rigid segments, 29 DOF; frames at the segment mass
    centres, all axes parallel in the seated reference posture of SOM-TA figure 2 (x forward, y left, z up).
    Lengths, inertias and contact radii from SOM-TA Tables 1, 3, 4, 6. SOM-TA Table 2 (weights, CG locations)
    and LS, LH are missing from the OCR: those values are assumed (see each segment's note).
  source: "somta.md §1.1, §2 (Table 6), §4 (Tables 1, 3, 4), §8.1 (Appendix A); seed 000_1b997b16c6ca287f.txt"
  units: english
  kind: human
  frames: com
  total_weight: { value: "170 lbf", assumed: true, note: "50th-percentile U.S. Army male aviator weight (helicopter-seat.md Table 2.1); SOM-TA gives no total" }
  lateral_spacing:
    LS: { value: 7.4, assumed: true, note: "shoulder joint half-spacing; not in the OCR. Hybrid III value (0.188 m, madymo-hybrid3.md §3)" }
    LH: { value: 3.15, assumed: true, note: "hip joint half-spacing; not in the OCR. Hybrid III value (0.080 m)" }
  e3: { value: 1.17, note: "head CG forward of the neck axis (SOM-TA 2.2, from Part 572 drawings; used in 3-D and 2-D)" }
  mass_distribution_note: "segment weights = 170 lb x Dempster (1955) segment fractions as tabulated by Winter, Biomechanics and Motor Control of Human Movement, Table 4.1: pelvis+abdomen 0.281, thorax 0.216, head+neck 0.081 (split head:neck in the Hybrid III ratio 4.535:1.48), upper arm 0.028, forearm+hand 0.022, thigh 0.100, leg+foot 0.061"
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
      neck: [0, 2.0, 6.55]
      tip: [0, 7.4, 6.55]
      assumed: true
      note: "the shoulder line z = L2/2 (the shoulder joints); neck side = Table 4 neck radius 2.0 in; tip = the shoulder joint LS = 7.4 in"
    pelvis:
      segment: lower_torso
      thigh: [4.0, 0, -4.72]
      iliac_crest: [4.0, 0, -1.89]
      assumed: true
      note: "thigh = the hip-joint axis (H-point) height; iliac crest = the anterior superior iliac spines 0.30 x 0.24 m = 72 mm (2.83 in) above the hip-joint centres (Bell and Brand's regression, inter-ASIS distance 0.24 m assumed); on the ellipsoid's front (a = 4.0 in)"
  segments:
    - name: lower_torso
      number: 1
      parent: ~
      weight: { value: 47.77, assumed: true }
      inertia: [2.0923, 1.19, 1.8971]
      assumed: true
      note: "abdomino-pelvic incl. mid torso; L1 = 9.44 in (Table 1); CG rho1 = L1/2 = 4.72 in above the hip axis (assumed, Table 2 missing); Table 3 row (4.03, 1.19, 2.323) violates the triangle inequality; Ix, Iz recomputed from Iy by the SOM-TA 2.5.3 ellipsoid ratio method with semi-axes a = 4.0 (Table 4), b = LH + hip radius = 6.71, c = L1/2 = 4.72"
      ellipsoids:
        - { name: lower_torso, shape: ellipsoid, semi_axes: [4, 6.71, 4.72], center: [0, 0, 0], assumed: true, note: "a = Table 4 radius; b = LH + hip radius; c = L1/2 (figure 16 not in OCR)" }
        - { name: hip_right, shape: sphere, radius: 3.56, center: [0, -3.15, -4.72], note: "Table 4 hip radius, at the hip joint" }
        - { name: hip_left, shape: sphere, radius: 3.56, center: [0, 3.15, -4.72], note: "Table 4 hip radius, at the hip joint" }
    - name: upper_torso
      number: 2
      parent: lower_torso
      weight: { value: 36.72, assumed: true }
      inertia: [2.37, 3.29, 1.7]
      assumed: true
      note: "L2 = 13.1 in; CG rho2 = L2/2 = 6.55 in above joint 1 (assumed)"
      joint:
        name: back
        number: 1
        type: ball
        in_parent: [0, 0, 4.72]
        in_child: [0, 0, -6.55]
        limit_angle: 40 deg
        resistance: { model: somta_human, damping: { value: "5.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "30 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: upper_torso, shape: ellipsoid, semi_axes: [5, 7.4, 6.55], center: [0, 0, 0], assumed: true, note: "a = Table 4 radius; b = LS (somta.md §10 #11); c = L2/2" }
        - { name: shoulder_right, shape: sphere, radius: 2.0, center: [0, -7.4, 6.55], note: "Table 4 shoulder radius (contact surface 25)" }
        - { name: shoulder_left, shape: sphere, radius: 2.0, center: [0, 7.4, 6.55], note: "Table 4 shoulder radius (contact surface 26)" }
    - name: neck
      number: 12
      parent: upper_torso
      weight: { value: 3.39, assumed: true }
      inertia: [0.019, 0.019, 0.0176]
      assumed: true
      note: "N = 5.1 in; CG at mid-length (assumed); Table 3 gives Iy only; Ix = Iy (cylinder along z), Iz = m r^2/2 with r = Table 4 neck radius"
      joint:
        name: torso_neck
        number: 2
        type: ball
        in_parent: [0, 0, 6.55]
        in_child: [0, 0, -2.55]
        limit_angle: 60 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "50 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: neck, shape: cylinder, radius: 2.0, half_length: 2.55, center: [0, 0, 0], note: "Table 4 neck radius (circumference/2 pi); half length N/2" }
    - name: head
      number: 3
      parent: neck
      weight: { value: 10.38, assumed: true }
      inertia: [0.16, 0.199, 0.233]
      assumed: true
      note: "L3 = 8.5 in; CG e3 = 1.17 in forward of the neck axis (SOM-TA 2.2), 1.97 in above the head-neck joint (assumed, Hybrid III 0.050 m)"
      joint:
        name: head_neck
        number: 11
        type: hinge
        axis: [0, -1, 0]
        coordinate: alpha12
        reference_angle: 90 deg
        in_parent: [0, 0, 2.55]
        in_child: [-1.17, 0, -1.97]
        limit_angle: { value: "60 deg", assumed: true, note: "joint 11 has no Table 6 entry; the neck value used" }
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "50 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
        note: "SOM-TA: neck orientation = T3 H_k(alpha12); in this tree the head is the child, so its hinge axis is -y"
      ellipsoids:
        - { name: head, shape: ellipsoid, semi_axes: [3.75, 3, 4.25], center: [0, 0, 0], assumed: true, note: "a = Table 4 head radius (taken as half the head length); b = 0.8 a and c = L3/2 assumed" }
    - name: upper_arm_right
      number: 4
      parent: upper_torso
      weight: { value: 4.76, assumed: true }
      inertia: [0.131, 0.12, 0.022]
      assumed: true
      note: "L4 = 11.6 in; CG 5.0576 in below the shoulder (Dempster/Winter CG fraction, assumed)"
      joint:
        name: shoulder_right
        number: 3
        type: ball
        in_parent: [0, -7.4, 6.55]
        in_child: [0, 0, 5.0576]
        limit_angle: 180 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "170 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: upper_arm_right, shape: cylinder, radius: 2.1, half_length: 5.8, center: [0, 0, -0.7424], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: elbow_right, shape: sphere, radius: 1.65, center: [0, 0, -6.5424], note: "at the elbow; lower-arm radius reused (assumed)" }
    - name: forearm_right
      number: 5
      parent: upper_arm_right
      weight: { value: 3.74, assumed: true }
      inertia: [0.105, 0.254, 0.195]
      assumed: true
      note: "includes the hand; L5 = 14.8 in (elbow to hand CG); CG 7.7265 in from the elbow (Dempster/Winter CG fraction, assumed)"
      joint:
        name: elbow_right
        number: 4
        type: hinge
        axis: [0, -1, 0]
        coordinate: alpha5
        reference_angle: 90 deg
        in_parent: [0, 0, -6.5424]
        in_child: [-7.7265, 0, 0]
        limit_angle: 142 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "132 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: forearm_right, shape: cylinder, radius: 1.65, half_length: 7.4, center: [-0.3265, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: hand_right, shape: sphere, radius: 1.65, center: [7.0735, 0, 0], note: "at the link end (hand CG); lower-arm radius reused (assumed)" }
    - name: upper_arm_left
      number: 6
      parent: upper_torso
      weight: { value: 4.76, assumed: true }
      inertia: [0.131, 0.12, 0.022]
      assumed: true
      note: "L4 = 11.6 in; CG 5.0576 in below the shoulder (Dempster/Winter CG fraction, assumed)"
      joint:
        name: shoulder_left
        number: 5
        type: ball
        in_parent: [0, 7.4, 6.55]
        in_child: [0, 0, 5.0576]
        limit_angle: 180 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "170 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: upper_arm_left, shape: cylinder, radius: 2.1, half_length: 5.8, center: [0, 0, -0.7424], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: elbow_left, shape: sphere, radius: 1.65, center: [0, 0, -6.5424], note: "at the elbow; lower-arm radius reused (assumed)" }
    - name: forearm_left
      number: 7
      parent: upper_arm_left
      weight: { value: 3.74, assumed: true }
      inertia: [0.105, 0.254, 0.195]
      assumed: true
      note: "includes the hand; L5 = 14.8 in (elbow to hand CG); CG 7.7265 in from the elbow (Dempster/Winter CG fraction, assumed)"
      joint:
        name: elbow_left
        number: 6
        type: hinge
        axis: [0, -1, 0]
        coordinate: alpha7
        reference_angle: 90 deg
        in_parent: [0, 0, -6.5424]
        in_child: [-7.7265, 0, 0]
        limit_angle: 142 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "132 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: forearm_left, shape: cylinder, radius: 1.65, half_length: 7.4, center: [-0.3265, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: hand_left, shape: sphere, radius: 1.65, center: [7.0735, 0, 0], note: "at the link end (hand CG); lower-arm radius reused (assumed)" }
    - name: thigh_right
      number: 8
      parent: lower_torso
      weight: { value: 17, assumed: true }
      inertia: [0.2803, 1.41, 1.41]
      assumed: true
      note: "L8 = 17.1 in; CG 7.4043 in from the hip (Dempster/Winter CG fraction, assumed); Table 3 row (0.212, 1.41, 0.873) violates the triangle inequality; recomputed from Iy as a solid cylinder along x (r = 3.28, L = 17.1): Iz = Iy, Ix = Iy (r^2/2)/(r^2/4 + L^2/12)"
      joint:
        name: hip_right
        number: 7
        type: ball
        in_parent: [0, -3.15, -4.72]
        in_child: [-7.4043, 0, 0]
        limit_angle: 30 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "20 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: thigh_right, shape: cylinder, radius: 3.28, half_length: 8.55, center: [1.1457, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: knee_right, shape: sphere, radius: 2.23, center: [9.6957, 0, 0], note: "at the knee; lower-leg radius reused (assumed)" }
    - name: lower_leg_right
      number: 9
      parent: thigh_right
      weight: { value: 10.37, assumed: true }
      inertia: [1.28, 1.17, 0.505]
      assumed: true
      note: "includes the foot; L9 = 18.4 in; CG 9.6219 in below the knee (Dempster/Winter CG fraction, assumed)"
      joint:
        name: knee_right
        number: 8
        type: hinge
        axis: [0, 1, 0]
        coordinate: alpha9
        reference_angle: 90 deg
        in_parent: [9.6957, 0, 0]
        in_child: [0, 0, 9.6219]
        limit_angle: 125 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "115 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: lower_leg_right, shape: cylinder, radius: 2.23, half_length: 9.2, center: [0, 0, 0.4219], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: foot_right, shape: sphere, radius: 1.6, center: [0, 0, -8.7781], note: "Table 4 foot radius, at the distal link end (Appendix A)" }
    - name: thigh_left
      number: 10
      parent: lower_torso
      weight: { value: 17, assumed: true }
      inertia: [0.2803, 1.41, 1.41]
      assumed: true
      note: "L8 = 17.1 in; CG 7.4043 in from the hip (Dempster/Winter CG fraction, assumed); Table 3 row (0.212, 1.41, 0.873) violates the triangle inequality; recomputed from Iy as a solid cylinder along x (r = 3.28, L = 17.1): Iz = Iy, Ix = Iy (r^2/2)/(r^2/4 + L^2/12)"
      joint:
        name: hip_left
        number: 9
        type: ball
        in_parent: [0, 3.15, -4.72]
        in_child: [-7.4043, 0, 0]
        limit_angle: 30 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "20 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: thigh_left, shape: cylinder, radius: 3.28, half_length: 8.55, center: [1.1457, 0, 0], orientation: { rotations: [[y, 90 deg]] }, note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: knee_left, shape: sphere, radius: 2.23, center: [9.6957, 0, 0], note: "at the knee; lower-leg radius reused (assumed)" }
    - name: lower_leg_left
      number: 11
      parent: thigh_left
      weight: { value: 10.37, assumed: true }
      inertia: [1.28, 1.17, 0.505]
      assumed: true
      note: "includes the foot; L9 = 18.4 in; CG 9.6219 in below the knee (Dempster/Winter CG fraction, assumed)"
      joint:
        name: knee_left
        number: 10
        type: hinge
        axis: [0, 1, 0]
        coordinate: alpha11
        reference_angle: 90 deg
        in_parent: [9.6957, 0, 0]
        in_child: [0, 0, 9.6219]
        limit_angle: 125 deg
        resistance: { model: somta_human, damping: { value: "1.0 lbf*in*s/rad", assumed: true }, muscle_tone: { value: "0 lbf*in", assumed: true, note: "figure 10 values not in OCR; no muscle tone by default" }, cubic_start: { value: "115 deg", assumed: true }, limit_torque: { value: "2000 lbf*in", assumed: true, note: "sensitivity parameter" } }
      ellipsoids:
        - { name: lower_leg_left, shape: cylinder, radius: 2.23, half_length: 9.2, center: [0, 0, 0.4219], note: "radius Table 4; half length = half the segment length (assumed)" }
        - { name: foot_left, shape: sphere, radius: 1.6, center: [0, 0, -8.7781], note: "Table 4 foot radius, at the distal link end (Appendix A)" }
  accelerometers:
    - { name: head, segment: head, point: [0, 0, 0], note: "head CG (HIC)" }
    - { name: chest, segment: upper_torso, point: [0, 0, 0], assumed: true }
    - { name: pelvis, segment: lower_torso, point: [0, 0, 0], assumed: true }
  reference_posture:
    description: "SOM-TA figure 2 seated reference: torso and head upright, upper arms parallel to the torso, elbows and knees at 90 deg (alpha = 90 deg), all Euler angles 0"
    mode: joint
