# A dynamic seat on a decelerating sled: the post of dynamic_post_step.yaml (20 kg at its top) on
# a sled stopping at a 5 g half-sine over 0.3 s (six times the post's 48 ms period), mass-
# proportional damping c = 72 1/s (30 % of critical at the post's fundamental). Its masses lean
# forward as the d'Alembert load m·a of each says; a massless (quasi-static) seat would not move.
# tests/samples/dynamic_seat_test.cpp.
title: Post with a tip mass on a decelerating sled (dynamic seat)
units: SI
seat:
  type: fe
  name: tube post with a tip mass
  coupling: dynamic
  mass_damping: 72
  materials:
    - {name: steel, E: 200 GPa, G: 76.923 GPa, yield1: 1000 MPa, tangent1: 2 GPa, density: 7850}
  sections:
    - {name: tube, shape: tube, diameter: 40 mm, thickness: 3 mm}
  nodes:
    - {id: 1, position: [0, 0, 0]}
    - {id: 2, position: [0, 0, 0.125]}
    - {id: 3, position: [0, 0, 0.25]}
    - {id: 4, position: [0, 0, 0.375]}
    - {id: 5, position: [0, 0, 0.5], mass: 20, record: true}
    - {id: 6, position: [0.1, 0, 0.5]}
  elements:
    - {id: 1, nodes: [1, 2], section: tube, material: steel, reference_node: 6}
    - {id: 2, nodes: [2, 3], section: tube, material: steel, reference_node: 6}
    - {id: 3, nodes: [3, 4], section: tube, material: steel, reference_node: 6}
    - {id: 4, nodes: [4, 5], section: tube, material: steel, reference_node: 6}
  supports:
    - {node: 1}
    - {node: 6}
pulse:
  initial_velocity: [14.43, 0, 0]  # the 5 g half-sine's velocity change, 2/pi * 49.03 * 0.3 m/s
  acceleration:
    x: [[0.000, -0.0000], [0.005, -2.5662], [0.010, -5.1254], [0.015, -7.6705], [0.020, -10.1946], [0.025, -12.6907], [0.030, -15.1521], [0.035, -17.5719], [0.040, -19.9436], [0.045, -22.2606], [0.050, -24.5166], [0.055, -26.7054], [0.060, -28.8210], [0.065, -30.8576], [0.070, -32.8096], [0.075, -34.6717], [0.080, -36.4388], [0.085, -38.1060], [0.090, -39.6687], [0.095, -41.1227], [0.100, -42.4640], [0.105, -43.6889], [0.110, -44.7941], [0.115, -45.7765], [0.120, -46.6334], [0.125, -47.3625], [0.130, -47.9618], [0.135, -48.4296], [0.140, -48.7646], [0.145, -48.9661], [0.150, -49.0332], [0.155, -48.9661], [0.160, -48.7646], [0.165, -48.4296], [0.170, -47.9618], [0.175, -47.3625], [0.180, -46.6334], [0.185, -45.7765], [0.190, -44.7941], [0.195, -43.6889], [0.200, -42.4640], [0.205, -41.1227], [0.210, -39.6687], [0.215, -38.1060], [0.220, -36.4388], [0.225, -34.6717], [0.230, -32.8096], [0.235, -30.8576], [0.240, -28.8210], [0.245, -26.7054], [0.250, -24.5166], [0.255, -22.2606], [0.260, -19.9436], [0.265, -17.5719], [0.270, -15.1521], [0.275, -12.6907], [0.280, -10.1946], [0.285, -7.6705], [0.290, -5.1254], [0.295, -2.5662], [0.300, -0.0000], [0.4, 0]]
solver: {t_end: 0.2, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.01, channel_interval: 1.0e-3}
criteria: {regulation: none}
