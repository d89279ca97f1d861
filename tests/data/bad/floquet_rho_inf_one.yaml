# Bad case: Floquet analysis with rho_inf = 1 (the scheme's parasitic multipliers would sit
# on the unit circle at -1, indistinguishable from neutral modes).
# expect-line: 9
# expect-key: periodic.rho_inf
analysis: floquet
omega: 30.0
periodic:
  steps_per_revolution: 180
  rho_inf: 1.0  # <- error
rotor:
  blades: 3
  collective_deg: 0.0
  rigid_blade: {length: 5.0, hinge: flap, mass: 25.0}
