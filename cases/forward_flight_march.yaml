# Forward flight of the 4-blade elastic rotor of cases/hover_elastic_rotor.yaml, marched
# in time: advance ratio mu = 0.1 (12 m/s at 12 rad/s x 10 m), shaft tilted 2 deg forward,
# linear inflow (v_0 from Glauert's momentum with the forward speed; the gradients kx, ky
# from the wake skew by Drees, at the current v_0).
# What it models: the blades see the 1/rev varying air velocity of forward flight (the
# advancing and retreating sides, reverse flow inboard on the retreating side); the march
# starts from the equilibrium frozen at azimuth 0 and settles into a periodic response.
# What to expect: thrust about 39 kN (more than the 30 kN of hover: the forward speed adds
# to the advancing side's dynamic pressure), strong 1/rev flapping (tip flap 1.2-2.2 m
# around the azimuth: no trim, the collective and cyclic are fixed, so the rotor is not in
# moment balance). Newton needs about 6 iterations per step here (1-3 in hover): without
# `aerodynamics.pitch_rate` the blade's torsion has no damping and the
# tip rattles in torsion under the strong flapping (see cases/forward_flight_periodic.yaml,
# where the pitch-rate terms damp it and the periodic orbit is found by shooting).
# Run:  colibri run cases/forward_flight_march.yaml
# Plot: /usr/bin/python3 postproc/time_history.py forward_flight_march.h5 --x revs
title: "Forward flight, mu = 0.1, 4-blade elastic rotor, time march"
analysis: march
speed:
  profile: constant
  omega: 12.0              # rad/s
march:
  t_end: 3.0               # s (5.7 revolutions)
  dt: 0.01                 # s
  rho_inf: 0.8
  start: equilibrium
  output_every: 2
rotor:
  blades: 4
  hub_radius: 0.0          # m
  collective_deg: 8.0
  blade: ../models/hover_blade_10m.yaml
aerodynamics:
  inflow: linear
  root_cutout: 2.0         # m, from the shaft
  stations: 2
  air: {altitude: 0.0}
  flight: {forward_velocity: 12.0, shaft_tilt_deg: 2.0}   # m/s, deg forward
  linear_inflow: {gradients: drees}
  sections:
    - {chord: 0.6, ac_offset: 0.0, airfoil: ../airfoils/naca0012.c81}
output:
  file: forward_flight_march.h5
