# Bad case: Floquet analysis of elastic blades (not verified yet: refused, not reported).
# expect-line: 9
# expect-key: rotor.blade
analysis: floquet
omega: 12.0
rotor:
  blades: 4
  collective_deg: 8.0
  blade: ../../../models/hover_blade_10m.yaml  # <- error
