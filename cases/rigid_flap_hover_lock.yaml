# Rigid articulated blades in hover (rotor issue): 3 blades, each a uniform rod of 25 kg and
# 5 m on a flap hinge on the shaft, NACA 0012 sections of 0.35 m chord, quasi-steady strip
# aerodynamics with uniform momentum inflow, collective 6 deg, 30 rad/s.
# What it models: the flap hinge angle of each blade as a generalized coordinate with its
# centrifugal stiffness (nu = 1 for a hinge on the shaft) and the blade's air loads along
# the span (aero/rigid_blade_aerodynamics.hpp); the inflow follows the thrust
# quasi-statically.
# What to expect: the Lock number gamma = rho a c R^4 / I_beta is about 8.2 with the table's
# lift slope near 0 deg (a ~ 6.4 /rad): the flap modes sit at 1/rev; the two cyclic ones
# (blades flapping out of phase) have a damping ratio of 0.53, gamma/16 and a little from the
# drag; the collective one 0.34, because the quasi-steady inflow takes up part of each thrust
# change. tests/verification_rigid_blade_aero.cpp checks the closed form gamma/16 exactly
# with a linear, drag-free airfoil for Lock numbers 2..16. Thrust about 7.1 kN, coning
# about 3.1 deg.
# Run:  colibri run cases/rigid_flap_hover_lock.yaml
title: "Rigid flapping blades in hover, Lock number about 8"
analysis: eigen
omega: 30.0                  # rad/s
rotor:
  blades: 3
  collective_deg: 6.0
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
eigen:
  modes: 6
output:
  file: rigid_flap_hover_lock.h5
