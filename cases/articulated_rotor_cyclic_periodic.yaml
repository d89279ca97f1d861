# The periodic orbit of elastic articulated blades under cyclic pitch (issue 13): 3 blades of
# models/articulated_blade_5m_coarse.yaml (flap hinge and pitch bearing with a pitch link
# of 2e4 N m/rad at 0.3 m from the shaft, 2 elements each), 30 rad/s, collective 6 deg, lateral
# cyclic theta_1c = 2 deg, uniform momentum inflow, hover.
# What it models: the rotor is periodic in the rotating frame (the pitch changes with the
# azimuth through the pitch links); its steady state by Newton shooting on the
# generalized-alpha map over one revolution (120 steps), the nodes' positions and
# orientations, rates and accelerations the unknowns.
# What to expect: 7 shooting iterations, 8 revolutions (2 with the step transitions), about
# 2 s; the tip-path plane tilts 90 deg after the pitch: beta_1s = 2.02 deg for theta_1c =
# 2 deg, beta_1c = 0.17 deg, coning 2.99 deg; thrust 7.83 kN. A time march from the
# equilibrium approaches the same orbit slowly: within 5.4e-5 of the flap amplitude after
# 40 revolutions (tests/verification_periodic.cpp).
# Run:  colibri run cases/articulated_rotor_cyclic_periodic.yaml
# Plot: /usr/bin/python3 postproc/periodic_orbit.py articulated_rotor_cyclic_periodic.h5
title: "Elastic articulated blades with 2 deg lateral cyclic: periodic orbit by shooting"
analysis: periodic
omega: 30.0                  # rad/s
periodic:
  steps_per_revolution: 120
rotor:
  blades: 3
  hub_radius: 0.3            # m: the flap hinge's distance from the shaft
  collective_deg: 6.0
  cyclic_cos_deg: 2.0        # theta_1c
  blade: ../models/articulated_blade_5m_coarse.yaml
aerodynamics:
  inflow: uniform
  stations: 2
  air: {density: 1.225, speed_of_sound: 340.3}
  sections:
    - {chord: 0.3, airfoil: ../airfoils/naca0012.c81}
output:
  file: articulated_rotor_cyclic_periodic.h5
