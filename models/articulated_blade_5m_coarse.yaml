# The blade of models/articulated_blade_5m.yaml with 2 elements instead of 8: what a periodic
# orbit with a dense monodromy affords (cases/articulated_rotor_cyclic_periodic.yaml).
# An articulated elastic blade of 5 m and 25 kg (the rigid rod of cases/rigid_flap_*.yaml
# made elastic): 5 kg/m, EI_flap = 2e5, EI_lag = 2e6, GJ = 5e4 N m^2, EA = GA = 1e9 N
# (axially stiff); a flap hinge on the shaft and a pitch bearing at the root whose pitch link
# (control system) has 2e4 N m/rad towards the swashplate command. Not a particular rotor:
# stiffnesses chosen so that the first elastic flap mode (about 2.6/rev at 30 rad/s) and
# torsion (about 11/rev) lie well above the 1/rev forcing.
blade:
  length: 5.0           # m, from the hinge (the case's hub_radius puts it off the shaft)
  elements: 2
  root: clamped
  hinges:               # root to tip, each at an element boundary (multiple of 2.5 m)
    - {type: flap, station: 0.0}                 # no spring, no damper
    - {type: pitch, station: 0.0, spring: 2.0e4} # N m/rad, pitch-link stiffness
  sections:
    - EA: 1.0e9         # N
      GA_lag: 1.0e9     # N
      GA_flap: 1.0e9    # N
      GJ: 5.0e4         # N m^2
      EI_flap: 2.0e5    # N m^2
      EI_lag: 2.0e6     # N m^2
      mass: 5.0         # kg/m
      inertia_polar: 0.02   # kg m
      inertia_flap: 0.001   # kg m
      inertia_lag: 0.019    # kg m
