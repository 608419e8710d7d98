# A bulkhead-row passenger with an inflatable lap belt under 14 CFR 25.562(b)(2) Test 2 (the pulse
# of ../far25-562-test2/deck.yaml: 44 ft/s, 16 g, the seat yawed 10 deg; the floor is not warped -
# the seat here is rigid). Run it with and without the bag (enabled: false) and compare:
#   seatsim run samples/bulkhead-airbag-belt/deck.yaml -o out/bag
#   seatsim run samples/bulkhead-airbag-belt/deck.yaml -o out/nobag --set airbags.0.enabled=false
#   seatsim compare out/bag out/nobag -o out/bag-vs-nobag
# docs/airbag.md ("The bulkhead sample") gives the measured HIC of both.
# ASSUMED throughout (no test of this configuration is at hand): the occupant is the Hybrid III
# 50th (25.562 names the Hybrid II or an equivalent ATD; the FAA accepts the Hybrid III) on the
# hard seat of ../hybrid3-ford-sled-mid/deck.yaml (its planes, laws and lap belt, in S with the
# origin at the H-point); no shoulder belt (a passenger seat); the bulkhead, the bag and its
# inflator are described where they stand below.
title: Bulkhead row, inflatable lap belt, 14 CFR 25.562 Test 2
description: >
  Hybrid III 50th, lap-belted, facing a bulkhead 0.80 m ahead of the H-point, under the 25.562
  Test 2 pulse (16 g, 44 ft/s, 10 deg yaw); an airbag on the lap belt deploys upward and forward
  in front of the chest and head. HIC and head path with and without the bag.
units: SI
occupants:
  - name: passenger
    model: hybrid3-50th
    posture: initial
    position:
      pelvis: [0, 0, 0]
    seating: {method: none}
surfaces:
  - {name: floor, kind: floor, corners: [[0.024, 0.500, -0.254], [0.024, -0.500, -0.254], [0.770, -0.500, -0.254]]}
  - {name: seat_cushion, kind: cushion, corners: [[-0.096, 0.500, -0.125], [-0.096, -0.500, -0.125], [0.327, -0.500, -0.125]]}
  - {name: seat_back, kind: cushion, corners: [[-0.393, 0.500, 0.500], [-0.393, -0.500, 0.500], [-0.096, -0.500, -0.125]]}
  # ASSUMED: the bulkhead a flat wall 0.80 m ahead of the H-point (a bulkhead row's 32-35 in pitch
  # less the seat's depth behind the H-point), 1 m wide, from the floor to 1.2 m above the H-point,
  # facing aft: its normal (P2 - P1) x (P3 - P2) is -x, toward the passenger.
  - {name: bulkhead, kind: seat_in_front, corners: [[0.80, 0.500, -0.254], [0.80, -0.500, -0.254], [0.80, -0.500, 1.2]]}
contacts:
  - name: seat_cushion_lower_torso
    bodies: [passenger.lower_torso]
    surface: seat_cushion
    law: &seat_law
      type: tabulated
      loading: [[0.000, 0.0], [0.008, 490.0], [0.013, 1113.0], [0.018, 2225.0], [0.020, 4005.0]]
      unloading: [[0.000, 0.0], [0.013, 135.0], [0.023, 450.0], [0.028, 900.0]]
      hysteresis_slope: 825000
      damping: 770
    friction: &seat_friction {coefficient: 0.62, slip_speed: 0.3048}
  - name: seat_back_upper_torso
    bodies: [passenger.upper_torso, passenger.lower_torso]
    surface: seat_back
    law: *seat_law
    friction: *seat_friction
  - name: floor_feet
    bodies: [passenger.foot_left, passenger.foot_right, passenger.heel_left, passenger.heel_right]
    surface: floor
    law: &floor_law
      type: tabulated
      loading: [[0.000, 0.0], [0.050, 10000.0]]
      unloading: [[-0.100, 0.0], [0.000, 0.0], [0.050, 8000.0]]
      hysteresis_slope: 1500000
    friction: {coefficient: 1.00, slip_speed: 0.3048}
  # ASSUMED: a stiff bulkhead panel, linear 300 kN/m with 600 N s/m of damping: a honeycomb
  # partition behind a thin trim, stiffer than the head's own contact (the head's deflection is
  # then mostly the panel's); friction 0.5.
  - name: bulkhead_head
    bodies: [passenger.head, passenger.chin, passenger.upper_torso, passenger.knee_left, passenger.knee_right,
             passenger.lower_leg_left, passenger.lower_leg_right, passenger.foot_left, passenger.foot_right]
    surface: bulkhead
    law: {type: linear, stiffness: 300000, damping: 600}
    friction: {coefficient: 0.5, slip_speed: 0.3048}
  - name: chin_chest
    bodies: [passenger.chin]
    other: [passenger.upper_torso]
    law: {type: tabulated, loading: [[0.000, 0.0], [0.051, 2250.0]]}
    friction: {coefficient: 0.50, slip_speed: 0.3048}
belts:
  - name: lap
    occupant: passenger
    type: lap
    anchors:
      lap_left: {position: [-0.086, 0.267, -0.196]}
      lap_right: {position: [-0.086, -0.267, -0.196]}
    webbing:
      loading: [[0.000, 0.0], [0.077, 605.0], [0.102, 970.0], [0.128, 1660.0], [0.154, 2465.0],
                [0.179, 3805.0], [0.192, 4695.0], [0.200, 5563.0], [0.250, 11125.0]]
      unloading_slope: 1170000
airbags:
  # The inflatable lap belt (docs/airbag.md, "Mounts"): an ellipsoidal bag riding the middle of the
  # lap belt, its centre 0.25 m forward and 0.35 m up of the webbing in the belt's frame (x forward,
  # y along the belt, z up), so that the unfolded bag stands in front of the chest and the face.
  # ASSUMED sizes and gas (of the order of the inflatable lap belts in service, no data at hand):
  # semi-axes 0.18 x 0.25 x 0.30 m (57 L), a cold-gas inflator of 2.5 kg/s for 25 ms at 300 K,
  # fired 10 ms after the sled first reaches 5 g; two vents of 10 cm^2 that open at 20 kPa.
  - name: lap_bag
    shape: ellipsoid
    semi_axes: [0.18, 0.25, 0.30]
    center: [0.25, 0, 0.35]
    attached_to: belt:lap
    bodies: [passenger.head, passenger.chin, passenger.upper_torso, passenger.neck, passenger.shoulders,
             passenger.upper_arm_left, passenger.upper_arm_right]
    deploy: {acceleration: 49.0, delay: 0.010}
    inflator:
      mass_flow: [[0, 0], [0.002, 2.5], [0.025, 2.5], [0.028, 0]]
      temperature: [[0, 300], [0.028, 300]]
    vents:
      - {area: 1.0e-3, discharge: 0.65, open_pressure: 20000}
      - {area: 1.0e-3, discharge: 0.65, open_pressure: 20000}
pulse:
  standard: {name: far25.562-test2}
solver:
  t_end: 0.25
  integrator: rk4
  dt: 0.0002
output:
  print_interval: 0.01
  channel_interval: 0.0002
  views:
    - {name: side, preset: left, ride_on_sled: true}
    - {name: oblique, preset: oblique, ride_on_sled: true}
criteria:
  regulation: far25.562
