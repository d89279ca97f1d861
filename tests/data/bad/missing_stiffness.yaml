# Bad case: a section with neither engineering properties nor a matrix.
# expect-line: 11
# expect-key: rotor.blade.sections[0]
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 10.0
    elements: 8
    sections:
      - mass: 10.0  # <- error
        inertia_lag: 0.2
