# Wind-tunnel trim against advance ratio (issue 13): the rigid rotor of
# cases/rigid_rotor_trim.yaml (3 blades, uniform rods of 25 kg and 5 m on flap hinges on the
# shaft, NACA 0012, 0.35 m chord, 30 rad/s, shaft tilted 4 deg forward, Glauert's uniform
# momentum inflow) trimmed to 8 kN with no first-harmonic flapping at mu = 0 to 0.4.
# What it models: at every advance ratio the periodic orbit by Newton shooting (180 steps
# per revolution) and the controls by Newton on the targets, each point continued from the
# previous one's trim (one model for the sweep).
# What to expect: every point trimmed in 2 or 3 Newton iterations, about 1.5 s in all. The
# lateral cyclic theta1c grows from 0 to 1.9 deg with mu (against the coning's 1/rev tilt),
# the longitudinal theta1s forward (negative) to -5.6 deg at mu = 0.4 (-3.7 deg at 0.3);
# the collective falls from 6.56 deg in hover to 5.07 deg at mu = 0.15, then rises to
# 7.6 deg; the power shows the bucket of a rotor: 74.5 kW in hover, 50.6 kW at mu = 0.15
# (the induced power falls with the forward speed), 69.7 kW at mu = 0.4 (the profile power
# of the advancing blade; the shaft tilt takes no propulsive force here).
# tests/data/summaries/rigid_rotor_trim_sweep.json holds these numbers; the trim itself is
# checked against an independent solution in tests/verification_periodic.cpp.
# Run:  colibri run cases/rigid_rotor_trim_sweep.yaml --summary rigid_rotor_trim_sweep.json
# Plot: /usr/bin/python3 postproc/trim_sweep.py rigid_rotor_trim_sweep.h5
title: "Rigid flapping blades, wind-tunnel trim against advance ratio"
analysis: trim_sweep
omega: 30.0                  # rad/s
sweep:
  parameter: aerodynamics.flight.advance_ratio
  range: {from: 0.0, to: 0.4, points: 9}
periodic:
  steps_per_revolution: 180
  tolerance: 1.0e-11         # periodicity (scaled): the trim below resolves 1e-10
trim:
  thrust: 8000.0             # N, mean over the revolution
  tolerance: 1.0e-10
rotor:
  blades: 3
  collective_deg: 6.0        # the first point's starting guess
  rigid_blade:
    hinge: flap
    hinge_offset: 0.0        # m
    length: 5.0              # m, hinge to tip
    mass: 25.0               # kg
aerodynamics:
  inflow: uniform
  stations: 20               # Gauss points over the blade (rigid blades)
  air: {density: 1.225, speed_of_sound: 340.3}
  flight: {shaft_tilt_deg: 4.0}   # deg forward; the forward velocity is swept
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../airfoils/naca0012.c81}
output:
  file: rigid_rotor_trim_sweep.h5
