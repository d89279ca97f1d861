# Bad case: the pitch-rate terms asked of rigid blades (built for the strips of beams only).
# expect-line: 11
# expect-key: aerodynamics.pitch_rate
analysis: eigen
omega: 30.0
rotor:
  blades: 3
  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5.0, mass: 25.0}
aerodynamics:
  inflow: uniform
  pitch_rate: true
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../../../airfoils/naca0012.c81}
