# Free-flight (propulsive) trim against flight speed (issue 13): the rigid rotor of
# cases/rigid_rotor_trim.yaml (3 blades, uniform rods of 25 kg and 5 m on flap hinges on the
# shaft, NACA 0012, 0.35 m chord, 30 rad/s, Glauert's uniform momentum inflow) carrying a
# point airframe of 8 kN with an equivalent flat-plate drag area of 0.6 m^2, its centre of
# mass 1 m below the hub, in level flight from hover to 60 m/s (mu 0 to 0.4).
# What it models: at every speed the periodic orbit by Newton shooting (180 steps per
# revolution) and, by Newton on the airframe's balance, the controls theta0, theta1c,
# theta1s with the shaft's forward tilt and roll that balance the weight, the drag and the
# pitch and roll moments about the centre of mass (analysis/trim_point.hpp); each point
# continued from the previous one's trim (one model for the sweep).
# What to expect: every point trimmed in 3 to 5 Newton iterations, about 2 s in all. The
# shaft tilts forward with the drag: 2.33 deg at 30 m/s, 9.72 deg at 60 m/s; the roll is
# small (-0.15 to -0.47 deg, against the rotor's lateral force). The collective falls from
# 6.56 deg in hover to 4.53 deg at 22.5 m/s, then rises to 11.5 deg. The power shows the
# bucket of a helicopter: 74.5 kW in hover (induced 51.6 kW, the ideal T^1.5 / sqrt(2 rho A)
# within 1e-6), a minimum of 43.0 kW at 22.5 m/s (mu 0.15), 130 kW at 60 m/s, where the
# parasite power is the airframe's D V = 79.4 kW exactly (the balance makes it so) and the
# profile power has doubled (45.0 kW) with the advancing blade.
# tests/data/summaries/rigid_rotor_free_flight_sweep.json holds these numbers; the free-
# flight trim itself is checked against an independent solution in
# tests/verification_periodic.cpp (Trim.FreeFlightMatchesTheIndependentTrim).
# Run:  colibri run cases/rigid_rotor_free_flight_sweep.yaml --summary free_flight.json
# Plot: /usr/bin/python3 postproc/trim_sweep.py rigid_rotor_free_flight_sweep.h5
title: "Rigid flapping blades, free-flight trim against flight speed"
analysis: trim_sweep
omega: 30.0                  # rad/s
sweep:
  parameter: aerodynamics.flight.forward_velocity
  range: {from: 0.0, to: 60.0, points: 9}   # m/s
periodic:
  steps_per_revolution: 180
  tolerance: 1.0e-11         # periodicity (scaled): the trim below resolves 1e-10
trim:
  free_flight:
    weight: 8000.0           # N
    drag_area: 0.6           # m^2
    cg_below_hub: 1.0        # m
  tolerance: 1.0e-10
rotor:
  blades: 3
  collective_deg: 6.0        # the first point's starting guess
  rigid_blade:
    hinge: flap
    hinge_offset: 0.0        # m
    length: 5.0              # m, hinge to tip
    mass: 25.0               # kg
aerodynamics:
  inflow: uniform
  stations: 20               # Gauss points over the blade (rigid blades)
  air: {density: 1.225, speed_of_sound: 340.3}
  flight: {shaft_tilt_deg: 0.0}   # the first guess of the tilt; the forward velocity is swept
  sections:
    - {r: 0.0, chord: 0.35, airfoil: ../airfoils/naca0012.c81}
output:
  file: rigid_rotor_free_flight_sweep.h5
