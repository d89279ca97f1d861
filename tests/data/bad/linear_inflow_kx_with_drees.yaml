# Bad case: kx given while the gradients come from the wake skew (Drees).
# expect-line: 15
# expect-key: aerodynamics.linear_inflow.kx
analysis: equilibrium
omega: 12.0
rotor:
  blades: 4
  collective_deg: 8.0
  blade: ../../../models/hover_blade_10m.yaml
aerodynamics:
  inflow: linear
  flight: {forward_velocity: 12.0}
  linear_inflow:
    gradients: drees
    kx: 1.2  # <- error
  sections:
    - {chord: 0.6, airfoil: ../../../airfoils/naca0012.c81}
