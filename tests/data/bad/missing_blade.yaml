# Bad case: a rotor without a blade.
# expect-line: 5
# expect-key: rotor.blade
analysis: eigen
rotor:  # <- error
  blades: 2
