# The 10 m blade of models/hover_blade_10m.yaml (m = 10 kg/m, EI_flap = 1e5, EI_lag = 4e6,
# GJ = 1e5 N m^2, EA = GA = 1e9 N) made articulated: a flap hinge and then a lag hinge
# with a lag damper at the blade root (the case's hub_radius sets the hinge offset), and a
# pitch bearing 1 m outboard with a pitch link of 5e4 N m/rad. Not a particular rotor: the
# damper (4e3 N m s/rad) is sized for a lag damping ratio of a few per cent at 12 rad/s.
blade:
  length: 10.0          # m, from the hinges
  elements: 10          # element boundaries every 1 m: the allowed hinge stations
  root: clamped
  hinges:               # root to tip
    - {type: flap, station: 0.0}
    - {type: lag, station: 0.0, damper: 4.0e3}   # N m s/rad
    - {type: pitch, station: 1.0, spring: 5.0e4} # N m/rad, pitch-link stiffness
  sections:
    - EA: 1.0e9         # N
      GA_lag: 1.0e9     # N
      GA_flap: 1.0e9    # N
      GJ: 1.0e5         # N m^2
      EI_flap: 1.0e5    # N m^2
      EI_lag: 4.0e6     # N m^2
      mass: 10.0        # kg/m
      inertia_polar: 0.1    # kg m
      inertia_flap: 0.005   # kg m
      inertia_lag: 0.095    # kg m
