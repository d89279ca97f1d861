# Bad case: a spherical hinge without its pitch-link stiffness (a mechanism in pitch).
# expect-line: 11
# expect-key: rotor.blade.hinges[0]
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 5.0
    elements: 4
    hinges:
      - {type: spherical, station: 0.0}   # <- error
    sections:
      - {EA: 1.0e9, GA_lag: 1.0e9, GA_flap: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e7, EI_lag: 1.0e7, mass: 10.0, inertia_polar: 0.01}
