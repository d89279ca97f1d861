# Floquet stability of the 4-blade elastic hingeless rotor in forward flight (issue 18): the
# periodic orbit of cases/forward_flight_periodic.yaml (mu = 0.2, 24 m/s, shaft 2 deg
# forward, uniform momentum inflow, pitch-rate terms on, no trim), then the monodromy of the
# generalized-alpha map over that orbit (120 steps), its 4 least-damped modes.
# What it models: the 1924 state entries of the orbit are too many to form the monodromy
# densely (1924 columns through every step); the step transitions of the orbit's revolution
# are stored once and Krylov-Schur (SLEPc) applies them to one vector at a time.
# The blades' high modes (axial and higher bending, above 15/rev) are not resolved by 120
# steps per revolution: the scheme damps them numerically (multipliers up to 0.79) and they
# are set apart, counted on the terminal.
# What to expect: the orbit as in forward_flight_periodic.yaml; 4 set apart; the four coupled
# flap-lag modes at 1.85-1.87/rev (22.2-22.4 rad/s), damping ratios 1.9 % to 3.1 % (in hover,
# cases/hover_elastic_rotor.yaml: 1.87-1.89/rev, 0.9 % to 2.4 %): stable.
# Run:  colibri run cases/forward_flight_floquet.yaml
title: "Forward flight, mu = 0.2, 4-blade elastic rotor: Floquet modes of the periodic orbit"
analysis: floquet
omega: 12.0                # rad/s
periodic:
  steps_per_revolution: 120
floquet:
  modes: 4
rotor:
  blades: 4
  hub_radius: 0.0          # m
  collective_deg: 8.0
  blade: ../models/hover_blade_10m.yaml
aerodynamics:
  inflow: uniform
  pitch_rate: true
  root_cutout: 2.0         # m, from the shaft
  stations: 2
  air: {altitude: 0.0}
  flight: {forward_velocity: 24.0, shaft_tilt_deg: 2.0}   # m/s, deg forward
  sections:
    - {chord: 0.6, ac_offset: 0.0, airfoil: ../airfoils/naca0012.c81}
output:
  file: forward_flight_floquet.h5
