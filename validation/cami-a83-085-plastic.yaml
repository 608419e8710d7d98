# docs/validation.md §1.2.1, the elastic-plastic CAMI seat: samples/cami-a83-085/deck.yaml on
# validation/seats/cami-a83-085-seat-plastic.yaml, whose beams follow the listing's trilinear
# material cards instead of SOM-TA's elastic flag. Everything but the title and the seat is the
# sample's (tests/validation checks that it stays so).
#
# SOM-TA validation case: CAMI sled test A83-085 (SOM-TA section 5; digest
# /work/shared/digest/somta.md §7). Three 50th-percentile dummies on the modified triple transport
# seat with inversion-tube energy absorbers, 9 g / 49 ft/s forward sled pulse, floor warped before
# the pulse. Expected (SOM-TA 5.3): the seat does not fail, the EAs stroke, the chest contacts the
# knees at about 0.20 s, occupant accelerations peak near 0.20 s.
#
# Differences from SOM-TA, on purpose:
# * SOM-TA modelled the three dummies as its standard TWO-dimensional occupant (11 segments,
#   planar). Here they are the 3-D 12-segment SOM-TA Part 572 50th model
#   (data/occupants/somta-part572-50th-3d.yaml), so the lateral asymmetry of the warped seat and
#   of its two EAs reaches the occupants.
# * Cushion, floor, footrest, friction and chest-knee coefficients are partly illegible or absent
#   in the OCR: each is marked ASSUMED below (docs/validation.md lists them).
title: CAMI A83-085 - elastic-plastic seat (validation variant)
description: >
  SOM-TA (DOT/FAA/CT-86/25) section 5 validation case: CAMI sled test A83-085, three
  50th-percentile Part 572 dummies with lap belts on the Simula-modified triple transport seat
  (26-node, 33-element FE model of SOM-TA Figure 43, inversion-tube EAs at 1,400 and 2,800 lb),
  16-point 9 g / 49 ft/s pulse, aisle-side floor pitched down 10 deg before the test.
units: english

occupants:
  # Initial position (SOM-TA Figure 43 card "-16 -16 7 -16 60 32 Y"): torso and upper arms
  # reclined 16 deg with the seat back (gamma1 = gamma2 = gamma4 = -16), head forward 7 deg
  # (gamma3), elbow alpha5 = 60 deg (reference 90), heels at X_H = 32 in.
  # Placement (computed for this model, not in the source): the pelvis (lower-torso) ellipsoid
  # touches the back-cushion face and the hip spheres the unloaded pan-cushion face; the thighs
  # lie along the 5.3 deg pan; the lower legs lean 8 deg forward so the feet (radius 1.6 in) end
  # 0.2 in above the floor. With this seat's hip height the heels come to X = 27.5 in, not
  # SOM-TA's 32 in (a 2-D leg of its own geometry). Settling under 1 g then finds equilibrium.
  # Mid-planes: the seat-place centres y = -19.3, 0, 19.3 in (SOM-TA "-20?", 0, "20").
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
  - name: center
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
  - name: window
    model: somta-part572-50th-3d
    place: 3
    position:
      pelvis: [7.07, 19.3, 23.15]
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

seat: !include seats/cami-a83-085-seat-plastic.yaml

surfaces:
  # Seat pan and back of each place, carried by the FE seat nodes (SOM-TA per-occupant node sets,
  # ordered P1..P4 so that (P2 - P1) x (P3 - P2) points toward the occupant). The surfaces are the
  # rigid bases; the cushions are their zero-load thickness t0 = 2.40 in (both Figure 43 cushion
  # cards read 2.40).
  - {name: pan_aisle, kind: cushion, overhang: 3.0, seat_nodes: [7, 3, 1, 5], thickness: 2.40}
  - {name: pan_center, kind: cushion, overhang: 3.0, seat_nodes: [16, 7, 5, 14], thickness: 2.40}
  - {name: pan_window, kind: cushion, overhang: 3.0, seat_nodes: [25, 16, 14, 23], thickness: 2.40}
  - {name: back_aisle, kind: cushion, seat_nodes: [3, 7, 8, 4], thickness: 2.40}
  - {name: back_center, kind: cushion, seat_nodes: [7, 16, 17, 8], thickness: 2.40}
  - {name: back_window, kind: cushion, seat_nodes: [16, 25, 26, 17], thickness: 2.40}
  # Sled floor at the track plane z = 0, moving with the sled.
  - name: floor
    kind: floor
    corners: [[-10, -40, 0], [60, -40, 0], [60, 40, 0]]
  # No footrest: SOM-TA's footrest surface is optional and A83-085 describes none. An ASSUMED
  # aft-facing plate at x = 33 in (the row-ahead's baggage bar) was here with its corners in the
  # order that turned it forward, so it never touched the feet; turned to face them it held the
  # feet and the chests no longer reached the knees, SOM-TA's one kinematic fact (0.20 s;
  # docs/validation.md, section 1.2). The feet stand and slide on the floor.

contacts:
  # Seat pan cushion: SOM-TA eq. 40 F = A(e^(b d) - 1) with damping C = (C0/(A b)) A b e^(b d)
  # (eqs. 41-44), on the pelvis (hip spheres) and both thighs (SOM-TA FS1-FS3).
  # Figure 43 cushion cards "?70. 0.50 2.40 1.5" and "760. .0150 2.40 3.10", read one cushion a
  # card as (A lbf, b 1/in, t0 in, C0 lbf*s/in). ASSUMED: seat A = 170 lbf (the leading digit of
  # "?70" is illegible; 170 lets the cushion carry the occupant's 0.85 W with about 1.3 in of its
  # 2.4 in); back A = 760 lbf, b = 0.015 /in as printed (a soft, nearly linear back, 11.4 lbf/in).
  # Friction on the pan and floor only (SOM-TA 2.4.1), slip speed 12 in/s (SOM-TA's 1 ft/s);
  # ASSUMED coefficients 0.3 (cushion) and 0.5 (floor): not in the OCR.
  - name: pan_aisle
    bodies: [aisle.hip_left, aisle.hip_right, aisle.thigh_left, aisle.thigh_right]
    surface: pan_aisle
    law: &seat_cushion {type: exponential, A: 170, b: 0.50, C0: 1.5}
    friction: &cushion_friction {coefficient: 0.3, slip_speed: 12}
  - name: pan_center
    bodies: [center.hip_left, center.hip_right, center.thigh_left, center.thigh_right]
    surface: pan_center
    law: *seat_cushion
    friction: *cushion_friction
  - name: pan_window
    bodies: [window.hip_left, window.hip_right, window.thigh_left, window.thigh_right]
    surface: pan_window
    law: *seat_cushion
    friction: *cushion_friction
  # Back cushion (SOM-TA FB1, FB2): on the lower and upper torso.
  - name: back_aisle
    bodies: [aisle.lower_torso, aisle.upper_torso]
    surface: back_aisle
    law: &back_cushion {type: exponential, A: 760, b: 0.0150, C0: 3.10}
  - name: back_center
    bodies: [center.lower_torso, center.upper_torso]
    surface: back_center
    law: *back_cushion
  - name: back_window
    bodies: [window.lower_torso, window.upper_torso]
    surface: back_window
    law: *back_cushion
  # Floor and footrest at the foot spheres (SOM-TA FF1, FF2). ASSUMED law: a stiff linear spring
  # (2,000 lbf/in, damping 4 lbf*s/in, about 30 % of critical on a lower leg); SOM-TA's floor
  # coefficients are not in the OCR.
  - name: floor
    bodies: [aisle.foot_left, aisle.foot_right, center.foot_left, center.foot_right, window.foot_left, window.foot_right]
    surface: floor
    law: &floor_law {type: linear, stiffness: 2000, damping: 4}
    friction: {coefficient: 0.5, slip_speed: 12}
  # Chest-knee contact (SOM-TA 5.3: exponential law with a viscous damper; its coefficients are
  # not in the OCR). ASSUMED: A = 20 lbf, b = 1.5 /in (300 lbf at 1.7 in, 1,800 lbf at 3 in),
  # C0 = 2 lbf*s/in. The thighs are included so the chest cannot pass through them above the
  # knees. predict_impact records the time of first contact (SOM-TA: about 0.20 s).
  - name: chest_knee_aisle
    bodies: [aisle.upper_torso]
    other: [aisle.knee_left, aisle.knee_right, aisle.thigh_left, aisle.thigh_right]
    law: &chest_knee {type: exponential, A: 20, b: 1.5, C0: 2}
    predict_impact: true
  - name: chest_knee_center
    bodies: [center.upper_torso]
    other: [center.knee_left, center.knee_right, center.thigh_left, center.thigh_right]
    law: *chest_knee
    predict_impact: true
  - name: chest_knee_window
    bodies: [window.upper_torso]
    other: [window.knee_left, window.knee_right, window.thigh_left, window.thigh_right]
    law: *chest_knee
    predict_impact: true
  # Head-legs contact (not in SOM-TA, which has chest-knee only): a lap-belted occupant jackknifes
  # and the head reaches the knees and shins; without it the head passes through the legs and only
  # the neck stops it. ASSUMED: the chest-knee law (the knee flesh is the soft side).
  - name: head_legs_aisle
    bodies: [aisle.head]
    other: [aisle.knee_left, aisle.knee_right, aisle.thigh_left, aisle.thigh_right, aisle.lower_leg_left, aisle.lower_leg_right]
    law: *chest_knee
    predict_impact: true
  - name: head_legs_center
    bodies: [center.head]
    other: [center.knee_left, center.knee_right, center.thigh_left, center.thigh_right, center.lower_leg_left, center.lower_leg_right]
    law: *chest_knee
    predict_impact: true
  - name: head_legs_window
    bodies: [window.head]
    other: [window.knee_left, window.knee_right, window.thigh_left, window.thigh_right, window.lower_leg_left, window.lower_leg_right]
    law: *chest_knee
    predict_impact: true

belts:
  # Lap belts anchored to the seat: Figure 43 anchor cards at X = 5.5, Z = 13.75 in. Y: aisle
  # "-1?.0" and -11.4, centre "-F'" and 6.7, window 11.4 ("11.q") and 29. ASSUMED by symmetry:
  # aisle -29.0 (mirror of the window's 29). ASSUMED centre +-7.9 instead of the listing's 6.7:
  # the 3-D pelvis ellipsoid is 6.71 in wide each side, and an anchor laterally inside it gives
  # the lap belt no wrap (zero load, seen in the first coupled run); 7.9 in is the inboard anchors'
  # offset of the outer places (-11.4 + 19.3, 19.3 - 11.4). SOM-TA's 2-D occupant has no width.
  # Each anchor rides
  # the rear-tube node of the listing's lap-belt node pair (3, 7 / 7, 16 / 16, 25), so its load
  # goes to the seat. Webbing (high confidence): 550, 1300, 2250 lb at 0.0403, 0.1048, 0.1613
  # strain; slack 0 and 0.
  - name: lap_aisle
    occupant: aisle
    type: lap
    anchors:
      lap_right: {position: [5.5, -29.0, 13.75], attached_to: "node:3"}
      lap_left: {position: [5.5, -11.4, 13.75], attached_to: "node:7"}
    webbing: &cami_webbing
      loading: [[0, 0], [0.0403, 550], [0.1048, 1300], [0.1613, 2250]]
      slack: 0
  - name: lap_center
    occupant: center
    type: lap
    anchors:
      lap_right: {position: [5.5, -7.9, 13.75], attached_to: "node:7"}
      lap_left: {position: [5.5, 7.9, 13.75], attached_to: "node:16"}
    webbing: *cami_webbing
  - name: lap_window
    occupant: window
    type: lap
    anchors:
      lap_right: {position: [5.5, 11.4, 13.75], attached_to: "node:16"}
      lap_left: {position: [5.5, 29.0, 13.75], attached_to: "node:25"}
    webbing: *cami_webbing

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
  # SOM-TA's card "-0.3 .001 .0001 ...": final time 0.3 s, steps between 0.1 and 1 ms.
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
  # Figure 43 asks for 8 frames at 0, 0.04, ..., 0.24, 0.30 s (40 ms apart, not 10 ms; the
  # ".0005 .005" on the control card are step or print intervals). Snapshots here every 10 ms;
  # the contact sheet uses SOM-TA's frame times (figure 45).
  print_interval: 0.01
  strip_times: [0, 0.04, 0.08, 0.12, 0.16, 0.20, 0.24, 0.30]
  views:
    - {name: left, preset: left}
    - {name: right, preset: right}
    - {name: front, preset: front}
    - {name: oblique, preset: oblique, projection: perspective}

criteria:
  regulation: far25.562
