# Fan plot of a hingeless blade with a tip weight (rotor issue: rigid bodies): the 10 m
# blade of models/hover_blade_10m.yaml with a 20 kg rigid body at the tip
# (rotor.blade.masses: its centre of mass 5 cm ahead of the reference line, 0.2 kg m^2 of
# pitch inertia, 0.1 about the other axes), in vacuum.
# What it models: the body's inertia in the rotating frame (centrifugal, Coriolis) on the
# tip node; its centrifugal pull stiffens the blade, its mass lowers the frequencies, and
# its offset couples flap and torsion.
# What to expect: at 12 rad/s first flap 1.07/rev, first lag 1.44/rev, and the torsion mode
# (10.7/rev) coupled with the third flap mode through the offset (shares about 0.2/0.8).
# Coupled modes carry the finite-volume beam's spurious damping (O(h^2): about 1e-5 with 10
# elements, 2.7e-6 with these 20; docs/formulation.md, "Spurious damping of the
# finite-volume beam"), which the stability verdicts know: no boundary is reported, with
# default settings too (tests/verification_spurious_damping.cpp sweeps this blade to 50
# rad/s); eigen.neutral_damping_ratio takes +-1e-5 as neutral besides, the user's threshold.
# tests/verification_beam.cpp checks a tip mass against the cantilever frequency equation
# (within 1.6e-4).
# Run:  colibri run cases/tip_mass_fan_plot.yaml
# Plot: /usr/bin/python3 postproc/fan_plot.py tip_mass_fan_plot.h5
title: "Hingeless blade with a 20 kg tip weight, fan plot in vacuum"
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 14.0, points: 8}   # rad/s
rotor:
  blades: 1
  blade:
    length: 10.0             # m
    elements: 20
    root: clamped
    masses:
      - station: 10.0        # m: the tip node
        mass: 20.0           # kg
        offset: [0.0, 0.05, 0.0]     # m, section frame: 5 cm towards the leading edge
        inertia: [0.2, 0.1, 0.1]     # kg m^2 about its centre of mass: polar, flap, lag
    sections:
      - EA: 1.0e9            # N
        GA_lag: 1.0e9        # N
        GA_flap: 1.0e9       # N
        GJ: 1.0e5            # N m^2
        EI_flap: 1.0e5       # N m^2
        EI_lag: 4.0e6        # N m^2
        mass: 10.0           # kg/m
        inertia_polar: 0.1   # kg m
        inertia_flap: 0.005  # kg m
        inertia_lag: 0.095   # kg m
eigen:
  modes: 8
  neutral_damping_ratio: 1.0e-5   # the beam's spurious damping of coupled modes
output:
  file: tip_mass_fan_plot.h5
