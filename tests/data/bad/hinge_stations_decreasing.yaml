# Bad case: hinges not listed root to tip.
# expect-line: 12
# expect-key: rotor.blade.hinges[1].station
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 10.0
    elements: 8
    hinges:
      - {type: flap, station: 1.25}
      - {type: lag, station: 0.0}   # <- error: listed root to tip
    sections:
      - EA: 1.0e9
        GA_lag: 3.0e8
        GA_flap: 3.0e8
        GJ: 2.0e5
        EI_flap: 1.0e5
        EI_lag: 2.0e6
        mass: 10.0
        inertia_flap: 0.01
        inertia_lag: 0.2
