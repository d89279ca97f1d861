# A C81 table with a malformed number: exit status 2 (bad input) naming the table's file and
# line, for analysis fan_plot, never a failed point (exit 1).
analysis: fan_plot
sweep: {omega_range: {from: 10.0, to: 27.0, points: 3}}
rotor:
  blades: 4
  collective_deg: 8.0
  blade: ../../../models/hover_blade_10m.yaml
aerodynamics:
  inflow: uniform
  root_cutout: 2.0
  sections:
    - {chord: 0.6, airfoil: broken.c81}
