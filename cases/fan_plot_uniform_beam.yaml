# Fan plot of the uniform rotating cantilever (validation case 1, DESIGN.md).
# What it models: one clamped uniform blade, 32 finite-volume beam elements, spun at
# Omega = 0..12 rad/s about the shaft; at each speed the centrifugally stiffened
# equilibrium is found by Newton (continuation from the previous point) and the modes of
# M s^2 + G s + K = 0 about it come from SLEPc.
# What to expect: flap 1-3 within 0.05 % of Wright et al. (1982) (Bir 2009 Table 3a,
# ../shared/benchmarks/rotating_beam_uniform_flap_wright1982.csv, copied to tests/data/),
# lag 1-2 within 0.1 % of omega_lag^2 = omega_flap^2 - Omega^2; the torsion check is tests/verification_beam.cpp.
# Run:  colibri run cases/fan_plot_uniform_beam.yaml
# Plot: /usr/bin/python3 postproc/fan_plot.py fan_plot_uniform_beam.h5 \
#         --reference tests/data/rotating_beam_uniform_flap_wright1982.csv
title: "Uniform rotating cantilever (Wright et al. 1982)"
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 12.0, points: 13}   # rad/s
rotor:
  blades: 1
  hub_radius: 0.0
  blade: ../models/uniform_beam_wright1982.yaml
eigen:
  modes: 8
output:
  file: fan_plot_uniform_beam.h5
