# Bad case: a negative tilt stiffness.
# expect-line: 7
# expect-key: rotor.hub.tilt_stiffness
analysis: eigen
omega: 10.0
rotor:
  hub: {mass: 1800.0, stiffness: 3.2e5, tilt_inertia: 4000.0, tilt_stiffness: -2.5e6}   # <- error
  blades: 4
  hub_radius: 0.3
  blade:
    length: 5.0
    elements: 4
    hinges:
      - {type: lag, station: 0.0}
    sections:
      - {EA: 1.0e9, GA_lag: 1.0e9, GA_flap: 1.0e9, GJ: 1.0e6, EI_flap: 1.0e7, EI_lag: 1.0e7, mass: 10.0, inertia_polar: 0.01}
