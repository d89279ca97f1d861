# Bad case: a negative rotor speed in a sweep list.
# expect-line: 9
# expect-key: sweep.omega[2]
analysis: fan_plot
sweep:
  omega:
    - 0.0
    - 1.0
    - -2.0  # <- error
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
