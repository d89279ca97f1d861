# Fan plot of a rotor on spherical bearings (rotor issue: the spherical joint): four 10 m
# elastic blades (those of models/articulated_blade_10m.yaml) each on a spherical bearing
# 0.5 m off the shaft, free in flap and lag, its pitch held by a pitch link of
# 5e4 N m/rad about the span axis; in vacuum, no lag damper (a spherical bearing has no lag
# axis for one: stack flap, lag and pitch hinges for that).
# What to expect: the rigid flapping mode near 1/rev (nu^2 = 1 + 3 e / 2 L: 1.04/rev), the
# rigid lagging mode at sqrt(3 e / 2 L) = 0.27/rev, each four times (one per blade: in
# vacuum the blades do not couple), the first elastic flap mode near 2.7/rev; the pitch mode,
# the link in series with the blade's torsion (GJ / L = 1e4 N m/rad), lies at 132 rad/s,
# above the 12 modes listed. About the undeflected equilibrium a spherical bearing
# linearizes as stacked flap, lag and pitch hinges at one point
# (tests/verification_hinges.cpp checks that on a stiff blade, within 1e-6).
# Run:  colibri run cases/spherical_bearing_fan_plot.yaml
# Plot: /usr/bin/python3 postproc/fan_plot.py spherical_bearing_fan_plot.h5
title: "Rotor on spherical bearings, 4 elastic blades, fan plot"
analysis: fan_plot
sweep:
  omega_range: {from: 2.0, to: 16.0, points: 8}   # rad/s
rotor:
  blades: 4
  hub_radius: 0.5          # m: the bearing's offset
  blade:
    length: 10.0           # m, from the bearing
    elements: 10
    hinges:
      - {type: spherical, station: 0.0, spring: 5.0e4}   # N m/rad: the pitch link
    sections:
      - EA: 1.0e9          # N
        GA_lag: 1.0e9      # N
        GA_flap: 1.0e9     # N
        GJ: 1.0e5          # N m^2
        EI_flap: 1.0e5     # N m^2
        EI_lag: 4.0e6      # N m^2
        mass: 10.0         # kg/m
        inertia_polar: 0.1     # kg m
        inertia_flap: 0.005    # kg m
        inertia_lag: 0.095     # kg m
eigen:
  modes: 12
output:
  file: spherical_bearing_fan_plot.h5
