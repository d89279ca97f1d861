# Fan plot of a slender extensible blade in vacuum (issue 14: stability verdicts that know the
# discretization's error): a straight hingeless 10 m blade (the blade of
# tests/beam_cases.hpp, ten_metre_blade: m = 10 kg/m, EI_flap = 1e5, EI_lag = 4e5 N m^2) made
# extensible, EA = 2e7 N, so that EA L^2 / EI_lag = 5e3, with its centre of mass 5 cm ahead of
# the reference line; 20 elements.
# What it models: a conservative rotating structure (no air, no damper, no structural
# damping); Coriolis couples the lag bending with the blade's stretching, the centre of
# mass offset couples both with torsion and flap, so the modes are complex (whirling), and
# the finite-volume beam's slightly non-symmetric bending stiffness gives them a spurious
# real part of either sign.
# What to expect: at 50 rad/s first lag 0.2667/rev and first flap 1.021/rev; the tip
# stretches 0.435 m and lags 0.189 m (the offset centre of mass's centrifugal pull). Real
# parts of either sign up to 2.9e-3 1/s (damping ratios up to 7.9e-6 in size), each the
# spurious part the mesh makes (docs/formulation.md, "Spurious damping of the finite-volume
# beam": it falls as the element size squared) and within its discretization bound, so every
# point from 5 rad/s is "neutral within discretization error" and no boundary is reported,
# with eigen.neutral_damping_ratio left at 0. By rounding alone (the verdict before the
# bound) the blade was UNSTABLE from 15 rad/s on (a flap mode near 149.2 rad/s growing at
# 2.8e-6 1/s, damping ratio -1.9e-8) and a spurious boundary was bisected between 10 and 15
# rad/s. tests/verification_spurious_damping.cpp checks these numbers.
# Run:  colibri run cases/slender_extensible_blade_fan_plot.yaml
# Plot: /usr/bin/python3 postproc/fan_plot.py slender_extensible_blade_fan_plot.h5
title: "Slender extensible hingeless blade (EA L^2/EI_lag = 5e3), fan plot in vacuum"
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 50.0, points: 11}   # rad/s
rotor:
  blades: 1
  blade:
    length: 10.0             # m
    elements: 20
    root: clamped
    sections:
      - EA: 2.0e7            # N: EA L^2 / EI_lag = 5e3
        GA_lag: 1.0e9        # N
        GA_flap: 1.0e9       # N
        GJ: 1.0e5            # N m^2
        EI_flap: 1.0e5       # N m^2
        EI_lag: 4.0e5        # N m^2
        mass: 10.0           # kg/m
        cg: [0.05, 0.0]      # m: [lag, flap], 5 cm towards the leading edge
        inertia_polar: 0.02  # kg m
        inertia_flap: 0.01   # kg m
        inertia_lag: 0.01    # kg m
eigen:
  modes: 10
output:
  file: slender_extensible_blade_fan_plot.h5
