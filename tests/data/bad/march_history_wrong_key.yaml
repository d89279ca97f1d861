# Bad case: a pulse key on a harmonic load history.
# expect-line: 10
# expect-key: loads[0].history.t_on
analysis: march
speed: {omega: 6.0}
march: {t_end: 1.0, dt: 0.01}
loads:
  - r: 10.0
    force: [0, 0, 1]
    history: {type: harmonic, frequency: 6.0, t_on: 0.5}  # <- error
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
