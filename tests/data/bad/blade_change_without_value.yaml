# Bad case: a blade change that names no damper or spring.
# expect-line: 9
# expect-key: rotor.blade_changes[0]
analysis: eigen
omega: 10.0
rotor:
  blades: 4
  blade_changes:
    - {blade: 2, hinge: lag}   # <- error
  blade:
    length: 5.0
    elements: 4
    hinges:
      - {type: lag, station: 0.0, damper: 1000.0}
    sections:
      - {EA: 1.0e9, GA_lag: 1.0e9, GA_flap: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e7, EI_lag: 1.0e7, mass: 10.0, inertia_polar: 0.01}
