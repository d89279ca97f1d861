# Bad case: a spring knee on a hinge whose spring law is linear.
# expect-line: 12
# expect-key: rotor.blade.hinges[0].spring_knee_deg
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 5.0
    elements: 4
    hinges:
      - {type: flap, station: 0.0, spring: 1.0e4,
         spring_knee_deg: 2.0}   # <- error
    sections:
      - {EA: 1.0e9, GA_lag: 1.0e9, GA_flap: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e7, EI_lag: 1.0e7, mass: 10.0, inertia_polar: 0.01}
