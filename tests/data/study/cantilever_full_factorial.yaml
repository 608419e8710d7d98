# tests/study/: the cantilever's tip deflection over a 3 x 3 full factorial of E and I (±5 %),
# against P·L³/3EI at every point; a quadratic surface in E and I fits it with R² > 0.999.
title: Cantilever tip deflection against E and I
base: cantilever.yaml
factors:
  - {key: seat.materials.0.E, name: E, levels: [190 GPa, 200 GPa, 210 GPa]}
  - {key: seat.sections.0.Iz, name: I, levels: [5.7e-8, 6.0e-8, 6.3e-8]}
design: {type: full_factorial}
responses:
  - {name: tip, channel: seat.node.n5.displacement.x, measure: final}
  - {name: steps, summary: /run/steps}
