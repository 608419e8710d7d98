# A small test occupant (not a standard one): a pelvis with a torso on a ball joint and a head
# on a hinge. Used by the deck tests.
occupant:
  name: two-link-test
  description: Test occupant for the deck loader
  units: SI
  kind: dummy
  segments:
    - name: pelvis
      parent: ~
      mass: 20
      com: [0, 0, 0]
      inertia: [0.2, 0.15, 0.2]
      ellipsoids:
        - {name: pelvis, semi_axes: [0.12, 0.16, 0.1], region: pelvis}
    - name: torso
      parent: pelvis
      mass: 30
      com: [0, 0, 0.2]
      inertia: [0.8, 0.7, 0.4]
      joint:
        name: lumbar
        type: ball
        in_parent: [0, 0, 0.1]
        in_child: [0, 0, 0]
        resistance: {model: linear, stiffness: 200, damping: 5}
      ellipsoids:
        - {name: chest, center: [0, 0, 0.2], semi_axes: [0.12, 0.17, 0.2], region: torso}
    - name: head
      parent: torso
      weight: "10 lbf"
      com: [0, 0, 0.1]
      inertia: [0.02, 0.025, 0.015]
      joint:
        name: neck
        type: hinge
        axis: [0, 1, 0]
        in_parent: [0, 0, 0.45]
        in_child: [0, 0, 0]
      ellipsoids:
        - {name: head, center: [0, 0, 0.1], semi_axes: [0.1, 0.08, 0.11], region: head}
  accelerometers:
    - {name: head, segment: head, point: [0, 0, 0.1]}
    - {name: chest, segment: torso, point: [0, 0, 0.2]}
