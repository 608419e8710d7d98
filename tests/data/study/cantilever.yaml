# The base deck of tests/study/: a 0.5 m cantilever of a general section (its second moment of area
# a deck value of its own, so that a study can vary E and I), fixed at its foot, a 10 N tip load
# along x ramped over 10 ms and held (as tests/data/samples/seat_only_cantilever_tip.yaml): the tip
# deflection is P·L³/3EI once the load is held.
title: Cantilever under a tip load (seat only)
units: SI
seat:
  type: fe
  name: tube cantilever
  materials:
    - {name: steel, E: 200 GPa, G: 76.923 GPa, density: 7850}
  sections:
    - {name: bar, shape: general, area: 3.487e-4, Iy: 5.994e-8, Iz: 5.994e-8, J: 1.199e-7, cy: 0.02, cz: 0.02}
  nodes:
    - {id: 1, position: [0, 0, 0]}
    - {id: 2, position: [0, 0, 0.125]}
    - {id: 3, position: [0, 0, 0.25]}
    - {id: 4, position: [0, 0, 0.375]}
    - {id: 5, position: [0, 0, 0.5], record: true}
    - {id: 6, position: [0.1, 0, 0.5]}
  elements:
    - {id: 1, nodes: [1, 2], section: bar, material: steel, reference_node: 6}
    - {id: 2, nodes: [2, 3], section: bar, material: steel, reference_node: 6}
    - {id: 3, nodes: [3, 4], section: bar, material: steel, reference_node: 6}
    - {id: 4, nodes: [4, 5], section: bar, material: steel, reference_node: 6}
  supports:
    - {node: 1}
    - {node: 6}  # the elements' orientation node only, connected to nothing
  loads:
    - {node: 5, direction: x, force: [[0, 0], [0.01, 10]]}
pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.02, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.005, channel_interval: 0.001}
criteria: {regulation: none}
