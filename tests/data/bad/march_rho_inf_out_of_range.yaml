# Bad case: rho_inf above 1.
# expect-line: 8
# expect-key: march.rho_inf
analysis: march
speed: {omega: 6.0}
march:
  t_end: 1.0
  rho_inf: 1.5  # <- error
  dt: 0.01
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
