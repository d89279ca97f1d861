# The periodic orbit of the 4-blade elastic hingeless rotor in forward flight (issue 13):
# the rotor of cases/hover_elastic_rotor.yaml (blades of models/hover_blade_10m.yaml, 10
# elements each, chord 0.6 m, NACA 0012, root cut-out 2 m, 12 rad/s, collective 8 deg) at
# mu = 0.2 (24 m/s), shaft tilted 2 deg forward, uniform momentum inflow (Glauert, with
# the forward speed), the quasi-steady pitch-rate terms on (the aerodynamic damping of
# torsion), no cyclic.
# What it models: the steady periodic response by Newton shooting on the generalized-alpha
# map over one revolution (120 steps): the state of all 80 nodes and the inflow at azimuth 0
# is the unknown, the exact step transitions give the Jacobian. No trim: the rotor is not in
# moment balance and flaps strongly once per revolution.
# What to expect: 6 shooting iterations, 7 revolutions (2 with the step transitions),
# periodicity residual below 1e-9; mean thrust 44.2 kN, coning 9.97 deg, beta_1c -2.90 deg,
# beta_1s -2.54 deg (blade 1); on the hub, in the fixed frame, a mean rearward force of
# 2.88 kN (C_H 5.19e-4) and the torque 8.44 kN m, a 4/rev thrust of 265 N amplitude and no
# other harmonic (identical blades). All multipliers of the orbit are below 0.82 in magnitude:
# a march settles onto the same orbit (tests/verification_forward_flight.cpp). Without
# `pitch_rate` the torsion has no damping and the orbit is unstable (multipliers 1.045).
# Run:  colibri run cases/forward_flight_periodic.yaml
# Plot: /usr/bin/python3 postproc/periodic_orbit.py forward_flight_periodic.h5
title: "Forward flight, mu = 0.2, 4-blade elastic rotor: periodic orbit by shooting"
analysis: periodic
omega: 12.0                # rad/s
periodic:
  steps_per_revolution: 120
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
  file: forward_flight_periodic.h5
