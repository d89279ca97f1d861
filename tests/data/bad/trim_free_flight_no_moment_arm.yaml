# Bad case: a free-flight trim of blades hinged at the shaft with the centre of mass at the hub: no moment to balance.
# expect-line: 7
# expect-key: trim.free_flight
analysis: trim
omega: 30.0
trim:
  free_flight: {weight: 8000.0, drag_area: 0.5}  # <- error
rotor:
  blades: 3
  collective_deg: 6.0
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: uniform
  flight: {forward_velocity: 45.0}
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
