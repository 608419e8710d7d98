# Seat-only analysis with applied nodal loads: a 0.5 m steel tube post fixed at its foot, a
# horizontal force and a moment brought in at its top against the run's time
# (tests/samples/fe_cami_run_test.cpp: the foot's reactions follow the loads exactly).
title: Post under applied loads
units: SI
seat:
  type: fe
  name: tube post
  materials:
    - {name: steel, E: 200 GPa, yield1: 1000 MPa, tangent1: 2 GPa, density: 7850}
  sections:
    - {name: tube, shape: tube, diameter: 40 mm, thickness: 3 mm}
  nodes:
    - {id: 1, position: [0, 0, 0]}
    - {id: 2, position: [0, 0, 0.25]}
    - {id: 3, position: [0, 0, 0.5]}
    - {id: 4, position: [0.1, 0, 0.5]}
  elements:
    - {id: 1, nodes: [1, 2], section: tube, material: steel, reference_node: 4}
    - {id: 2, nodes: [2, 3], section: tube, material: steel, reference_node: 4}
  supports:
    - {node: 1}
    - {node: 4}  # the elements' orientation node only, connected to nothing
  loads:
    # 0 to 500 N over 10 ms, then held; 40 N*m about y from 10 ms to 20 ms.
    - {node: 3, direction: x, force: [[0, 0], [0.01, 500]]}
    - {node: 3, direction: y, moment: [[0.01, 0], [0.02, 40]]}
pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.02, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.005, channel_interval: 0.001}
criteria: {regulation: none}
