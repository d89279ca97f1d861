# Bad case: aerodynamics on a rigid blade given by its mass moments only (no length).
# expect-line: 9
# expect-key: aerodynamics
analysis: eigen
omega: 30.0
rotor:
  blades: 3
  rigid_blade: {hinge: flap, hinge_offset: 0.0, mass: 25.0, first_moment: 62.5, second_moment: 208.4}
aerodynamics:
  inflow: uniform
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
