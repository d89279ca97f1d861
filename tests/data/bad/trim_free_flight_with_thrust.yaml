# Bad case: a free-flight trim with a thrust target (the weight and the drag set the thrust).
# expect-line: 9
# expect-key: trim.thrust
analysis: trim
omega: 30.0
trim:
  free_flight:
    weight: 8000.0
  thrust: 8000.0  # <- error
rotor:
  blades: 3
  collective_deg: 6.0
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: uniform
  flight: {forward_velocity: 45.0}
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
