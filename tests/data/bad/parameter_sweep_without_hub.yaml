# Bad case: a parameter sweep over a hub property of a rotor without a hub.
# expect-line: 7
# expect-key: sweep.parameter
analysis: parameter_sweep
omega: 18.0
sweep:
  parameter: rotor.hub.damping
  values: [0.0, 1000.0]
rotor:
  blades: 4
  rigid_blade: {hinge: lag, hinge_offset: 0.3, length: 5.0, mass: 50.0}
