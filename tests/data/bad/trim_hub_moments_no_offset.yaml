# Bad case: hub-moment targets on rigid blades hinged at the shaft, which carry no moment.
# expect-line: 8
# expect-key: trim.hub_moments
analysis: trim
omega: 30.0
trim:
  thrust: 8000.0
  hub_moments: zero  # <- error
rotor:
  blades: 3
  collective_deg: 6.0
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: uniform
  flight: {forward_velocity: 45.0}
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
