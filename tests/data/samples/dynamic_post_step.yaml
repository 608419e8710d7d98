# A dynamic seat (coupling: dynamic) in its simplest form: a 0.5 m steel tube post fixed at its
# foot, 20 kg at its top, a 100 N side load applied at t = 0 (over 10 us, a step for a 48 ms
# period). tests/samples/dynamic_seat_test.cpp: the top swings between 0 and twice its static
# deflection at the cantilever-with-tip-mass period.
title: Post with a tip mass, step load (dynamic seat)
units: SI
seat:
  type: fe
  name: tube post with a tip mass
  coupling: dynamic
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
    - {node: 6}  # the elements' orientation node only, connected to nothing
  loads:
    - {node: 5, direction: x, force: [[0, 0], [1.0e-5, 100]]}
pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.12, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.01, channel_interval: 1.0e-4}
criteria: {regulation: none}
