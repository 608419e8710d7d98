# Generated from ../hybrid3-ford-sled-mid/deck.yaml by scale_pulse.py; edit the mid deck.
# Hybrid III 50th on the Ford sled, low severity (23.5 g, 15.3 m/s; SYNTHETIC pulse): the MADYMO 3D 4.1 run
# "HYBRID III SITTING MID SEVERITY" (TNO 1988, Appendix A), madymo-hybrid3.md §5-§9.
# Sled frame S = MADYMO inertial space (x forward, y left, z up, origin at the H-point).
title: Hybrid III 50th, Ford sled, low severity (23.5 g, synthetic pulse)
description: >
  Hybrid III 50th (MADYMO 3D 15-segment database) on the Ford hard-seat sled with the source's
  seat cushion, seat back, floor and toe-board planes and their tabulated Ford characteristics.
  Pulse: SYNTHETIC - the low-severity test pulse (23.5 g peak) is only a curve in
  the source's Fig. 4; reconstructed by constant-dV scaling of the tabulated mid pulse
  (a(t) = s a_mid(s t), s = 23.5/27.5), madymo-hybrid3.md section 14 #15.
  Belt: the closest SOM-TA belts - a lap belt with the source's lap webbing and a left shoulder
  belt (D-ring on the left, to the inboard tunnel anchor) with the source's shoulder webbing, at
  the source's anchor positions, without the film-spool retractor. The source's 5-segment belt
  with retractor runs as type multi from belt-multi.yaml (docs/belts.md compares the two). The
  source has no knee bolster (no knee contact).
units: SI
occupants:
  - name: driver
    model: hybrid3-50th
    posture: initial        # the source's Fig. 5 initial position (each segment about y)
    position:
      pelvis: [0, 0, 0]     # H-point at the MADYMO origin
    seating: {method: none} # MADYMO starts at rest where placed; gaps <= 2.4 mm (§5.3)
surfaces:
  # Inertial (= sled) planes of §5.2, corners as printed; normal (P2-P1)x(P3-P2) toward the dummy.
  - {name: foot_plane, kind: footrest, corners: [[0.770, 0.500, -0.254], [0.770, -0.500, -0.254], [0.952, -0.500, 0.065]]}
  - {name: floor, kind: floor, corners: [[0.024, 0.500, -0.254], [0.024, -0.500, -0.254], [0.770, -0.500, -0.254]]}
  - {name: seat_cushion, kind: cushion, corners: [[-0.096, 0.500, -0.125], [-0.096, -0.500, -0.125], [0.327, -0.500, -0.125]]}
  - {name: seat_back, kind: cushion, corners: [[-0.393, 0.500, 0.500], [-0.393, -0.500, 0.500], [-0.096, -0.500, -0.125]]}
contacts:
  # §5.3 plane-ellipsoid pairs with the plane characteristics (CHO = 2): loading, unloading, HYS.
  - name: seat_cushion_lower_torso
    bodies: [driver.lower_torso]
    surface: seat_cushion
    law: &seat_law
      type: tabulated
      loading: [[0.000, 0.0], [0.008, 490.0], [0.013, 1113.0], [0.018, 2225.0], [0.020, 4005.0]]      # fn 2
      unloading: [[0.000, 0.0], [0.013, 135.0], [0.023, 450.0], [0.028, 900.0]]                      # fn 4
      hysteresis_slope: 825000
      damping: 770
    friction: &seat_friction {coefficient: 0.62, slip_speed: 0.3048}
  - name: seat_back_upper_torso
    bodies: [driver.upper_torso]
    surface: seat_back
    law: &seat_law_undamped
      type: tabulated
      loading: [[0.000, 0.0], [0.008, 490.0], [0.013, 1113.0], [0.018, 2225.0], [0.020, 4005.0]]
      unloading: [[0.000, 0.0], [0.013, 135.0], [0.023, 450.0], [0.028, 900.0]]
      hysteresis_slope: 825000
    friction: *seat_friction
  - name: seat_back_lower_torso
    bodies: [driver.lower_torso]
    surface: seat_back
    law: *seat_law_undamped
    friction: *seat_friction
  - name: foot_plane_feet
    bodies: [driver.foot_left, driver.foot_right, driver.heel_left, driver.heel_right]
    surface: foot_plane
    law: &floor_law
      type: tabulated
      loading: [[0.000, 0.0], [0.050, 10000.0]]                    # fn 1
      unloading: [[-0.100, 0.0], [0.000, 0.0], [0.050, 8000.0]]    # fn 3
      hysteresis_slope: 1500000
    friction: &foot_friction {coefficient: 1.00, slip_speed: 0.3048}
  - name: floor_feet
    bodies: [driver.foot_left, driver.foot_right]
    surface: floor
    law: *floor_law
    friction: *foot_friction
  # Ellipsoid-ellipsoid: chin against the chest, the chest's characteristic (fn 1, 44.1 kN/m).
  - name: chin_chest
    bodies: [driver.chin]
    other: [driver.upper_torso]
    law: {type: tabulated, loading: [[0.000, 0.0], [0.051, 2250.0]]}
    friction: {coefficient: 0.50, slip_speed: 0.3048}
belts:
  # Closest SOM-TA equivalent of the §7 belt (see belt-multi.yaml for the source's belt).
  - name: lap
    occupant: driver
    type: lap
    anchors:
      lap_left: {position: [-0.086, 0.305, -0.196]}    # outboard lap anchor (belt 5 point 2)
      lap_right: {position: [-0.086, -0.229, -0.229]}  # inboard tunnel anchor (belt 4 point 1)
    webbing:
      loading: [[0.000, 0.0], [0.077, 605.0], [0.102, 970.0], [0.128, 1660.0], [0.154, 2465.0],
                [0.179, 3805.0], [0.192, 4695.0], [0.200, 5563.0], [0.250, 11125.0]]   # lap fn 1
      unloading_slope: 1170000        # HYS, N per unit strain
      # Zero-load at t = 0 (snug): MADYMO's ADD LEN 0.101 m per lap segment is the webbing that wraps
      # the pelvis beyond its straight anchor-to-point segments (digest §7.4); seatsim wraps the belt
      # round the pelvis ellipsoid, so that length is already in the path (docs/samples-hybrid3-tti.md).
  - name: shoulder
    occupant: driver
    type: shoulder_left
    buckle_offset: 2.0                # past the end of this belt's lap path: the buckle is the tunnel anchor
    anchors:
      # A SOM-TA shoulder belt runs from its D-ring over the chest to the buckle on its own lap path.
      # Its lap part is a dummy: a 50 mm stub beside the tunnel anchor, clear of the body, never loaded
      # (1 m slack); the deck's lap belt above carries the lap load with the lap webbing.
      lap_left: {position: [-0.086, -0.179, -0.229]}
      lap_right: {position: [-0.086, -0.229, -0.229]}   # inboard tunnel anchor (belt 3 point 2)
      shoulder: {position: [-0.599, 0.252, 0.620]}      # D-ring (belt 1/2 junction), left of the occupant
    webbing:
      loading: [[0.000, 0.0], [0.020, 670.5], [0.095, 11792.5]]   # shoulder/lower-torso-part fn 2
      unloading_slope: 1170000
      slack: 1.0                      # acts on the stub only (SOM-TA slack is a lap-belt input)
pulse:
  initial_velocity: [15.3, 0, 0]      # test sled velocity; the relative motion does not depend on it
  acceleration:
    # SYNTHETIC: s * a_mid(s * t), s = 23.5/27.5 (constant dV; scale_pulse.py).
    x:
      x: [0.0000, 0.0047, 0.0070, 0.0117, 0.0152, 0.0211, 0.0269, 0.0363, 0.0398, 0.0421, 0.0468, 0.0491, 0.0527, 0.0550, 0.0573, 0.0609, 0.0632, 0.0936, 0.1053, 0.1112, 0.1135, 0.1205, 0.1276, 0.1346, 0.1404, 0.1463, 0.1521, 0.1650, 0.1744, 0.1779]
      y: [-0.0, -37.8, -25.1, -67.1, -100.6, -117.3, -142.5, -201.2, -201.2, -218.0, -222.2, -222.2, -230.6, -222.2, -222.2, -218.0, -218.0, -104.8, -41.9, 8.4, 20.9, -12.6, 12.6, 8.4, 4.2, 8.4, 2.1, 16.7, 2.1, 12.6]
solver:
  t_end: 0.15                         # END TIME of Appendix A
  integrator: rk4                     # fixed step: the belt wrap solves dominate the cost per evaluation
  dt: 0.0002                          # = channel_interval (steps land on samples); peaks within 0.1 % of 1e-4 s
output:
  print_interval: 0.005
  channel_interval: 0.0002            # 5 kHz
  views:
    - {name: side, preset: left, ride_on_sled: true}
    - {name: oblique, preset: oblique, ride_on_sled: true}
criteria:
  regulation: fmvss208
