# Bad case: cyclic pitch with an eigen analysis (periodic in every frame).
# expect-line: 7
# expect-key: rotor.cyclic_cos_deg
analysis: eigen
omega: 30.0
rotor:
  cyclic_cos_deg: 2.0
  blades: 3
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: uniform
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
