# A dynamic seat starts at rest in equilibrium with its own weight: a horizontal 0.5 m steel tube
# cantilever with 5 kg at its tip, no loads, no pulse. tests/samples/dynamic_seat_test.cpp: the
# tip sits at its static sag from t = 0 and does not swing.
title: Cantilever under its weight (dynamic seat)
units: SI
seat:
  type: fe
  name: horizontal tube cantilever
  coupling: dynamic
  materials:
    - {name: steel, E: 200 GPa, G: 76.923 GPa, yield1: 1000 MPa, tangent1: 2 GPa, density: 7850}
  sections:
    - {name: tube, shape: tube, diameter: 40 mm, thickness: 3 mm}
  nodes:
    - {id: 1, position: [0, 0, 0.5]}
    - {id: 2, position: [0.25, 0, 0.5]}
    - {id: 3, position: [0.5, 0, 0.5], mass: 5, record: true}
    - {id: 4, position: [0, 0.1, 0.5]}
  elements:
    - {id: 1, nodes: [1, 2], section: tube, material: steel, reference_node: 4}
    - {id: 2, nodes: [2, 3], section: tube, material: steel, reference_node: 4}
  supports:
    - {node: 1}
    - {node: 4}
pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.1, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.01, channel_interval: 1.0e-4}
criteria: {regulation: none}
