# The source's restraint (madymo-hybrid3.md §7) as seatsim multi-segment belts (`type: multi`).
# Use it in place of the deck's belts:   belts: !include belt-multi.yaml
# Belt system 1 (3 segments): retractor -> D-ring -> over the upper torso -> inboard tunnel anchor.
# Belt system 2 (2 segments): tunnel anchor -> over the lower torso -> outboard lap anchor.
# Differences from MADYMO 4.1 that the deck format imposes (docs/samples-hybrid3-tti.md):
#  * MADYMO ends segments at body points of the upper torso (0.175, 0.055, 0.212), (0.135, -0.075, -0.013)
#    and of the lower torso (0.050, -0.140, 0.050), (0.050, 0.170, 0.050) (element frames); seatsim's
#    path runs over the torso ellipsoids instead, so the ADD LEN values (-0.167, 0.057, 0, 0.101, 0.101 m;
#    initial lengths 0.513 / 0.630 / 0.473 / 0.429 / 0.416 m) have no direct key and are not reproduced.
#  * One webbing law per belt: system 1 uses the shoulder/lower-torso function 2 (the retractor part's
#    function 1 differs: 11200 N at 7.5 %); system 2 the lap function 1. Unloading: HYS 1.17e6 N/strain.
#  * One slip friction per belt: 0.18 (belt 2 at the D-ring; belt 3 has 0.16 over the chest).
- name: shoulder_system
  occupant: driver
  type: multi
  anchors:
    retractor: {position: [-0.665, 0.406, -0.039]}
    d_ring: {position: [-0.599, 0.252, 0.620]}
    tunnel: {position: [-0.086, -0.229, -0.229]}
  path: [retractor, d_ring, driver.upper_torso, tunnel]
  webbing:
    loading: [[0.000, 0.0], [0.020, 670.5], [0.095, 11792.5]]
    unloading_slope: 1170000
  slip_friction: 0.18
  retractor:
    at: retractor
    lock_time: 0.001
    # Film-spool effect (Ford): belt outlet [m] against force [N], inverted from the source's table.
    payout: {x: [0.0, 2000.0, 4561.0, 6341.0, 7342.0, 7676.0], y: [0.0, 0.025, 0.051, 0.064, 0.076, 0.089]}
- name: lap_system
  occupant: driver
  type: multi
  anchors:
    tunnel: {position: [-0.086, -0.229, -0.229]}
    outboard: {position: [-0.086, 0.305, -0.196]}
  path: [tunnel, driver.lower_torso, outboard]
  webbing:
    loading: [[0.000, 0.0], [0.077, 605.0], [0.102, 970.0], [0.128, 1660.0], [0.154, 2465.0],
              [0.179, 3805.0], [0.192, 4695.0], [0.200, 5563.0], [0.250, 11125.0]]
    unloading_slope: 1170000
  slip_friction: 0.0
