# A flap hinge spring that stiffens past its knee, in time (rotor issue: nonlinear springs):
# one stiff elastic blade (5 m, 50 kg) on a flap hinge 0.3 m off the shaft at 3 rad/s, its
# spring 1e4 N m/rad up to 2 deg and 2e5 N m/rad beyond (an elastomeric flap stop), pushed
# by a tip force of 300 N up and down at 5 rad/s (near the flap frequency, 5.8 rad/s).
# What it models: the hinge moment piecewise linear in the flap angle (the joint's spring
# law, structure/piecewise_law.hpp), marched by the generalized-alpha scheme.
# What to expect: the flap angle swings past +-2 deg into the stop, to about +3.6 and
# -3.1 deg (with the linear spring alone, near resonance, to about 45 deg). The law's
# static branch is checked on a similar blade in tests/verification_hinges.cpp (3e-8 from
# the closed form). The law is symmetric about the reference angle (an asymmetric droop
# stop is not modelled).
# Run:  colibri run cases/flap_stop_march.yaml
# Plot: /usr/bin/python3 postproc/time_history.py flap_stop_march.h5
title: "Flap stop: a stiffening hinge spring on an elastic blade, harmonic tip force"
analysis: march
speed: {profile: constant, omega: 3.0}   # rad/s
march:
  t_end: 4.0                 # s
  dt: 0.002                  # s
  rho_inf: 0.9
rotor:
  blades: 1
  hub_radius: 0.3            # m: the flap hinge offset
  blade:
    length: 5.0              # m, hinge to tip
    elements: 4
    hinges:
      - type: flap
        station: 0.0
        spring: 1.0e4              # N m/rad, below the knee
        spring_law: piecewise_linear
        spring_knee_deg: 2.0       # deg
        spring_post_knee: 2.0e5    # N m/rad, beyond the knee (the stop)
    sections:
      - EA: 1.0e11           # N (stiff: a rod)
        GA_lag: 1.0e11       # N
        GA_flap: 1.0e11      # N
        GJ: 1.0e8            # N m^2
        EI_flap: 1.0e9       # N m^2
        EI_lag: 1.0e9        # N m^2
        mass: 10.0           # kg/m
        inertia_polar: 0.001 # kg m
loads:
  - r: 5.0                   # m: the tip
    force: [0.0, 0.0, 300.0] # N, up
    history: {type: harmonic, frequency: 5.0, phase_deg: -90.0}   # rad/s: sin(5 t)
output:
  file: flap_stop_march.h5
