# Seat-only analysis: the CAMI A83-085 seat (elastic, as SOM-TA ran it) under the floor warp alone,
# no occupant, no pulse (tests/samples/fe_cami_run_test.cpp: the support reactions balance).
title: CAMI seat under the floor warp alone
units: english
seat: !include ../../../samples/seats/cami-a83-085-seat.yaml
pulse:
  initial_velocity: [0, 0, 0]
solver: {t_end: 0.002, integrator: rk4, dt: 1.0e-4}
output: {print_interval: 0.001}
criteria: {regulation: none}
