# Swashplate cyclic pitch through the pitch bearings of elastic articulated blades in hover
# (rotor issue: hinges, pitch bearing, swashplate controls on elastic blades).
# What it models: the rotor of cases/rigid_flap_cyclic_march.yaml (3 blades of 5 m and
# 25 kg, flap hinge on the shaft, NACA 0012, 0.35 m chord, collective 6 deg, uniform
# momentum inflow, 30 rad/s, lateral cyclic theta_1c = 2 deg), now with elastic blades
# (models/articulated_blade_5m.yaml: 8 finite-volume beam elements, a flap hinge and a pitch
# bearing at the root, the pitch link 2e4 N m/rad towards the swashplate command) marched
# from the equilibrium without cyclic.
# What to expect: each blade flaps once per revolution about its coning, 90 deg behind the
# pitch, as the rigid blades do: over the last revolution the flap hinge angle has
# beta_1s close to theta_1c = 2 deg and beta_1c close to -theta_1s = 0 (exact in linear
# theory for a rigid blade hinged on the shaft); the blade's bending and the pitch link's
# give make the small rest (tests/verification_hinges.cpp compares it with the rigid rotor).
# Run:  colibri run cases/articulated_rotor_cyclic_march.yaml
# Plot: /usr/bin/python3 postproc/time_history.py articulated_rotor_cyclic_march.h5 --x revs
title: "Articulated elastic blades in hover with 2 deg lateral cyclic through the pitch links"
analysis: march
speed: {profile: constant, omega: 30.0}   # rad/s
march:
  t_end: 2.1                 # s, about 10 revolutions
  dt: 0.001                  # s, about 210 steps per revolution
  rho_inf: 0.8
  start: equilibrium
rotor:
  blades: 3
  collective_deg: 6.0
  cyclic_cos_deg: 2.0        # theta_1c
  cyclic_sin_deg: 0.0        # theta_1s
  blade: ../models/articulated_blade_5m.yaml
aerodynamics:
  inflow: uniform
  stations: 2
  air: {density: 1.225, speed_of_sound: 340.3}
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../airfoils/naca0012.c81}
output:
  file: articulated_rotor_cyclic_march.h5
