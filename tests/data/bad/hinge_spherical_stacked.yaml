# Bad case: a lag hinge at the station of a spherical hinge (the node between would turn
# freely).
# expect-line: 13
# expect-key: rotor.blade.hinges[1].type
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 5.0
    elements: 4
    hinges:
      - {type: spherical, station: 0.0, spring: 5.0e4}
      - {type: lag, station: 0.0}   # <- error
    sections:
      - {EA: 1.0e9, GA_lag: 1.0e9, GA_flap: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e7, EI_lag: 1.0e7, mass: 10.0, inertia_polar: 0.01}
