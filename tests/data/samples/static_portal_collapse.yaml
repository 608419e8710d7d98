# Seat-only static analysis to collapse (seat.static_collapse), checked against the plastic
# collapse load of hand calculation (tests/samples/static_collapse_test.cpp): a fixed-base portal
# frame, columns h = 2 m, beam span 3 m, solid 40 x 80 mm steel, elastic-perfectly plastic at
# 250 MPa, 8 elements a member, kept in its plane by supports on y, rx and rz. A horizontal force
# at the top of the left column is raised while that node is driven 0.15 m sideways (about 25x the
# first-yield sway). Sway mechanism, four hinges: H_c = 4 M_p / h, M_p = sigma_y b d^2 / 4 = 16 kN m,
# so H_c = 32 kN. Node 26 only orients the elements (element y = W y, so the frame bends about
# the section's strong axis, the 80 mm depth in the plane).
title: Portal frame pushed to collapse
units: SI
seat:
  type: fe
  name: portal frame
  materials:
    - {name: steel, E: 200 GPa, G: 76.923077 GPa, yield1: 250 MPa, tangent1: 0, density: 7850}
  sections:
    - {name: bar, shape: rect, width: 40 mm, depth: 80 mm}
  nodes:
    - {id: 1, position: [0, 0, 0]}
    - {id: 2, position: [0, 0, 0.25]}
    - {id: 3, position: [0, 0, 0.5]}
    - {id: 4, position: [0, 0, 0.75]}
    - {id: 5, position: [0, 0, 1]}
    - {id: 6, position: [0, 0, 1.25]}
    - {id: 7, position: [0, 0, 1.5]}
    - {id: 8, position: [0, 0, 1.75]}
    - {id: 9, position: [0, 0, 2]}
    - {id: 10, position: [0.375, 0, 2]}
    - {id: 11, position: [0.75, 0, 2]}
    - {id: 12, position: [1.125, 0, 2]}
    - {id: 13, position: [1.5, 0, 2]}
    - {id: 14, position: [1.875, 0, 2]}
    - {id: 15, position: [2.25, 0, 2]}
    - {id: 16, position: [2.625, 0, 2]}
    - {id: 17, position: [3, 0, 2]}
    - {id: 18, position: [3, 0, 1.75]}
    - {id: 19, position: [3, 0, 1.5]}
    - {id: 20, position: [3, 0, 1.25]}
    - {id: 21, position: [3, 0, 1]}
    - {id: 22, position: [3, 0, 0.75]}
    - {id: 23, position: [3, 0, 0.5]}
    - {id: 24, position: [3, 0, 0.25]}
    - {id: 25, position: [3, 0, 0]}
    - {id: 26, position: [1.5, 1000, 1.0]}
  elements:
    - {id: 1, nodes: [1, 2], section: bar, material: steel, reference_node: 26}
    - {id: 2, nodes: [2, 3], section: bar, material: steel, reference_node: 26}
    - {id: 3, nodes: [3, 4], section: bar, material: steel, reference_node: 26}
    - {id: 4, nodes: [4, 5], section: bar, material: steel, reference_node: 26}
    - {id: 5, nodes: [5, 6], section: bar, material: steel, reference_node: 26}
    - {id: 6, nodes: [6, 7], section: bar, material: steel, reference_node: 26}
    - {id: 7, nodes: [7, 8], section: bar, material: steel, reference_node: 26}
    - {id: 8, nodes: [8, 9], section: bar, material: steel, reference_node: 26}
    - {id: 9, nodes: [9, 10], section: bar, material: steel, reference_node: 26}
    - {id: 10, nodes: [10, 11], section: bar, material: steel, reference_node: 26}
    - {id: 11, nodes: [11, 12], section: bar, material: steel, reference_node: 26}
    - {id: 12, nodes: [12, 13], section: bar, material: steel, reference_node: 26}
    - {id: 13, nodes: [13, 14], section: bar, material: steel, reference_node: 26}
    - {id: 14, nodes: [14, 15], section: bar, material: steel, reference_node: 26}
    - {id: 15, nodes: [15, 16], section: bar, material: steel, reference_node: 26}
    - {id: 16, nodes: [16, 17], section: bar, material: steel, reference_node: 26}
    - {id: 17, nodes: [17, 18], section: bar, material: steel, reference_node: 26}
    - {id: 18, nodes: [18, 19], section: bar, material: steel, reference_node: 26}
    - {id: 19, nodes: [19, 20], section: bar, material: steel, reference_node: 26}
    - {id: 20, nodes: [20, 21], section: bar, material: steel, reference_node: 26}
    - {id: 21, nodes: [21, 22], section: bar, material: steel, reference_node: 26}
    - {id: 22, nodes: [22, 23], section: bar, material: steel, reference_node: 26}
    - {id: 23, nodes: [23, 24], section: bar, material: steel, reference_node: 26}
    - {id: 24, nodes: [24, 25], section: bar, material: steel, reference_node: 26}
  supports:
    - {node: 1}
    - {node: 25}
    - {node: 26}  # the orientation node, connected to nothing
    - {node: 2, fixed: "010101"}
    - {node: 3, fixed: "010101"}
    - {node: 4, fixed: "010101"}
    - {node: 5, fixed: "010101"}
    - {node: 6, fixed: "010101"}
    - {node: 7, fixed: "010101"}
    - {node: 8, fixed: "010101"}
    - {node: 9, fixed: "010101"}
    - {node: 10, fixed: "010101"}
    - {node: 11, fixed: "010101"}
    - {node: 12, fixed: "010101"}
    - {node: 13, fixed: "010101"}
    - {node: 14, fixed: "010101"}
    - {node: 15, fixed: "010101"}
    - {node: 16, fixed: "010101"}
    - {node: 17, fixed: "010101"}
    - {node: 18, fixed: "010101"}
    - {node: 19, fixed: "010101"}
    - {node: 20, fixed: "010101"}
    - {node: 21, fixed: "010101"}
    - {node: 22, fixed: "010101"}
    - {node: 23, fixed: "010101"}
    - {node: 24, fixed: "010101"}
  static_collapse:
    loads:
      - {node: 9, direction: x, force: 1 kN}
    node: 9
    direction: x
    to: 0.15
    steps: 60
pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.06, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.01, channel_interval: 0.001}
criteria: {regulation: none}
