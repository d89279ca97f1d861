# Ground resonance in time with a nonlinear lag damper (rotor issue): the isotropic rotor of
# cases/ground_resonance_isotropic.yaml (4 lag-hinged rigid blades of 50 kg and 5 m, hinge
# offset 0.3 m, hub of 1800 kg on 3.2e5 N/m and 2530 N s/m) at 18 rad/s, inside its band,
# with hydraulic lag dampers whose relief valve opens at 0.02 rad/s: 6000 N m s/rad below,
# 300 N m s/rad above. The hub is pushed 1 cm aside at t = 0.
# What it models: the blades (rotating frame) and the hub marched in time by the
# generalized-alpha scheme, the damper moment piecewise linear in the lag rate.
# What to expect: linearized, the rotor is stable (6000 N m s/rad exceeds the 4662 that
# stabilize it at this speed, cases/ground_resonance_damper_sweep.yaml): a small push dies
# out. This push drives the lag rates past the valve's knee, where the damper is weak, and
# the hub motion grows (about 0.9 1/s): the classic large-disturbance ground resonance of a
# rotor with saturating dampers. tests/verification_rigid_march.cpp checks both sides.
# Run:  colibri run cases/ground_resonance_relief_valve_march.yaml
# Plot: /usr/bin/python3 postproc/time_history.py ground_resonance_relief_valve_march.h5
title: "Isotropic ground resonance at 18 rad/s, relief-valve lag dampers, hub pushed 1 cm"
analysis: march
speed: {profile: constant, omega: 18.0}   # rad/s
march:
  t_end: 3.0                 # s
  dt: 0.002                  # s
  rho_inf: 1.0               # no numerical dissipation
  initial:
    - {coordinate: hub.x, value: 0.01}     # m
rotor:
  blades: 4
  rigid_blade:
    hinge: lag
    hinge_offset: 0.3        # m
    length: 5.0              # m, hinge to tip
    mass: 50.0               # kg
    damper: 6000.0           # N m s/rad, below the knee
    damper_law: piecewise_linear
    damper_knee_rate: 0.02   # rad/s
    damper_post_knee: 300.0  # N m s/rad, above the knee
  hub:
    mass: 1800.0             # kg, without the blades
    stiffness: 3.2e5         # N/m
    damping: 2530.0          # N s/m
output:
  file: ground_resonance_relief_valve_march.h5
