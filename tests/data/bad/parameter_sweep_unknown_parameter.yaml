# Bad case: a parameter the sweep cannot vary (the accepted ones are listed).
# expect-line: 7
# expect-key: sweep.parameter
analysis: parameter_sweep
omega: 18.0
sweep:
  parameter: rotor.blade.length
  values: [9.0, 10.0]
rotor:
  blades: 4
  rigid_blade: {hinge: lag, hinge_offset: 0.3, length: 5.0, mass: 50.0}
