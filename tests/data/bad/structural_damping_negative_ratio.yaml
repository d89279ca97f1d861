# Bad case: a negative structural damping ratio.
# expect-line: 20
# expect-key: rotor.blade.structural_damping.ratio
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
    structural_damping:
      ratio: -0.01      # <- error
      frequency: 20.0
