# Ground resonance with the airframe's roll and pitch (rotor issue: hub and airframe degrees
# of freedom). Four articulated elastic blades (flap and lag hinges 0.3 m off the shaft;
# 50 kg, 5 m, stiff: EI = 1e9 N m^2, so that they move as rods) on a hub that translates in
# the hub plane on springs (the landing gear's shear) and tilts with the airframe: roll and
# pitch inertia 4000 kg m^2 about the centre of mass, 1.5 m below the hub, on a tilt spring
# of 2.5e6 N m/rad (the gear's vertical springs), all isotropic so that the rotating frame
# is time-invariant (structure/hub_node.hpp). In vacuum: no aerodynamic flap damping.
# What to expect: the regressing lag mode (Omega - nu_lag Omega in the fixed frame) meets the
# coupled hub translation/tilt modes: two unstable bands of rotor speed where they coalesce,
# 11.956 to 18.443 rad/s (with a tilt mode) and from 29.889 rad/s on (with the hub's
# translation; still open at 50 rad/s), in spite of the lag, hub and tilt dampers. The flap modes couple with the
# tilt through the hinge offset (hub moment). tests/verification_hub_tilt.cpp checks every
# root against an independent Lagrangian model of rigid blades on the tilting hub.
# Run:  colibri run cases/ground_resonance_roll_pitch.yaml
# Plot: /usr/bin/python3 postproc/coleman.py ground_resonance_roll_pitch.h5
title: "Ground resonance with hub roll and pitch, articulated elastic blades"
analysis: fan_plot
sweep:
  omega_range: {from: 2.0, to: 50.0, points: 25}   # rad/s
rotor:
  blades: 4
  hub_radius: 0.3                  # m: the hinge offset
  hub:
    mass: 1800.0                   # kg, airframe without the blades, at its centre of mass
    stiffness: 3.2e5               # N/m, in-plane at the hub
    damping: 2530.0                # N s/m
    tilt_inertia: 4000.0           # kg m^2, roll = pitch, about the centre of mass
    tilt_stiffness: 2.5e6          # N m/rad
    tilt_damping: 2.0e4            # N m s/rad
    centre_below_hub: 1.5          # m
  blade:
    length: 5.0                    # m, hinge to tip
    elements: 4
    hinges:
      - {type: flap, station: 0.0}
      - {type: lag, station: 0.0, damper: 1000.0}   # N m s/rad
    sections:
      - EA: 1.0e11                 # N (stiff: a rod)
        GA_lag: 1.0e11             # N
        GA_flap: 1.0e11            # N
        GJ: 1.0e8                  # N m^2
        EI_flap: 1.0e9             # N m^2
        EI_lag: 1.0e9              # N m^2
        mass: 10.0                 # kg/m: 50 kg per blade
        inertia_polar: 0.001       # kg m
eigen:
  modes: 12
output:
  file: ground_resonance_roll_pitch.h5
