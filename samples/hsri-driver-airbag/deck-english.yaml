# HSRI 3-D CVS supplement (UM-HSRI-77-20, 1977) §2: the Wayne State driver airbag - a spherical
# bag on a collapsing steering column - in front of a Hybrid III 50th with a lap belt on the Ford
# sled of samples/hybrid3-ford-sled-mid (27.5 g, 15.3 m/s). Written by make_decks.py (english);
# the bag's values are ASSUMED (the supplement gives none). Sled frame S: x forward, y left, z up.
title: HSRI driver airbag on a collapsing column, Hybrid III, 27.5 g (english)
description: >
  The Wayne State airbag of the HSRI supplement (driver: spherical bag, collapsing column) in front
  of an unbelted-torso Hybrid III 50th (lap belt only) on the Ford hard-seat sled, mid pulse.
units: english
environment: {gravity: 386.08858267716533}   # 1 g of the SI deck in both (english's default g is SOM-TA's 386.09 in/s^2)
occupants:
  - name: driver
    model: hybrid3-50th
    posture: initial
    position:
      pelvis: [0, 0, 0]
    seating: {method: none}
surfaces:
  - {name: foot_plane, kind: footrest, corners: [[30.314960629921263, 19.68503937007874, -10.0], [30.314960629921263, -19.68503937007874, -10.0], [37.48031496062992, -19.68503937007874, 2.5590551181102366]]}
  - {name: floor, kind: floor, corners: [[0.9448818897637796, 19.68503937007874, -10.0], [0.9448818897637796, -19.68503937007874, -10.0], [30.314960629921263, -19.68503937007874, -10.0]]}
  - {name: seat_cushion, kind: cushion, corners: [[-3.7795275590551185, 19.68503937007874, -4.921259842519685], [-3.7795275590551185, -19.68503937007874, -4.921259842519685], [12.874015748031496, -19.68503937007874, -4.921259842519685]]}
  - {name: seat_back, kind: cushion, corners: [[-15.47244094488189, 19.68503937007874, 19.68503937007874], [-15.47244094488189, -19.68503937007874, 19.68503937007874], [-3.7795275590551185, -19.68503937007874, -4.921259842519685]]}
contacts:
  - {name: seat_cushion_lower_torso, bodies: [driver.lower_torso], surface: seat_cushion, law: {type: tabulated, loading: [[0.0, 0.0], [0.31496062992125984, 110.15638211885815], [0.5118110236220472, 250.2123536699778], [0.7086614173228346, 500.1998983968559], [0.7874015748031497, 900.3598171143406]], unloading: [[0.0, 0.0], [0.5118110236220472, 30.349207318460916], [0.9055118110236221, 101.16402439486973], [1.1023622047244095, 202.32804878973946]], hysteresis_slope: 4710.871402654433, damping: 4.396813309144138}, friction: {coefficient: 0.62, slip_speed: 12.000000000000002}}
  - {name: seat_back_upper_torso, bodies: [driver.upper_torso], surface: seat_back, law: {type: tabulated, loading: [[0.0, 0.0], [0.31496062992125984, 110.15638211885815], [0.5118110236220472, 250.2123536699778], [0.7086614173228346, 500.1998983968559], [0.7874015748031497, 900.3598171143406]], unloading: [[0.0, 0.0], [0.5118110236220472, 30.349207318460916], [0.9055118110236221, 101.16402439486973], [1.1023622047244095, 202.32804878973946]], hysteresis_slope: 4710.871402654433}, friction: {coefficient: 0.62, slip_speed: 12.000000000000002}}
  - {name: seat_back_lower_torso, bodies: [driver.lower_torso], surface: seat_back, law: {type: tabulated, loading: [[0.0, 0.0], [0.31496062992125984, 110.15638211885815], [0.5118110236220472, 250.2123536699778], [0.7086614173228346, 500.1998983968559], [0.7874015748031497, 900.3598171143406]], unloading: [[0.0, 0.0], [0.5118110236220472, 30.349207318460916], [0.9055118110236221, 101.16402439486973], [1.1023622047244095, 202.32804878973946]], hysteresis_slope: 4710.871402654433}, friction: {coefficient: 0.62, slip_speed: 12.000000000000002}}
  - {name: foot_plane_feet, bodies: [driver.foot_left, driver.foot_right, driver.heel_left, driver.heel_right],
     surface: foot_plane, law: {type: tabulated, loading: [[0.0, 0.0], [1.968503937007874, 2248.089430997105]], unloading: [[-3.937007874015748, 0.0], [0.0, 0.0], [1.968503937007874, 1798.471544797684]], hysteresis_slope: 8565.22073209897}, friction: {coefficient: 1.0, slip_speed: 12.000000000000002}}
  - {name: floor_feet, bodies: [driver.foot_left, driver.foot_right], surface: floor, law: {type: tabulated, loading: [[0.0, 0.0], [1.968503937007874, 2248.089430997105]], unloading: [[-3.937007874015748, 0.0], [0.0, 0.0], [1.968503937007874, 1798.471544797684]], hysteresis_slope: 8565.22073209897}, friction: {coefficient: 1.0, slip_speed: 12.000000000000002}}
belts:
  - name: lap
    occupant: driver
    type: lap
    anchors:
      lap_left: {position: [-3.385826771653543, 12.007874015748031, -7.716535433070867]}
      lap_right: {position: [-3.385826771653543, -9.015748031496063, -9.015748031496063]}
    webbing:
      loading: [[0.0, 0.0], [0.077, 136.00941057532486], [0.102, 218.06467480671918], [0.128, 373.18284554551946], [0.154, 554.1540447407864], [0.179, 855.3980284943984], [0.192, 1055.4779878531408], [0.2, 1250.6121504636894], [0.25, 2500.9994919842793]]
      unloading_slope: 263026.46342666127
wsu_airbags:
  - name: driver_bag
    variant: driver
    torso: driver.upper_torso              # X_T: the chest ellipsoid's centre
    bodies: [driver.upper_torso, driver.head]   # contact test and airbag plane: TNE = 2
    center: [24.409448818897637, 0.0, 19.68503937007874]
    gas_density: 1.1228705624882613e-07
    initial_radius: 5.511811023622048
    initial_pressure: 0.0
    membrane_thickness: 0.015748031496062992
    membrane_modulus: 1638.9264363513644
    rebound_modulus: 3277.8528727027287
    inflation_start: 0.015
    inflation_end: 0.04
    inflow: 0.01713044146419794
    torso_half_depth: 3.937007874015748
    bottomed_stiffness: 5710.147154732646
    max_collapse: 3.937007874015748
    collapse_force: 449.617886199421
    force_tolerance: 0.2248089430997105
    vent_pressure: 0.7251886886510462
    vent_area: 3.1000062000124005
    discharge: 0.6
    full_force_deflection: 0.3937007874015748
pulse:
  initial_velocity: [602.3622047244095, 0, 0]
  acceleration:
    x:
      x: [0.0, 0.004, 0.006, 0.01, 0.013, 0.018, 0.023, 0.031, 0.034, 0.036, 0.04, 0.042, 0.045, 0.047, 0.049, 0.052, 0.054, 0.08, 0.09, 0.095, 0.097, 0.103, 0.109, 0.115, 0.12, 0.125, 0.13, 0.141, 0.149, 0.152]
      y: [-0.0, -1740.1574803149608, -1157.4803149606298, -3090.551181102362, -4633.858267716536, -5405.511811023623, -6566.929133858268, -9267.716535433072, -9267.716535433072, -10043.307086614173, -10236.220472440946, -10236.220472440946, -10622.047244094489, -10236.220472440946, -10236.220472440946, -10043.307086614173, -10043.307086614173, -4826.771653543307, -1929.1338582677165, 385.82677165354335, 964.5669291338583, -578.7401574803149, 578.7401574803149, 385.82677165354335, 192.91338582677167, 385.82677165354335, 98.4251968503937, 771.6535433070867, 98.4251968503937, 578.7401574803149]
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
