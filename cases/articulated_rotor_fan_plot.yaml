# Fan plot of an articulated elastic rotor (rotor issue: hinges on elastic blades).
# What it models: 4 blades of models/articulated_blade_10m.yaml (10 finite-volume beam
# elements each; flap and lag hinges 0.5 m from the shaft, a lag damper, a pitch bearing
# 1.5 m from the shaft with its pitch link) spun at Omega = 0..16 rad/s in vacuum; at each
# speed the equilibrium, then the modes of the constrained system (joint constraints
# eliminated, docs/formulation.md "Joints and blade hinges").
# What to expect: the rigid flapping mode near the closed form of a rigid blade hinged at
# e = 0.5 m (nu_beta^2 = 1 + 3e/(2L) = 1.075: 1.037/rev) and the rigid lag mode near
# nu_zeta^2 = 3e/(2L) = 0.075 (0.27/rev), damped by the lag damper (damping ratio falling
# with speed); the elastic flap, lag and torsion modes above, torsion lowered by the pitch
# link's give. Stable at every speed.
# Run:  colibri run cases/articulated_rotor_fan_plot.yaml
# Plot: /usr/bin/python3 postproc/fan_plot.py articulated_rotor_fan_plot.h5
title: "Articulated elastic rotor, 4 blades, fan plot"
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 16.0, points: 9}   # rad/s
rotor:
  blades: 4
  hub_radius: 0.5          # m: the hinge offset
  blade: ../models/articulated_blade_10m.yaml
eigen:
  modes: 12
output:
  file: articulated_rotor_fan_plot.h5
