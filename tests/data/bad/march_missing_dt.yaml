# Bad case: a march without a time step.
# expect-line: 6
# expect-key: march.dt
analysis: march
speed: {omega: 6.0}
march: {t_end: 1.0}  # <- error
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
        inertia_flap: 0.01
        inertia_lag: 0.2
