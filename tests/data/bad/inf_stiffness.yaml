# Bad case: an infinite torsional stiffness.
# expect-line: 14
# expect-key: rotor.blade.sections[0].GJ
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
        GJ: .inf  # <- error
        EI_flap: 1.0e5
        EI_lag: 2.0e6
        mass: 10.0
        inertia_flap: 0.01
        inertia_lag: 0.2
