# Thrust and power against climb speed for the 4-blade elastic rotor at 8 deg collective
# (cases/hover_elastic_rotor.yaml): the flight condition is an input of one built model, so
# the sweep reuses it at every climb speed; at each, the aeroelastic equilibrium, its
# performance and the modes about it (axial flight is time-invariant in the rotating frame).
# What to expect: at fixed collective the thrust falls as the climb lowers the angles of
# attack (30.3 kN in hover, 22.5 kN at 4 m/s, 12.0 kN at 8 m/s), and the shaft power, which
# includes the climb power V_c T, falls less (243 kW in hover, 169 kW at 8 m/s, of which
# V_c T is 96 kW); every point stable; one model built for the five points. Checked by
# tests/verification_hover_elastic.cpp.
# Run:  colibri run cases/hover_climb_sweep.yaml --summary hover_climb_sweep.json
# Plot: /usr/bin/python3 postproc/rotor_performance.py hover_climb_sweep.h5
title: "4-blade elastic rotor at 8 deg collective: thrust and power against climb speed"
analysis: parameter_sweep
omega: 12.0                # rad/s
sweep:
  parameter: aerodynamics.flight.climb_velocity
  range: {from: 0.0, to: 8.0, points: 5}   # m/s
rotor:
  blades: 4
  hub_radius: 0.0          # m
  collective_deg: 8.0
  blade: ../models/hover_blade_10m.yaml
aerodynamics:
  inflow: uniform
  root_cutout: 2.0         # m, from the shaft
  stations: 2
  air: {altitude: 0.0}
  sections:
    - {chord: 0.6, ac_offset: 0.0, airfoil: ../airfoils/naca0012.c81}
eigen:
  modes: 8
output:
  file: hover_climb_sweep.h5
