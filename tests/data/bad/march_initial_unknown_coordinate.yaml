# Bad case: an initial disturbance of a coordinate the rotor does not have.
# expect-line: 10
# expect-key: march.initial[0].coordinate
analysis: march
speed: {profile: constant, omega: 18.0}
march:
  t_end: 1.0
  dt: 0.01
  initial:
    - {coordinate: blade5.lag, value: 0.01}
rotor:
  blades: 4
  rigid_blade: {hinge: lag, hinge_offset: 0.3, length: 5.0, mass: 50.0}
