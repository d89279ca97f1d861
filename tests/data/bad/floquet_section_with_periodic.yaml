# Bad case: a 'floquet' section with an analysis that computes no Floquet modes.
# expect-line: 10
# expect-key: floquet
analysis: periodic
omega: 12.0
rotor:
  blades: 4
  collective_deg: 8.0
  blade: ../../../models/hover_blade_10m.yaml
floquet:
  modes: 6  # <- error
