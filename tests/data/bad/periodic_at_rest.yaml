# Bad case: a periodic orbit of a rotor that does not turn (omega 0).
# expect-line: 5
# expect-key: omega
analysis: periodic
omega: 0.0  # <- error
rotor:
  blades: 3
  collective_deg: 6.0
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: uniform
  stations: 8
  air: {density: 1.225, speed_of_sound: 340.3}
  flight: {forward_velocity: 45.0, shaft_tilt_deg: 4.0}
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
