# Bad case: a sweep kink between element boundaries.
# expect-line: 11
# expect-key: rotor.blade.kink.station
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 10.0
    elements: 8
    kink:
      {station: 8.5, sweep_deg: 20.0}   # <- error: elements are 1.25 m long
    sections:
      - {EA: 1.0e9, GA_lag: 3.0e8, GA_flap: 3.0e8, GJ: 2.0e5, EI_flap: 1.0e5, EI_lag: 2.0e6, mass: 10.0, inertia_flap: 0.01, inertia_lag: 0.2}
