# Bad case: a spin-up without its duration.
# expect-line: 5
# expect-key: speed.time
analysis: march
speed: {profile: spin_up, omega: 6.0}  # <- error
march: {t_end: 1.0, dt: 0.01}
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
