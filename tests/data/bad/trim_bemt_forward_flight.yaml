# Bad case: blade-element momentum inflow (a hover and axial-flight model) in a forward-flight trim.
# expect-line: 12
# expect-key: aerodynamics.inflow
analysis: trim
omega: 30.0
trim: {thrust: 8000.0}
rotor:
  blades: 3
  collective_deg: 6.0
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: bemt  # <- error
  stations: 8
  air: {density: 1.225, speed_of_sound: 340.3}
  flight: {forward_velocity: 45.0, shaft_tilt_deg: 4.0}
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
