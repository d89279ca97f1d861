# Fan plot of a hingeless blade with a swept tip (rotor issue: sweep and droop): the 10 m
# blade of models/hover_blade_10m.yaml with its outer 2 m swept 20 deg aft
# (rotor.blade.kink), 20 elements, in vacuum.
# What it models: the reference line turns at the kink, both parts welded; the tip's
# centrifugal force, acting off the inboard line, bends the blade in-plane and twists it, so
# flap, lag and torsion couple.
# What to expect: first flap near 1.1/rev, first lag near 1.9/rev at 12 rad/s; a
# conservative rotating structure is neutral, and the roots' damping ratios stay below
# 3e-6 in size: the finite-volume beam is not variational (its stiffness is slightly
# non-symmetric), which leaves a spurious damping ratio that falls with the element size
# squared (1e-5 with 10 elements, 2.5e-6 with 20, 6e-7 with 40 on the second lag mode;
# tests/verification_hinges.cpp checks that order). The stability verdicts know that part
# (each mode's spurious share of Re s, docs/formulation.md): with default settings every
# point is neutral within discretization error and no boundary is reported (before they knew
# it, a spurious boundary near 0.06 rad/s; tests/verification_spurious_damping.cpp sweeps
# this blade to 50 rad/s). eigen.neutral_damping_ratio: 1e-5, the user's own threshold, is
# kept: damping ratios within +-1e-5 count as neutral too.
# Run:  colibri run cases/swept_tip_fan_plot.yaml
# Plot: /usr/bin/python3 postproc/fan_plot.py swept_tip_fan_plot.h5
title: "Hingeless blade with a 20 deg swept tip, fan plot in vacuum"
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 14.0, points: 8}   # rad/s
rotor:
  blades: 1
  blade:
    length: 10.0             # m
    elements: 20             # element boundaries every 0.5 m: the allowed kink stations
    root: clamped
    kink: {station: 8.0, sweep_deg: 20.0}   # m, deg: aft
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
  modes: 10
  neutral_damping_ratio: 1.0e-5   # the beam's spurious damping (above) is neutral
output:
  file: swept_tip_fan_plot.h5
