# Bad case: both omega and omega_range in a sweep.
# expect-line: 7
# expect-key: sweep.omega_range
analysis: fan_plot
sweep:
  omega: [0, 1]
  omega_range: {from: 0, to: 2, points: 3}  # <- error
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
