# Seat-only rupture (tests/samples/structure_rupture_test.cpp): node 2 between two collinear steel
# bars, 0.5 m each, fixed at nodes 1 and 3, pushed up by F = 40 kN x t / 10 ms. Each bar carries
# F/2 until the fitting of bar 1 at node 2 (allowable 9.1 kN, fitting factor 1) reaches it at
# F = 18.2 kN, t = 4.55 ms; the fitting breaks, and bar 2 alone carries F from then on, its
# support reaction doubling. The bars' material is elastic with allowables, so the members'
# margins are assessed, and the fitting's own margin fails.
title: Two-bar frame with a breaking fitting
units: SI
seat:
  type: fe
  name: two-bar frame
  materials:
    - name: steel
      E: 200 GPa
      density: 7850
      allowables: {yield: 1000 MPa, ultimate: 1200 MPa, elongation: 0.1, basis: test values}
  sections:
    - {name: tube, shape: tube, diameter: 30 mm, thickness: 3 mm}
  nodes:
    - {id: 1, position: [0, 0, 0]}
    - {id: 2, position: [0, 0, 0.5]}
    - {id: 3, position: [0, 0, 1.0]}
    - {id: 4, position: [0.1, 0, 0.5]}
  elements:
    - {id: 1, nodes: [1, 2], section: tube, material: steel, reference_node: 4,
       fitting_j: {allowable_load: 9.1 kN, breaks: true}}
    - {id: 2, nodes: [2, 3], section: tube, material: steel, reference_node: 4}
  supports:
    - {node: 1}
    - {node: 3}
    - {node: 4}  # the elements' orientation node only, connected to nothing
  loads:
    - {node: 2, direction: z, force: [[0, 0], [0.01, 40000]]}
pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.01, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.001, channel_interval: 1.0e-4}
criteria: {regulation: none}
