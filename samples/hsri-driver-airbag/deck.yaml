# HSRI 3-D CVS supplement (UM-HSRI-77-20, 1977) §2: the Wayne State driver airbag - a spherical
# bag on a collapsing steering column - in front of a Hybrid III 50th with a lap belt on the Ford
# sled of samples/hybrid3-ford-sled-mid (27.5 g, 15.3 m/s). Written by make_decks.py (SI);
# the bag's values are ASSUMED (the supplement gives none). Sled frame S: x forward, y left, z up.
title: HSRI driver airbag on a collapsing column, Hybrid III, 27.5 g (SI)
description: >
  The Wayne State airbag of the HSRI supplement (driver: spherical bag, collapsing column) in front
  of an unbelted-torso Hybrid III 50th (lap belt only) on the Ford hard-seat sled, mid pulse.
units: SI
environment: {gravity: 9.80665}   # 1 g of the SI deck in both (english's default g is SOM-TA's 386.09 in/s^2)
occupants:
  - name: driver
    model: hybrid3-50th
    posture: initial
    position:
      pelvis: [0, 0, 0]
    seating: {method: none}
surfaces:
  - {name: foot_plane, kind: footrest, corners: [[0.77, 0.5, -0.254], [0.77, -0.5, -0.254], [0.952, -0.5, 0.065]]}
  - {name: floor, kind: floor, corners: [[0.024, 0.5, -0.254], [0.024, -0.5, -0.254], [0.77, -0.5, -0.254]]}
  - {name: seat_cushion, kind: cushion, corners: [[-0.096, 0.5, -0.125], [-0.096, -0.5, -0.125], [0.327, -0.5, -0.125]]}
  - {name: seat_back, kind: cushion, corners: [[-0.393, 0.5, 0.5], [-0.393, -0.5, 0.5], [-0.096, -0.5, -0.125]]}
contacts:
  - {name: seat_cushion_lower_torso, bodies: [driver.lower_torso], surface: seat_cushion, law: {type: tabulated, loading: [[0, 0], [0.008, 490], [0.013, 1113], [0.018, 2225], [0.02, 4005]], unloading: [[0, 0], [0.013, 135], [0.023, 450], [0.028, 900]], hysteresis_slope: 825000, damping: 770}, friction: {coefficient: 0.62, slip_speed: 0.3048}}
  - {name: seat_back_upper_torso, bodies: [driver.upper_torso], surface: seat_back, law: {type: tabulated, loading: [[0, 0], [0.008, 490], [0.013, 1113], [0.018, 2225], [0.02, 4005]], unloading: [[0, 0], [0.013, 135], [0.023, 450], [0.028, 900]], hysteresis_slope: 825000}, friction: {coefficient: 0.62, slip_speed: 0.3048}}
  - {name: seat_back_lower_torso, bodies: [driver.lower_torso], surface: seat_back, law: {type: tabulated, loading: [[0, 0], [0.008, 490], [0.013, 1113], [0.018, 2225], [0.02, 4005]], unloading: [[0, 0], [0.013, 135], [0.023, 450], [0.028, 900]], hysteresis_slope: 825000}, friction: {coefficient: 0.62, slip_speed: 0.3048}}
  - {name: foot_plane_feet, bodies: [driver.foot_left, driver.foot_right, driver.heel_left, driver.heel_right],
     surface: foot_plane, law: {type: tabulated, loading: [[0, 0], [0.05, 10000]], unloading: [[-0.1, 0], [0, 0], [0.05, 8000]], hysteresis_slope: 1500000}, friction: {coefficient: 1.0, slip_speed: 0.3048}}
  - {name: floor_feet, bodies: [driver.foot_left, driver.foot_right], surface: floor, law: {type: tabulated, loading: [[0, 0], [0.05, 10000]], unloading: [[-0.1, 0], [0, 0], [0.05, 8000]], hysteresis_slope: 1500000}, friction: {coefficient: 1.0, slip_speed: 0.3048}}
belts:
  - name: lap
    occupant: driver
    type: lap
    anchors:
      lap_left: {position: [-0.086, 0.305, -0.196]}
      lap_right: {position: [-0.086, -0.229, -0.229]}
    webbing:
      loading: [[0, 0], [0.077, 605], [0.102, 970], [0.128, 1660], [0.154, 2465], [0.179, 3805], [0.192, 4695], [0.2, 5563], [0.25, 11125]]
      unloading_slope: 1170000
wsu_airbags:
  - name: driver_bag
    variant: driver
    torso: driver.upper_torso              # X_T: the chest ellipsoid's centre
    bodies: [driver.upper_torso, driver.head]   # contact test and airbag plane: TNE = 2
    center: [0.62, 0, 0.5]
    gas_density: 1.2
    initial_radius: 0.14
    initial_pressure: 0
    membrane_thickness: 0.0004
    membrane_modulus: 11300000
    rebound_modulus: 22600000
    inflation_start: 0.015
    inflation_end: 0.04
    inflow: 3
    torso_half_depth: 0.1
    bottomed_stiffness: 1000000
    max_collapse: 0.1
    collapse_force: 2000
    force_tolerance: 1
    vent_pressure: 5000
    vent_area: 0.002
    discharge: 0.6
    full_force_deflection: 0.01
pulse:
  initial_velocity: [15.3, 0, 0]
  acceleration:
    x:
      x: [0, 0.004, 0.006, 0.01, 0.013, 0.018, 0.023, 0.031, 0.034, 0.036, 0.04, 0.042, 0.045, 0.047, 0.049, 0.052, 0.054, 0.08, 0.09, 0.095, 0.097, 0.103, 0.109, 0.115, 0.12, 0.125, 0.13, 0.141, 0.149, 0.152]
      y: [-0, -44.2, -29.4, -78.5, -117.7, -137.3, -166.8, -235.4, -235.4, -255.1, -260, -260, -269.8, -260, -260, -255.1, -255.1, -122.6, -49, 9.8, 24.5, -14.7, 14.7, 9.8, 4.9, 9.8, 2.5, 19.6, 2.5, 14.7]
solver:
  t_end: 0.15
  integrator: rk4
  dt: 0.0002
output:
  print_interval: 0.005
  channel_interval: 0.0002
  views:
    - {name: side, preset: left, ride_on_sled: true}
criteria:
  regulation: fmvss208
