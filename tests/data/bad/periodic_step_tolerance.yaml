# Bad case: the time step's Newton tolerance above the periodicity tolerance.
# expect-line: 6
# expect-key: periodic.step_tolerance
analysis: periodic
omega: 30.0
periodic: {tolerance: 1.0e-9, step_tolerance: 1.0e-6}  # <- error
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
