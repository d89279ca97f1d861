# Free-flight trim of the 4-blade elastic hingeless rotor against flight speed (issue 13):
# the rotor of cases/hingeless_rotor_trim.yaml (blades of models/hingeless_blade_10m.yaml,
# 10 elements on a rigid pitch bearing, chord 0.6 m, NACA 0012, root cut-out 2 m, 12 rad/s,
# Glauert's uniform momentum inflow, the pitch-rate terms on) carrying a point airframe of
# 40 kN with 2 m^2 of equivalent flat-plate drag, its centre of mass 1.5 m below the hub,
# in level flight at 12, 24 and 36 m/s (mu 0.1, 0.2, 0.3).
# What it models: at every speed the periodic orbit by Newton shooting (120 steps per
# revolution, GMRES on the stored step transitions) and, by Newton on the airframe's
# balance, the controls with the shaft's forward tilt and roll (analysis/trim_point.hpp);
# each point continued from the previous trim.
# What to expect: every point trimmed in 3 Newton iterations, about 100 s in all (the
# elastic trim is slow: 28 to 52 revolutions a point). The power shows the bucket: 192.8 kW
# at mu 0.1, 134.4 kW at 0.2, 152.6 kW at 0.3, where the induced power (57.8 kW) is Glauert's
# momentum value T v_i within 0.1 % (uniform momentum inflow: the same balance, the 4/rev
# thrust makes the difference), the parasite power the airframe's D V = 57.2 kW, and the
# profile power 40.3 kW. The shaft tilts 1.13 deg forward at mu 0.3 (the hingeless hub moment
# helps the airframe's pitch balance), the longitudinal cyclic theta1s -5.35 deg.
# tests/data/summaries/hingeless_rotor_free_flight_sweep.json holds these numbers.
# Run:  colibri run cases/hingeless_rotor_free_flight_sweep.yaml
# Plot: /usr/bin/python3 postproc/trim_sweep.py hingeless_rotor_free_flight_sweep.h5
title: "Hingeless elastic rotor, free-flight trim against flight speed"
analysis: trim_sweep
omega: 12.0                # rad/s
sweep:
  parameter: aerodynamics.flight.forward_velocity
  values: [12.0, 24.0, 36.0]   # m/s
periodic:
  steps_per_revolution: 120
trim:
  free_flight:
    weight: 40000.0        # N
    drag_area: 2.0         # m^2
    cg_below_hub: 1.5      # m
  tolerance: 1.0e-8
rotor:
  blades: 4
  hub_radius: 0.0          # m
  collective_deg: 8.0      # the first point's starting guess
  blade: ../models/hingeless_blade_10m.yaml
aerodynamics:
  inflow: uniform
  pitch_rate: true
  root_cutout: 2.0         # m, from the shaft
  stations: 2
  air: {altitude: 0.0}
  flight: {shaft_tilt_deg: 0.0}   # the first guess of the tilt; the forward velocity is swept
  sections:
    - {chord: 0.6, ac_offset: 0.0, airfoil: ../airfoils/naca0012.c81}
output:
  file: hingeless_rotor_free_flight_sweep.h5
