# Bad case: an omega_range of one point.
# expect-line: 9
# expect-key: sweep.omega_range.points
analysis: fan_plot
sweep:
  omega_range:
    from: 0.0
    to: 2.0
    points: 1  # <- error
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
