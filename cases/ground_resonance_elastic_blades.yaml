# Isotropic ground resonance with elastic blades on lag hinges (rotor issue: the hub with
# elastic blades). The rotor of cases/ground_resonance_isotropic.yaml (4 blades of 50 kg and
# 5 m from lag hinges 0.3 m off the shaft; hub of 1800 kg on 3.2e5 N/m springs, 2530 N s/m
# dampers; lag dampers 1000 N m s/rad) with each blade an elastic beam (4 finite-volume
# elements, stiff: EI = 1e9 N m^2, so that its elastic modes stay far above the band) on
# a lag hinge, the hub a node moving in the hub plane, all in the rotating frame
# (time-invariant for an isotropic hub).
# What to expect: the band where the regressing lag mode meets the hub mode, unstable from
# about 12.49 to 22.67 rad/s, its edges found by bisection; the rigid-blade model gives
# 12.4878631 and 22.6721144 rad/s (tests/verification_elastic_ground_resonance.cpp checks
# both cases, with and without dampers, against the independent multiblade model).
# Run:  colibri run cases/ground_resonance_elastic_blades.yaml
# Plot: /usr/bin/python3 postproc/coleman.py ground_resonance_elastic_blades.h5
title: "Isotropic ground resonance, elastic lag-hinged blades"
analysis: fan_plot
sweep:
  omega_range: {from: 1.0, to: 40.0, points: 14}   # rad/s
rotor:
  blades: 4
  hub_radius: 0.3                  # m: the lag hinge offset
  hub: {mass: 1800.0, stiffness: 3.2e5, damping: 2530.0}   # kg, N/m, N s/m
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
  file: ground_resonance_elastic_blades.h5
