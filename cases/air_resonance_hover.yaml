# Air resonance in hover (rotor issue: hub roll and pitch; aerodynamics issue: strip theory):
# a soft-inplane rotor on an airframe that rolls and pitches, in the air. Four blades of
# 50 kg and 5 m on coincident flap and lag hinges 0.3 m off the shaft with hinge springs
# (an equivalent hingeless rotor: flap 1.12/rev, lag 0.6/rev at 30 rad/s; the lag goes
# soft-inplane, below 1/rev, above 16 rad/s), stiff elastic beams (EI = 1e9 N m^2)
# otherwise, no lag damper; NACA 0012, chord 0.35 m, 6 deg collective, uniform momentum
# inflow (Lock number about 4.9). The airframe: 1800 kg with its centre of mass 1.5 m below
# the hub, roll and pitch inertia 4000 kg m^2 (taken equal: isotropic, so the rotating
# frame is time-invariant), on soft supports for free flight: 1e4 N/m in the plane, and a
# tilt spring of 3e4 N m/rad standing in for the weight's pendulum stiffness W h (the model
# has no gravity and no fuselage aerodynamics).
# What to expect: stable up to 20.118 rad/s, then unstable to the end of the sweep (40
# rad/s): from 20 to about 30 rad/s the regressing lag mode coalescing with the airframe's
# roll/pitch (damping ratio down to -0.8 %), beyond about 30 rad/s the airframe's soft
# in-plane mode (0.94/rev in the rotating frame, -0.6 %). A lag damper of 300 N m s/rad
# removes the first band but not the second (edge 32.1 rad/s), which comes from the
# free-flight supports. The air damps the flap strongly (damping ratio 0.2-0.3), the lag
# barely (0.1-0.3 %). Compare with cases/ground_resonance_roll_pitch.yaml (in vacuum, on
# the landing gear).
# Run:  colibri run cases/air_resonance_hover.yaml
# Plot: /usr/bin/python3 postproc/coleman.py air_resonance_hover.h5
title: "Air resonance in hover, soft-inplane rotor on a rolling and pitching airframe"
analysis: fan_plot
sweep:
  omega_range: {from: 10.0, to: 40.0, points: 16}   # rad/s
rotor:
  blades: 4
  hub_radius: 0.3                  # m: the hinge offset
  collective_deg: 6.0
  hub:
    mass: 1800.0                   # kg, airframe without the blades, at its centre of mass
    stiffness: 1.0e4               # N/m, in-plane at the hub (soft: free flight)
    tilt_inertia: 4000.0           # kg m^2, roll = pitch, about the centre of mass
    tilt_stiffness: 3.0e4          # N m/rad: W h, the pendulum stiffness
    centre_below_hub: 1.5          # m
  blade:
    length: 5.0                    # m, hinge to tip
    elements: 4
    hinges:
      - {type: flap, station: 0.0, spring: 5.6e4}    # N m/rad
      - {type: lag, station: 0.0, spring: 1.0e5}     # N m/rad, no damper
    sections:
      - EA: 1.0e11                 # N (stiff: a rod)
        GA_lag: 1.0e11             # N
        GA_flap: 1.0e11            # N
        GJ: 1.0e8                  # N m^2
        EI_flap: 1.0e9             # N m^2
        EI_lag: 1.0e9              # N m^2
        mass: 10.0                 # kg/m: 50 kg per blade
        inertia_polar: 0.001       # kg m
aerodynamics:
  inflow: uniform
  root_cutout: 0.8                 # m, from the shaft
  stations: 2
  air: {altitude: 0.0}
  sections:
    - {chord: 0.35, ac_offset: 0.0, airfoil: ../airfoils/naca0012.c81}
eigen:
  modes: 12
output:
  file: air_resonance_hover.h5
