# Hybrid III 50th-percentile male, MADYMO 3D 15-segment database (TNO, 1988), Appendix A.
# Data as printed (madymo-hybrid3.md §2-§5, §9) with the corrections listed under `corrections`.
occupant:
  name: hybrid3-50th
  description: >
    15-segment Hybrid III 50th male of the MADYMO 3D 4.1 input "HYBRID III SITTING MID SEVERITY"
    (WPAFB measurements, early 1987). Frames at the joints (MADYMO), cardan limb joints,
    flexion-torsion neck and lumbar joints; hands lumped into the lower arms.
  source: "madymo-hybrid3.md §2 (Table 1, branches), §3 (Appendix A geometry, masses, inertias), §4 (joints), §5.1 (ellipsoids), §9 (accelerometers); seed 002_5edf33a982e7e45a.txt"
  units: SI
  kind: dummy
  frames: joint
  total_mass: { value: 75.254, note: "sum of the printed segment masses (the paper states no total)" }
  corrections:
    - "upper_leg_left reference joint Y: printed 0.000, used +0.080 (mirror of upper_leg_right -0.080; madymo-hybrid3.md §14 #3)"
    - "chin ellipsoid X: printed -0.100 (behind the head/neck pivot, could never touch the chest), used +0.100 (§14 #4)"
    - "cardan function 4 (hip theta right) lost in OCR: point-mirror of function 2, supported by the surviving (1.800, 587.0) (§4.2, §14 #1)"
    - "cardan function 10 (shoulder psi right) lost in OCR: point-mirror of function 9 (§4.2, §14 #1)"
    - "cardan functions 5 (knee), 6 (locked DOFs), 11 (elbow twist), 12 (elbow flexion) lost in OCR: assumed per §14 #1 (see each function's note)"

  functions:
    # Cardan torque characteristics, torque [N*m] vs angle [rad] (madymo-hybrid3.md §4.2).
    cardan_1_hip_phi:        { x: [-1.6, -0.6, 0.0, 0.9, 1.0, 2.0], y: [-552, -52, 0, 68, 96, 596], x_unit: rad, y_unit: "N*m" }
    cardan_2_hip_theta_left: { x: [-1.8, -0.8, 0.0, 0.65, 1.65], y: [-587, -87, 0, 46, 546], x_unit: rad, y_unit: "N*m" }
    cardan_3_hip_psi:        { x: [-2.0, -1.0, 1.0, 2.0], y: [-500, 0, 0, 500], x_unit: rad, y_unit: "N*m" }
    cardan_4_hip_theta_right:
      { x: [-1.65, -0.65, 0.0, 0.8, 1.8], y: [-546, -46, 0, 87, 587], x_unit: rad, y_unit: "N*m", assumed: true,
        note: "reconstructed: fn4(x) = -fn2(-x); the surviving OCR point (1.800, 587.0) fits" }
    cardan_5_knee_phi:
      { x: [-2.5708, -1.5708, 0.728, 1.89], y: [-500, 0, 0, 581], x_unit: rad, y_unit: "N*m", assumed: true,
        note: "lost in OCR. Free from the straight leg (phi = -pi/2 from the 90 deg reference) to +0.728 rad, 500 N*m/rad stops outside; the upper stop passes through the OCR remnant (1.890, 581.0)" }
    cardan_6_locked:
      { x: [-1.0, 1.0], y: [-10000, 10000], x_unit: rad, y_unit: "N*m", assumed: true,
        note: "lost in OCR. 'Locked' DOF as a stiff linear spring 1e4 N*m/rad (§14 #1); a solver may use a kinematic constraint instead" }
    cardan_7_ankle_phi:      { x: [-1.9, -0.9, -0.8, 0.0, 0.7, 0.8, 1.8], y: [-537, -37, 0, 0, 0, 41, 541], x_unit: rad, y_unit: "N*m" }
    cardan_8_shoulder_phi:   { x: [-3.5, -2.5, 0.0, 1.3, 2.3], y: [-500, 0, 0, 0, 500], x_unit: rad, y_unit: "N*m" }
    cardan_9_shoulder_psi_left: { x: [0.0, 2.5, 3.5], y: [0, 26, 526], x_unit: rad, y_unit: "N*m", note: "as printed; 'probably complete' (§4.2)" }
    cardan_10_shoulder_psi_right:
      { x: [-3.5, -2.5, 0.0], y: [-526, -26, 0], x_unit: rad, y_unit: "N*m", assumed: true, note: "reconstructed: point-mirror of function 9" }
    cardan_11_elbow_phi_twist:
      { x: [-2.0, -1.0, 1.0, 2.0], y: [-500, 0, 0, 500], x_unit: rad, y_unit: "N*m", assumed: true,
        note: "lost in OCR. About +/-1 rad free twist, 500 N*m/rad stops (§14 #1)" }
    cardan_12_elbow_psi_flexion:
      { x: [-3.5, -2.5, 0.0, 1.0], y: [-500, 0, 0, 500], x_unit: rad, y_unit: "N*m", assumed: true,
        note: "lost in OCR. Free for -2.5 <= psi <= 0 (negative = flexion), 500 N*m/rad stops (§14 #1)" }
    # Flexion-torsion characteristics (§4.3, verbatim).
    ft_1_lumbar_flexion: { x: [0.0, 1.0], y: [0.0, 2978.0], x_unit: rad, y_unit: "N*m" }
    ft_2_lumbar_torsion: { x: [-1.0, -0.175, 0.175, 1.0], y: [-126, -40, 40, 126], x_unit: rad, y_unit: "N*m" }
    ft_3_neck_flexion:   { x: [0.0, 0.021, 0.390, 0.500, 0.590, 0.660, 0.680, 0.710, 1.710], y: [0.0, 4.7, 30.0, 40.6, 53.7, 71.1, 77.7, 84.8, 538.0], x_unit: rad, y_unit: "N*m" }
    ft_4_neck_torsion:   { x: [-1.0, -0.175, 0.175, 1.0], y: [-103, -28, 28, 103], x_unit: rad, y_unit: "N*m" }
    # Ellipsoid force-penetration characteristic 1 (chest, used by the chin contact; §5.1).
    ellipsoid_1_chest:   { x: [0.0, 0.051], y: [0.0, 2250.0], x_unit: m, y_unit: N }

  load_cells:
    # Load cells (seatsim, not in the source): where the lumbar, upper-neck and femur loads are read.
    - { name: lumbar, joint: lumbar_lower, mount: child, axis: [0, 0, 1] }
    - { name: neck, joint: neck_upper, mount: child, axis: [0, 0, 1] }
    - { name: femur_left, joint: knee_left, mount: parent }
    - { name: femur_right, joint: knee_right, mount: parent }
  belt_zones:
    # Where the belts must stay (14 CFR 25.562(c)(3), (c)(4); docs/belts.md "Belt position"), in the
    # segment frames. Not in the MADYMO source: ASSUMED.
    shoulder:
      segment: upper_torso
      neck: [0.061, 0.043, 0.205]
      tip: [0.061, 0.188, 0.205]
      assumed: true
      note: "on the shoulder line through the shoulder joints (x = 0.061, z = 0.205); neck side = the neck ellipsoid's 0.043 m; tip = the shoulder joint 0.188 m"
    pelvis:
      segment: lower_torso
      thigh: [0.125, 0, 0]
      iliac_crest: [0.125, 0, 0.072]
      assumed: true
      note: "thigh = the hip-joint axis (H-point) height; iliac crest = the anterior superior iliac spines 0.30 x 0.24 m = 72 mm above the hip-joint centres (Bell and Brand's regression, inter-ASIS distance 0.24 m assumed); on the pelvis ellipsoid's front (a = 0.125 m)"
  segments:
    - name: lower_torso
      number: 1
      parent: ~
      mass: 20.17
      com: [-0.001, 0.000, 0.041]
      inertia: [0.2393, 0.0823, 0.1647]
      note: "origin at the H-point; y along the hip centreline (Table 2)"
      ellipsoids:
        - { name: lower_torso, semi_axes: [0.125, 0.183, 0.122], center: [0.000, 0.000, 0.000] }

    - name: spine
      number: 2
      parent: lower_torso
      mass: 2.667
      com: [0.025, 0.000, 0.065]
      inertia: [0.01, 0.01, 0.01]
      note: "principal moments below 0.01 kg*m^2 were set to 0.01 in the source (§3)"
      joint:
        name: lumbar_lower
        number: 1
        type: flexion_torsion
        in_parent: [-0.075, 0.000, 0.090]
        resistance: { model: flexion_torsion, flexion: ft_1_lumbar_flexion, torsion: ft_2_lumbar_torsion, damping: "30.50 N*m*s/rad", friction: "0.00 N*m" }
      ellipsoids:
        - { name: abdomen, semi_axes: [0.110, 0.165, 0.110], center: [0.024, 0.000, 0.066] }

    - name: upper_torso
      number: 3
      parent: spine
      mass: 16.09
      com: [0.056, 0.000, 0.125]
      inertia: [0.2961, 0.2319, 0.1959]
      joint:
        name: lumbar_upper
        number: 2
        type: flexion_torsion
        in_parent: [0.006, 0.000, 0.130]
        resistance: { model: flexion_torsion, flexion: ft_1_lumbar_flexion, torsion: ft_2_lumbar_torsion, damping: "30.50 N*m*s/rad", friction: "0.00 N*m" }
      ellipsoids:
        - { name: upper_torso, semi_axes: [0.120, 0.158, 0.138], center: [0.075, 0.000, 0.124], stiffness: ellipsoid_1_chest }
        - { name: shoulders, semi_axes: [0.050, 0.220, 0.050], center: [0.061, 0.000, 0.205] }

    - name: neck
      number: 4
      parent: upper_torso
      mass: 1.480
      com: [0.027, 0.000, 0.043]
      inertia: [0.01, 0.01, 0.01]
      joint:
        name: neck_lower
        number: 3
        type: flexion_torsion
        in_parent: [0.104, 0.000, 0.285]
        frame_in_parent: { rotations: [[y, "0.4768 rad"]], note: "= 0.0230 - (-0.4538): coincides with the neck frame at t = 0 (§4.3)" }
        resistance: { model: flexion_torsion, flexion: ft_3_neck_flexion, torsion: ft_4_neck_torsion, damping: "2.30 N*m*s/rad", friction: "2.00 N*m" }
      ellipsoids:
        - { name: neck, semi_axes: [0.043, 0.043, 0.076], center: [0.000, 0.000, 0.044] }

    - name: head
      number: 5
      parent: neck
      mass: 4.535
      com: [0.014, 0.000, 0.050]
      inertia: [0.0159, 0.0240, 0.0221]
      inertia_frame:
        matrix: [[0.8943, 0.0002, 0.4475], [-0.0001, -1.0000, 0.0006], [0.4475, -0.0006, -0.8943]]
        note: "cosine matrix as printed; det = +1, symmetric to 4 decimals (§3)"
      joint:
        name: neck_upper
        number: 4
        type: flexion_torsion
        in_parent: [0.000, 0.000, 0.133]
        resistance: { model: flexion_torsion, flexion: ft_3_neck_flexion, torsion: ft_4_neck_torsion, damping: "2.30 N*m*s/rad", friction: "2.00 N*m" }
      ellipsoids:
        - { name: head, semi_axes: [0.105, 0.071, 0.105], center: [0.014, 0.000, 0.050] }
        - { name: chin, semi_axes: [0.020, 0.020, 0.020], center: [0.100, 0.000, -0.041],
            note: "X corrected from the printed -0.100 (see corrections)" }

    - name: upper_arm_left
      number: 6
      parent: upper_torso
      mass: 2.085
      com: [0.000, 0.000, -0.138]
      inertia: [0.0116, 0.0113, 0.0100]
      joint:
        name: shoulder_left
        number: 7
        type: cardan
        in_parent: [0.061, 0.188, 0.205]
        frame_in_parent: { rotations: [[x, 90 deg], [y, 90 deg]] }
        frame_in_child: { rotations: [[x, 90 deg], [y, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_8_shoulder_phi, damping: "2.00 N*m*s/rad", friction: "11.40 N*m" }
            - { dof: theta, loading: cardan_6_locked,       damping: "4.00 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_9_shoulder_psi_left, damping: "4.00 N*m*s/rad", friction: "11.40 N*m" }
      ellipsoids:
        - { name: upper_arm_left, semi_axes: [0.048, 0.044, 0.153], center: [0.000, 0.000, -0.113] }

    - name: lower_arm_left
      number: 7
      parent: upper_arm_left
      mass: 2.318
      com: [-0.002, 0.000, -0.146]
      inertia: [0.0339, 0.0337, 0.0100]
      note: "includes the hand"
      joint:
        name: elbow_left
        number: 9
        type: cardan
        in_parent: [0.000, 0.000, -0.263]
        frame_in_parent: { rotations: [[y, -90 deg], [x, -90 deg]] }
        frame_in_child: { rotations: [[y, -90 deg], [x, -90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_11_elbow_phi_twist,   damping: "2.00 N*m*s/rad", friction: "3.20 N*m" }
            - { dof: theta, loading: cardan_6_locked,             damping: "4.00 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_12_elbow_psi_flexion, damping: "2.00 N*m*s/rad", friction: "3.20 N*m" }
      ellipsoids:
        - { name: lower_arm_left, semi_axes: [0.045, 0.045, 0.230], center: [0.000, 0.000, -0.188] }

    - name: upper_arm_right
      number: 8
      parent: upper_torso
      mass: 2.085
      com: [0.000, 0.000, -0.138]
      inertia: [0.0116, 0.0113, 0.0100]
      joint:
        name: shoulder_right
        number: 8
        type: cardan
        in_parent: [0.061, -0.188, 0.205]
        frame_in_parent: { rotations: [[x, 90 deg], [y, 90 deg]] }
        frame_in_child: { rotations: [[x, 90 deg], [y, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_8_shoulder_phi,        damping: "2.00 N*m*s/rad", friction: "11.40 N*m" }
            - { dof: theta, loading: cardan_6_locked,              damping: "4.00 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_10_shoulder_psi_right, damping: "4.00 N*m*s/rad", friction: "11.40 N*m" }
      ellipsoids:
        - { name: upper_arm_right, semi_axes: [0.048, 0.044, 0.153], center: [0.000, 0.000, -0.113] }

    - name: lower_arm_right
      number: 9
      parent: upper_arm_right
      mass: 2.318
      com: [-0.002, 0.000, -0.146]
      inertia: [0.0339, 0.0337, 0.0100]
      note: "includes the hand"
      joint:
        name: elbow_right
        number: 10
        type: cardan
        in_parent: [0.000, 0.000, -0.263]
        frame_in_parent: { rotations: [[y, -90 deg], [x, -90 deg]] }
        frame_in_child: { rotations: [[y, -90 deg], [x, -90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_11_elbow_phi_twist,   damping: "2.00 N*m*s/rad", friction: "3.20 N*m" }
            - { dof: theta, loading: cardan_6_locked,             damping: "4.00 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_12_elbow_psi_flexion, damping: "2.00 N*m*s/rad", friction: "3.20 N*m" }
      ellipsoids:
        - { name: lower_arm_right, semi_axes: [0.045, 0.045, 0.230], center: [0.000, 0.000, -0.188] }

    - name: upper_leg_left
      number: 10
      parent: lower_torso
      mass: 6.220
      com: [0.253, 0.000, 0.000]
      inertia: [0.0688, 0.0674, 0.0121]
      joint:
        name: hip_left
        number: 1
        type: cardan
        in_parent: { value: [0.000, 0.080, 0.000], note: "Y printed 0.000; corrected to +0.080 (see corrections)" }
        frame_in_parent: { rotations: [[z, 90 deg]] }
        frame_in_child: { rotations: [[z, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_1_hip_phi,        damping: "6.00 N*m*s/rad", friction: "45.00 N*m" }
            - { dof: theta, loading: cardan_2_hip_theta_left, damping: "6.00 N*m*s/rad", friction: "45.00 N*m" }
            - { dof: psi,   loading: cardan_3_hip_psi,        damping: "5.00 N*m*s/rad", friction: "14.00 N*m" }
      ellipsoids:
        - { name: upper_leg_left, semi_axes: [0.234, 0.078, 0.080], center: [0.208, 0.000, 0.000] }
        - { name: knee_left, semi_axes: [0.068, 0.052, 0.068], center: [0.420, 0.000, 0.000] }

    - name: lower_leg_left
      number: 11
      parent: upper_leg_left
      mass: 3.283
      com: [0.005, 0.000, -0.171]
      inertia: [0.0758, 0.0762, 0.0100]
      joint:
        name: knee_left
        number: 3
        type: cardan
        in_parent: [0.420, 0.000, 0.000]
        frame_in_parent: { rotations: [[z, 90 deg]] }
        frame_in_child: { rotations: [[z, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_5_knee_phi, damping: "5.00 N*m*s/rad", friction: "11.00 N*m" }
            - { dof: theta, loading: cardan_6_locked,   damping: "7.50 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_6_locked,   damping: "4.00 N*m*s/rad", friction: "0.00 N*m" }
      ellipsoids:
        - { name: lower_leg_left, semi_axes: [0.055, 0.052, 0.248], center: [0.005, 0.000, -0.210] }

    - name: foot_left
      number: 12
      parent: lower_leg_left
      mass: 1.250
      com: [0.045, 0.000, -0.032]
      inertia: [0.01, 0.01, 0.01]
      joint:
        name: ankle_left
        number: 5
        type: cardan
        in_parent: [0.000, 0.000, -0.414]
        frame_in_parent: { rotations: [[z, 90 deg]] }
        frame_in_child: { rotations: [[z, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_7_ankle_phi, damping: "1.00 N*m*s/rad", friction: "1.00 N*m" }
            - { dof: theta, loading: cardan_6_locked,    damping: "1.00 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_6_locked,    damping: "1.00 N*m*s/rad", friction: "0.00 N*m" }
      ellipsoids:
        - { name: foot_left, semi_axes: [0.137, 0.040, 0.040], center: [0.080, 0.000, -0.046] }
        - { name: heel_left, semi_axes: [0.030, 0.030, 0.030], center: [-0.035, 0.000, -0.070] }

    - name: upper_leg_right
      number: 13
      parent: lower_torso
      mass: 6.220
      com: [0.253, 0.000, 0.000]
      inertia: [0.0688, 0.0674, 0.0121]
      joint:
        name: hip_right
        number: 2
        type: cardan
        in_parent: [0.000, -0.080, 0.000]
        frame_in_parent: { rotations: [[z, 90 deg]] }
        frame_in_child: { rotations: [[z, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_1_hip_phi,         damping: "6.00 N*m*s/rad", friction: "45.00 N*m" }
            - { dof: theta, loading: cardan_4_hip_theta_right, damping: "6.00 N*m*s/rad", friction: "45.00 N*m" }
            - { dof: psi,   loading: cardan_3_hip_psi,         damping: "5.00 N*m*s/rad", friction: "14.00 N*m" }
      ellipsoids:
        - { name: upper_leg_right, semi_axes: [0.234, 0.078, 0.080], center: [0.208, 0.000, 0.000] }
        - { name: knee_right, semi_axes: [0.068, 0.052, 0.068], center: [0.420, 0.000, 0.000] }

    - name: lower_leg_right
      number: 14
      parent: upper_leg_right
      mass: 3.283
      com: [0.005, 0.000, -0.171]
      inertia: [0.0758, 0.0762, 0.0100]
      joint:
        name: knee_right
        number: 4
        type: cardan
        in_parent: [0.420, 0.000, 0.000]
        frame_in_parent: { rotations: [[z, 90 deg]] }
        frame_in_child: { rotations: [[z, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_5_knee_phi, damping: "5.00 N*m*s/rad", friction: "11.00 N*m" }
            - { dof: theta, loading: cardan_6_locked,   damping: "7.50 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_6_locked,   damping: "4.00 N*m*s/rad", friction: "0.00 N*m" }
      ellipsoids:
        - { name: lower_leg_right, semi_axes: [0.055, 0.052, 0.248], center: [0.005, 0.000, -0.210] }

    - name: foot_right
      number: 15
      parent: lower_leg_right
      mass: 1.250
      com: [0.045, 0.000, -0.032]
      inertia: [0.01, 0.01, 0.01]
      joint:
        name: ankle_right
        number: 6
        type: cardan
        in_parent: [0.000, 0.000, -0.414]
        frame_in_parent: { rotations: [[z, 90 deg]] }
        frame_in_child: { rotations: [[z, 90 deg]] }
        resistance:
          model: tabulated
          dofs:
            - { dof: phi,   loading: cardan_7_ankle_phi, damping: "1.00 N*m*s/rad", friction: "1.00 N*m" }
            - { dof: theta, loading: cardan_6_locked,    damping: "1.00 N*m*s/rad", friction: "0.00 N*m" }
            - { dof: psi,   loading: cardan_6_locked,    damping: "1.00 N*m*s/rad", friction: "0.00 N*m" }
      ellipsoids:
        - { name: foot_right, semi_axes: [0.137, 0.040, 0.040], center: [0.080, 0.000, -0.046] }
        - { name: heel_right, semi_axes: [0.030, 0.030, 0.030], center: [-0.035, 0.000, -0.070] }

  accelerometers:
    - { name: pelvis, segment: lower_torso, point: [-0.044, 0.000, 0.005] }
    - { name: chest, segment: upper_torso, point: [0.039, 0.000, 0.122] }
    - { name: head, segment: head, point: [0.014, 0.000, 0.050], note: "the head CG" }

  reference_posture:
    description: "sitting reference position of Fig. 1: every joint coordinate system pair coincides, all cardan and flexion-torsion angles 0"
    mode: joint

  initial_posture:
    description: "initial position of the mid-severity sled simulation (Fig. 5): each segment one rotation about y relative to inertial (= sled) axes; root origin at (0, 0, 0)"
    source: "madymo-hybrid3.md §3 'Initial orientation'"
    mode: absolute
    root_position: [0, 0, 0]
    segments:
      lower_torso:     { rotations: [[y, "-0.4538 rad"]] }
      spine:           { rotations: [[y, "-0.4538 rad"]] }
      upper_torso:     { rotations: [[y, "-0.4538 rad"]] }
      neck:            { rotations: [[y, "0.0230 rad"]] }
      head:            { rotations: [[y, "0.0230 rad"]] }
      upper_arm_left:  { rotations: [[y, "-1.1000 rad"]] }
      upper_arm_right: { rotations: [[y, "-1.1000 rad"]] }
      lower_arm_left:  { rotations: [[y, "-1.5708 rad"]] }
      lower_arm_right: { rotations: [[y, "-1.5708 rad"]] }
      upper_leg_left:  { rotations: [[y, "-0.2990 rad"]] }
      upper_leg_right: { rotations: [[y, "-0.2990 rad"]] }
      lower_leg_left:  { rotations: [[y, "-0.9400 rad"]] }
      lower_leg_right: { rotations: [[y, "-0.9400 rad"]] }
      foot_left:       { rotations: [[y, "-0.9465 rad"]] }
      foot_right:      { rotations: [[y, "-0.9465 rad"]] }
