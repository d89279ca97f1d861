# Bad case: a blade mass on the clamped root node, which does not move.
# expect-line: 11
# expect-key: rotor.blade.masses[0].station
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 5.0
    elements: 4
    masses:
      - {station: 0.0, mass: 2.0}   # <- error
    sections:
      - {EA: 1.0e9, GA_lag: 1.0e9, GA_flap: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e7, EI_lag: 1.0e7, mass: 10.0, inertia_polar: 0.01}
