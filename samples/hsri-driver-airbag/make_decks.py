#!/usr/bin/env python3
"""Writes deck.yaml (SI) and deck-english.yaml (in, lbf, psi, slinch) of the HSRI driver-airbag
sample from one table of SI values, so that the two decks are the same model to the last digit
(tests/airbag/wsu_airbag_run_test.cpp compares their channels to 1e-9). Run from anywhere:
python3 samples/hsri-driver-airbag/make_decks.py"""
import os

IN = 0.0254
LBF = 4.4482216152605
PSI = LBF / IN**2
SLINCH = LBF / IN  # lbf*s^2/in, the english mass

# Factor from SI to the english default of each quantity (sim/core/units.h).
TO_ENGLISH = {
    "length": 1 / IN, "area": 1 / IN**2, "force": 1 / LBF, "stress": 1 / PSI, "density": IN**3 / SLINCH,
    "mass_flow": 1 / SLINCH, "stiffness": IN / LBF, "velocity": 1 / IN, "acceleration": 1 / IN,
    "damping": IN / LBF, "one": 1.0, "time": 1.0,
}


def num(x, q, english):
    v = x * TO_ENGLISH[q] if english else x
    return repr(float(v)) if english else ("%.12g" % v)


def vec(v, q, e):
    return "[" + ", ".join(num(x, q, e) for x in v) + "]"


def table(rows, qx, qy, e):
    return "[" + ", ".join("[" + num(a, qx, e) + ", " + num(b, qy, e) + "]" for a, b in rows) + "]"


# --- the model, SI -------------------------------------------------------------------------
# Ford sled planes of samples/hybrid3-ford-sled-mid (MADYMO inertial space: x forward, y left, z up).
PLANES = {
    "foot_plane": ("footrest", [[0.770, 0.500, -0.254], [0.770, -0.500, -0.254], [0.952, -0.500, 0.065]]),
    "floor": ("floor", [[0.024, 0.500, -0.254], [0.024, -0.500, -0.254], [0.770, -0.500, -0.254]]),
    "seat_cushion": ("cushion", [[-0.096, 0.500, -0.125], [-0.096, -0.500, -0.125], [0.327, -0.500, -0.125]]),
    "seat_back": ("cushion", [[-0.393, 0.500, 0.500], [-0.393, -0.500, 0.500], [-0.096, -0.500, -0.125]]),
}
SEAT_LOADING = [(0.000, 0.0), (0.008, 490.0), (0.013, 1113.0), (0.018, 2225.0), (0.020, 4005.0)]
SEAT_UNLOADING = [(0.000, 0.0), (0.013, 135.0), (0.023, 450.0), (0.028, 900.0)]
FLOOR_LOADING = [(0.000, 0.0), (0.050, 10000.0)]
FLOOR_UNLOADING = [(-0.100, 0.0), (0.000, 0.0), (0.050, 8000.0)]
LAP_WEBBING = [(0.000, 0.0), (0.077, 605.0), (0.102, 970.0), (0.128, 1660.0), (0.154, 2465.0), (0.179, 3805.0),
               (0.192, 4695.0), (0.200, 5563.0), (0.250, 11125.0)]
PULSE_T = [0.000, 0.004, 0.006, 0.010, 0.013, 0.018, 0.023, 0.031, 0.034, 0.036, 0.040, 0.042, 0.045, 0.047, 0.049,
           0.052, 0.054, 0.080, 0.090, 0.095, 0.097, 0.103, 0.109, 0.115, 0.120, 0.125, 0.130, 0.141, 0.149, 0.152]
PULSE_A = [-0.0, -44.2, -29.4, -78.5, -117.7, -137.3, -166.8, -235.4, -235.4, -255.1, -260.0, -260.0, -269.8, -260.0,
           -260.0, -255.1, -255.1, -122.6, -49.0, 9.8, 24.5, -14.7, 14.7, 9.8, 4.9, 9.8, 2.5, 19.6, 2.5, 14.7]

# The bag: Table 1's quantities. The supplement gives no values (digest: "no numerical default
# or example values"); every one here is ASSUMED, chosen for a 1970s driver bag: about 55 l at
# 20 kPa after 25 ms of inflation, a 2 kN energy-absorbing column with 0.1 m of stroke. The
# membrane law has a stable branch only while P (pi A1 + H) < D4 = 2 B8 (beyond it the contacted
# bag's flat shrinks as it is pressed: a balloon past its pressure peak), hence the large R0.
BAG = [  # key, SI value, quantity
    ("center", [0.62, 0.0, 0.50], "length"),        # wheel hub, ahead of the chest (ASSUMED)
    ("gas_density", 1.2, "density"),                 # rho0: air
    ("initial_radius", 0.14, "length"),              # R0: R/R0 stays below 1.89, where P (pi A1 + H) < D4
    ("initial_pressure", 0.0, "stress"),             # P0
    ("membrane_thickness", 4e-4, "length"),          # h
    ("membrane_modulus", 1.13e7, "stress"),          # E: B8 = 2hE = 9 kN/m, 20 kPa at R = 0.235 m
    ("rebound_modulus", 2.26e7, "stress"),           # ECON: stiffer on the rebound
    ("inflation_start", 0.015, "time"),              # TBEG: sensor + squib
    ("inflation_end", 0.040, "time"),                # TIEG
    ("inflow", 3.0, "mass_flow"),                    # C
    ("torso_half_depth", 0.1, "length"),             # C_T: half the Hybrid III chest's depth
    ("bottomed_stiffness", 1e6, "stiffness"),        # k_B
    ("max_collapse", 0.10, "length"),                # CDMAX
    ("collapse_force", 2000.0, "force"),             # FMAX
    ("force_tolerance", 1.0, "force"),               # FOREPS
    ("vent_pressure", 5e3, "stress"),                # P_v
    ("vent_area", 2e-3, "area"),                     # A: two 36 mm holes
    ("discharge", 0.6, "one"),                       # B
    ("full_force_deflection", 0.01, "length"),       # delta_eff
]


def deck(e):
    units = "english" if e else "SI"
    L = lambda x: num(x, "length", e)
    out = []
    w = out.append
    w("# HSRI 3-D CVS supplement (UM-HSRI-77-20, 1977) §2: the Wayne State driver airbag - a spherical")
    w("# bag on a collapsing steering column - in front of a Hybrid III 50th with a lap belt on the Ford")
    w("# sled of samples/hybrid3-ford-sled-mid (27.5 g, 15.3 m/s). Written by make_decks.py (" + units + ");")
    w("# the bag's values are ASSUMED (the supplement gives none). Sled frame S: x forward, y left, z up.")
    w("title: HSRI driver airbag on a collapsing column, Hybrid III, 27.5 g (" + units + ")")
    w("description: >")
    w("  The Wayne State airbag of the HSRI supplement (driver: spherical bag, collapsing column) in front")
    w("  of an unbelted-torso Hybrid III 50th (lap belt only) on the Ford hard-seat sled, mid pulse.")
    w("units: " + units)
    w("environment: {gravity: %s}   # 1 g of the SI deck in both (english's default g is SOM-TA's 386.09 in/s^2)" %
      num(9.80665, "acceleration", e))
    w("occupants:")
    w("  - name: driver")
    w("    model: hybrid3-50th")
    w("    posture: initial")
    w("    position:")
    w("      pelvis: [0, 0, 0]")
    w("    seating: {method: none}")
    w("surfaces:")
    for name, (kind, corners) in PLANES.items():
        w("  - {name: %s, kind: %s, corners: [%s]}" % (name, kind, ", ".join(vec(c, "length", e) for c in corners)))
    seat_law = "{type: tabulated, loading: %s, unloading: %s, hysteresis_slope: %s%%s}" % (
        table(SEAT_LOADING, "length", "force", e), table(SEAT_UNLOADING, "length", "force", e),
        num(825000.0, "stiffness", e))
    floor_law = "{type: tabulated, loading: %s, unloading: %s, hysteresis_slope: %s}" % (
        table(FLOOR_LOADING, "length", "force", e), table(FLOOR_UNLOADING, "length", "force", e),
        num(1500000.0, "stiffness", e))
    seat_friction = "{coefficient: 0.62, slip_speed: %s}" % num(0.3048, "velocity", e)
    foot_friction = "{coefficient: 1.0, slip_speed: %s}" % num(0.3048, "velocity", e)
    w("contacts:")
    for name, body, surface, damped in [("seat_cushion_lower_torso", "lower_torso", "seat_cushion", True),
                                        ("seat_back_upper_torso", "upper_torso", "seat_back", False),
                                        ("seat_back_lower_torso", "lower_torso", "seat_back", False)]:
        law = seat_law % ((", damping: " + num(770.0, "damping", e)) if damped else "")
        w("  - {name: %s, bodies: [driver.%s], surface: %s, law: %s, friction: %s}" % (name, body, surface, law, seat_friction))
    w("  - {name: foot_plane_feet, bodies: [driver.foot_left, driver.foot_right, driver.heel_left, driver.heel_right],")
    w("     surface: foot_plane, law: %s, friction: %s}" % (floor_law, foot_friction))
    w("  - {name: floor_feet, bodies: [driver.foot_left, driver.foot_right], surface: floor, law: %s, friction: %s}" %
      (floor_law, foot_friction))
    w("belts:")
    w("  - name: lap")
    w("    occupant: driver")
    w("    type: lap")
    w("    anchors:")
    w("      lap_left: {position: %s}" % vec([-0.086, 0.305, -0.196], "length", e))
    w("      lap_right: {position: %s}" % vec([-0.086, -0.229, -0.229], "length", e))
    w("    webbing:")
    w("      loading: %s" % table(LAP_WEBBING, "one", "force", e))
    w("      unloading_slope: %s" % num(1170000.0, "force", e))
    w("wsu_airbags:")
    w("  - name: driver_bag")
    w("    variant: driver")
    w("    torso: driver.upper_torso              # X_T: the chest ellipsoid's centre")
    w("    bodies: [driver.upper_torso, driver.head]   # contact test and airbag plane: TNE = 2")
    for key, value, q in BAG:
        w("    %s: %s" % (key, vec(value, q, e) if isinstance(value, list) else num(value, q, e)))
    w("pulse:")
    w("  initial_velocity: [%s, 0, 0]" % num(15.3, "velocity", e))
    w("  acceleration:")
    w("    x:")
    w("      x: [" + ", ".join(num(t, "time", e) for t in PULSE_T) + "]")
    w("      y: [" + ", ".join(num(a, "acceleration", e) for a in PULSE_A) + "]")
    w("solver:")
    w("  t_end: 0.15")
    w("  integrator: rk4")
    w("  dt: 0.0002")
    w("output:")
    w("  print_interval: 0.005")
    w("  channel_interval: 0.0002")
    w("  views:")
    w("    - {name: side, preset: left, ride_on_sled: true}")
    w("criteria:")
    w("  regulation: fmvss208")
    return "\n".join(out) + "\n"


here = os.path.dirname(os.path.abspath(__file__))
for name, english in [("deck.yaml", False), ("deck-english.yaml", True)]:
    with open(os.path.join(here, name), "w") as f:
        f.write(deck(english))
