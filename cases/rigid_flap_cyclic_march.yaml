# Swashplate cyclic pitch on rigid articulated blades in hover (rotor issue): the rotor of
# cases/rigid_flap_hover_lock.yaml (3 blades, uniform rods of 25 kg and 5 m on flap hinges
# on the shaft, NACA 0012, 0.35 m chord, collective 6 deg, uniform momentum inflow,
# 30 rad/s) given a lateral cyclic theta_1c = 2 deg, marched in time from its equilibrium.
# What it models: the blade pitch theta = theta_0 + theta_1c cos psi + theta_1s sin psi
# set by the blade's azimuth psi (from downstream), the flap hinge angles and the inflow
# marched by the generalized-alpha scheme (the cyclic makes the rotor periodic: no
# equilibrium or eigen analysis is right for it).
# What to expect: after a few revolutions each blade flaps once per revolution about its
# coning (3.12 deg), 90 deg behind the pitch: over the last revolution beta_1s = 2.007 deg
# (theta_1c = 2 deg) and beta_1c = 0.002 deg (-theta_1s = 0): exactly theta_1c and
# -theta_1s in linear theory with a hinge on the shaft (tests/verification_rigid_blade_aero
# .cpp checks it to 1e-3 with a linear airfoil); coning and drag make the small rest.
# Run:  colibri run cases/rigid_flap_cyclic_march.yaml
# Plot: /usr/bin/python3 postproc/time_history.py rigid_flap_cyclic_march.h5
title: "Rigid flapping blades in hover with 2 deg lateral cyclic"
analysis: march
speed: {profile: constant, omega: 30.0}   # rad/s
march:
  t_end: 2.1                 # s, about 10 revolutions
  dt: 0.0005                 # s, about 420 steps per revolution
  rho_inf: 0.9
rotor:
  blades: 3
  collective_deg: 6.0
  cyclic_cos_deg: 2.0        # theta_1c
  cyclic_sin_deg: 0.0        # theta_1s
  rigid_blade:
    hinge: flap
    hinge_offset: 0.0        # m
    length: 5.0              # m, hinge to tip
    mass: 25.0               # kg
aerodynamics:
  inflow: uniform
  stations: 20               # Gauss points over the blade (rigid blades)
  air: {density: 1.225, speed_of_sound: 340.3}
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../airfoils/naca0012.c81}
output:
  file: rigid_flap_cyclic_march.h5
