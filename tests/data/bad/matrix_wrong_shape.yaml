# Bad case: a stiffness matrix with 5 rows.
# expect-line: 11
# expect-key: rotor.blade.sections[0].stiffness_matrix
analysis: eigen
omega: 10.0
rotor:
  blade:
    length: 10.0
    elements: 8
    sections:
      - stiffness_matrix:  # <- error
          - [1.0e9, 0, 0, 0, 0, 0]
          - [0, 3.0e8, 0, 0, 0, 0]
          - [0, 0, 3.0e8, 0, 0, 0]
          - [0, 0, 0, 2.0e5, 0, 0]
          - [0, 0, 0, 0, 1.0e5, 0]
        mass: 10.0
        inertia_flap: 0.01
        inertia_lag: 0.2
