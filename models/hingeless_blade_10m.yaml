# The 10 m hingeless blade of models/hover_blade_10m.yaml on a rigid pitch bearing at the
# shaft (a prescribed pitch: the controls turn the root; no flap or lag hinge), for trim and
# forward flight with cyclic pitch. The blade of models/hover_blade_10m.yaml:
# The 10 m hingeless blade of the aerodynamics issue (hover of a 4-blade elastic rotor):
# m = 10 kg/m, EI_flap = 1e5 N m^2, EI_lag = 4e6 N m^2, GJ = 1e5 N m^2, chord 0.6 m
# (in the case's aerodynamics section). Not given by the issue, chosen here: EA = GA =
# 1e9 N (axially stiff), section rotary inertia of a 0.6 m chord, 12 %-thick section of
# 10 kg/m (radius of gyration about the elastic axis ~0.1 m): polar 0.1, flap 0.005, lag
# 0.095 kg m. Elastic axis, centre of mass and aerodynamic centre coincide.
blade:
  length: 10.0          # m, from the shaft (no hub offset)
  elements: 10
  root: clamped
  hinges:
    - {type: pitch, station: 0.0, control: prescribed}   # rigid controls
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
