# Bad case: an airfoil table name longer than the file system allows (found by fuzzing: the
# file system's error escaped the reader).
# expect-line: 15
# expect-key: aerodynamics.sections[0].airfoil
analysis: equilibrium
omega: 12.0
rotor:
  blades: 4
  collective_deg: 8.0
  blade: ../../../models/hover_blade_10m.yaml
aerodynamics:
  inflow: uniform
  root_cutout: 2.0
  sections:
    - {chord: 0.6, airfoil: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa.c81}  # <- error
