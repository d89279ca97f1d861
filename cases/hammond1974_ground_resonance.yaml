# Hammond (1974) ground resonance: 4 identical rigid blades hinged in lag on an anisotropic
# hub (different masses and dampers in x and y), after C. E. Hammond, "An application of
# Floquet theory to prediction of mechanical instability", J. AHS 19(4), 1974; values of
# ../shared/benchmarks/hammond1974_ground_resonance_params.csv (SI). The hub masses exclude
# the blades, whose mass moves with the hub on top.
# What it models: the blades in their rotating frames and the hub in the fixed frame,
# transformed into multiblade coordinates (collective, cyclic 1c/1s, differential), where
# identical blades on any hub give a time-invariant system (eigen.frame: multiblade, chosen
# by itself for an anisotropic hub); frequencies are those seen from the fixed frame.
# What to expect: with its dampers (lag 4067.5 N m s/rad, hub 51078.7 / 25539.3 N s/m)
# the rotor is stable at every speed of the sweep (least damped: the regressing lag mode
# near its coalescence with the hub modes); cases/hammond1974_ground_resonance_undamped.yaml
# has the two unstable bands without them. tests/verification_ground_resonance.cpp checks
# every root against an independent multiblade model written in the test.
# Run:  colibri run cases/hammond1974_ground_resonance.yaml
# Plot: /usr/bin/python3 postproc/coleman.py hammond1974_ground_resonance.h5
title: "Hammond (1974) ground resonance, anisotropic hub, with dampers"
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 40.0, points: 41}   # rad/s
rotor:
  blades: 4
  rigid_blade:
    hinge: lag
    hinge_offset: 0.3048     # m
    mass: 94.9               # kg
    first_moment: 289.1      # kg m, about the lag hinge
    second_moment: 1084.7    # kg m^2, about the lag hinge
    damper: 4067.5           # N m s/rad
  hub:
    mass: [8026.6, 3283.6]           # kg, x and y, without the blades
    stiffness: [1240481.8, 1240481.8]  # N/m
    damping: [51078.7, 25539.3]      # N s/m
eigen:
  modes: 8              # overdamped lag roots are real: one mode each
  frame: multiblade
output:
  file: hammond1974_ground_resonance.h5
