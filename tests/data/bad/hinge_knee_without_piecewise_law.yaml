# Bad case: a knee rate on a hinge damper whose law is linear.
# expect-line: 12
# expect-key: rotor.blade.hinges[0].damper_knee_rate
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 5.0
    elements: 4
    hinges:
      - {type: lag, station: 0.0, damper: 1000.0,
         damper_knee_rate: 0.02}   # <- error
    sections:
      - {EA: 1.0e9, GA_lag: 1.0e9, GA_flap: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e7, EI_lag: 1.0e7, mass: 10.0, inertia_polar: 0.01}
