# A relief-valve lag damper on an elastic blade's lag hinge, in time (rotor issue: nonlinear
# lag dampers). One stiff elastic blade (5 m, 50 kg, EI = 1e9 N m^2) on a lag hinge 0.3 m
# off the shaft at 18 rad/s (lag frequency 0.3/rev = 5.4 rad/s), its hydraulic damper
# 6000 N m s/rad up to the valve's knee at 0.02 rad/s and 300 N m s/rad beyond, driven by an
# in-plane tip force of 100 N varying as sin(3 t).
# What it models: the damper moment piecewise linear in the hinge rate (the joint's damper
# law, structure/damper_law.hpp), marched by the generalized-alpha scheme from the
# equilibrium at 18 rad/s.
# What to expect: the lag rate passes the knee within the first half second; the hinge
# angle swings to about 0.063 rad (a linear 6000 N m s/rad damper would hold it below 0.03).
# tests/verification_hinge_damper.cpp checks the angle against the rigid rod's equation
# (within 6e-5 of the peak).
# Run:  colibri run cases/elastic_lag_damper_relief_valve_march.yaml
# Plot: /usr/bin/python3 postproc/time_history.py elastic_lag_damper_relief_valve_march.h5
title: "Relief-valve lag damper on an elastic blade, harmonic in-plane tip force"
analysis: march
speed: {profile: constant, omega: 18.0}   # rad/s
march:
  t_end: 4.0                 # s
  dt: 0.002                  # s
  rho_inf: 0.9
rotor:
  blades: 1
  hub_radius: 0.3            # m: the lag hinge offset
  blade:
    length: 5.0              # m, hinge to tip
    elements: 4
    hinges:
      - type: lag
        station: 0.0
        damper: 6000.0             # N m s/rad, below the knee
        damper_law: piecewise_linear
        damper_knee_rate: 0.02     # rad/s
        damper_post_knee: 300.0    # N m s/rad, above the knee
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
    force: [0.0, 100.0, 0.0] # N, in-plane, towards the lead
    history: {type: harmonic, frequency: 3.0, phase_deg: -90.0}   # rad/s: sin(3 t)
output:
  file: elastic_lag_damper_relief_valve_march.h5
