# Bad case: an inflow model rigid blades do not have (so far: none or uniform).
# expect-line: 10
# expect-key: aerodynamics.inflow
analysis: eigen
omega: 30.0
rotor:
  blades: 3
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: bemt
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
