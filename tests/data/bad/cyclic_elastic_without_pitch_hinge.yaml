# Bad case: cyclic pitch on elastic blades without a pitch hinge to apply it.
# expect-line: 9
# expect-key: rotor.cyclic_sin_deg
analysis: march
speed: {profile: constant, omega: 10.0}
march: {t_end: 0.01, dt: 0.001}
rotor:
  blades: 2
  cyclic_sin_deg: 1.0   # <- error
  blade:
    length: 10.0
    elements: 8
    hinges:
      - {type: flap, station: 0.0}
    sections:
      - {EA: 1.0e9, GA_lag: 3.0e8, GA_flap: 3.0e8, GJ: 2.0e5, EI_flap: 1.0e5, EI_lag: 2.0e6, mass: 10.0, inertia_flap: 0.01, inertia_lag: 0.2}
