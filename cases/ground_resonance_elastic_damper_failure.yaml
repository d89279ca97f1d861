# A lag-damper failure in ground resonance, with elastic blades (rotor issue: individually
# modified blades). The rotor of cases/ground_resonance_elastic_blades.yaml with blade 2's
# lag damper inoperative (blade_changes). On an isotropic hub the rotating frame stays
# time-invariant with dissimilar blades, so the eigen analysis is right; on an anisotropic
# hub the case would be refused (periodic in every frame).
# What to expect: the unstable band moves to 12.88 to 22.95 rad/s (intact rotor: 12.49 to
# 22.67); with three dampers left the rotor is less damped where the band ends, and the
# blades no longer move as one cyclic pair;
# tests/verification_elastic_ground_resonance.cpp checks the roots against the rigid-blade
# route with the same failure (measured 2.5e-6) and this band against its band (1e-5).
# Run:  colibri run cases/ground_resonance_elastic_damper_failure.yaml
# Plot: /usr/bin/python3 postproc/coleman.py ground_resonance_elastic_damper_failure.h5
title: "Isotropic ground resonance, elastic lag-hinged blades, blade 2 lag damper inoperative"
analysis: fan_plot
sweep:
  omega_range: {from: 1.0, to: 40.0, points: 14}   # rad/s
rotor:
  blades: 4
  hub_radius: 0.3                  # m: the lag hinge offset
  hub: {mass: 1800.0, stiffness: 3.2e5, damping: 2530.0}   # kg, N/m, N s/m
  blade_changes:
    - {blade: 2, hinge: lag, damper: 0.0}   # the failed damper
  blade:
    length: 5.0                    # m, hinge to tip
    elements: 4
    hinges:
      - {type: lag, station: 0.0, damper: 1000.0}   # N m s/rad
    sections:
      - EA: 1.0e11                 # N (stiff: a rod)
        GA_lag: 1.0e11             # N
        GA_flap: 1.0e11            # N
        GJ: 1.0e8                  # N m^2
        EI_flap: 1.0e9             # N m^2
        EI_lag: 1.0e9              # N m^2
        mass: 10.0                 # kg/m: 50 kg per blade
        inertia_polar: 0.001       # kg m
eigen:
  modes: 8
output:
  file: ground_resonance_elastic_damper_failure.h5
