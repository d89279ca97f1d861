# Flap stability of rigid articulated blades against advance ratio, by Floquet analysis
# (issues 13 and 18): the rotor of cases/rigid_flap_hover_lock.yaml (3 blades, uniform rods
# of 25 kg and 5 m on flap hinges on the shaft, NACA 0012, 0.35 m chord, Lock number about
# 8) at zero collective, 30 rad/s, the inflow set through the freestream (lambda = 0.02, a
# 3 m/s climb), flying edgewise at mu = 0 to 1.4.
# What it models: at every advance ratio the periodic orbit by shooting (180 steps per
# revolution), then the monodromy of the integrator's map over a revolution, its Floquet
# multipliers and characteristic exponents (frequencies resolved by harmonic content); the
# change of stability bisected on mu.
# What to expect: the flap root of each blade (25.4 rad/s, damping ratio 0.53 in hover)
# keeps its decay rate (Re eta -16 to -18 1/s) while its frequency falls to 17.3 rad/s at
# mu = 0.8; from mu = 0.9 to 1.2 it is locked to 1/2 rev (15 rad/s: two negative real
# multipliers, decay rates splitting to -15 and -23 1/s), unlocks at 1.3 and locks to
# 1/rev at 1.4. Stable throughout: the table's stall and drag damp what a linear, drag-free
# airfoil leaves unstable from mu = 1.25 on (tests/verification_periodic.cpp checks that
# instability against an independent solution, RK4 on the flap equation). About 2 s.
# Run:  colibri run cases/rigid_flap_floquet_sweep.yaml --summary rigid_flap_floquet_sweep.json
# Plot: /usr/bin/python3 postproc/floquet.py rigid_flap_floquet_sweep.h5
title: "Rigid flapping blades: Floquet stability against advance ratio"
analysis: floquet_sweep
omega: 30.0                  # rad/s
sweep:
  parameter: aerodynamics.flight.advance_ratio
  range: {from: 0.0, to: 1.4, points: 15}
periodic:
  steps_per_revolution: 180
rotor:
  blades: 3
  collective_deg: 0.0
  rigid_blade:
    hinge: flap
    hinge_offset: 0.0        # m
    length: 5.0              # m, hinge to tip
    mass: 25.0               # kg
aerodynamics:
  inflow: none
  stations: 20               # Gauss points over the blade (rigid blades)
  air: {density: 1.225, speed_of_sound: 340.3}
  flight: {climb_velocity: 3.0}   # m/s: lambda = 0.02; the forward velocity is swept
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../airfoils/naca0012.c81}
output:
  file: rigid_flap_floquet_sweep.h5
