# Bad case: a blade file that does not exist.
# expect-line: 6
# expect-key: rotor.blade
analysis: eigen
rotor:
  blade: no_such_blade.yaml  # <- error
