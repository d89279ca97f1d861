# Good case: static equilibrium of a non-rotating cantilever under a tip force; minimal keys.
analysis: equilibrium
rotor:
  blade:
    length: 1.0
    elements: 4
    sections:
      - EA: 1.0e7
        GA_lag: 1.0e7
        GA_flap: 1.0e7
        GJ: 1.0e3
        EI_flap: 1.0e3
        EI_lag: 1.0e3
        mass: 1.0
        inertia_polar: 1.0e-3
loads:
  - r: 1.0
    force: [0.0, 0.0, 10.0]
