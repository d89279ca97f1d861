# Bad case: an eigen analysis in forward flight (periodic: needs Floquet analysis).
# expect-line: 14
# expect-key: aerodynamics.flight.forward_velocity
analysis: eigen
omega: 30.0
rotor:
  blades: 3
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: uniform
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
  flight:
    forward_velocity: 20.0
