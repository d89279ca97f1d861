# Bad case: a 6x6 section damping that is not positive semi-definite (a negative eigenvalue).
# expect-line: 19
# expect-key: rotor.blade.sections[0].damping_matrix
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 10.0
    elements: 8
    sections:
      - EA: 1.0e9
        GA_lag: 3.0e8
        GA_flap: 3.0e8
        GJ: 2.0e5
        EI_flap: 1.0e5
        EI_lag: 2.0e6
        mass: 10.0
        inertia_polar: 0.2
        damping_matrix:  # <- error
          - [0, 0, 0, 0, 0, 0]
          - [0, 0, 0, 0, 0, 0]
          - [0, 0, 0, 0, 0, 0]
          - [0, 0, 0, 20.0, 0, 0]
          - [0, 0, 0, 0, -100.0, 0]
          - [0, 0, 0, 0, 0, 4000.0]
