# Ground resonance with one lag damper inoperative on an anisotropic hub, by Floquet
# analysis (issue 18): the rotor of cases/ground_resonance_isotropic.yaml (4 rigid
# lag-hinged blades of 50 kg and 5 m, hinge offset 0.3 m, lag dampers 1000 N m s/rad) on a
# hub whose x and y differ (1800 and 2600 kg, 3.2e5 and 4.0e5 N/m), blade 2's damper
# failed. Periodic in every frame: no eigen analysis is right for it (the reader refuses one).
# What it models: at every rotor speed the periodic orbit (here the static equilibrium: no
# air, no cyclic) and the monodromy of the integrator's map over a revolution (360 steps),
# its Floquet multipliers and exponents, changes of stability bisected on the speed.
# What to expect: the regressing lag mode coalesces with the hub modes and goes unstable
# from 12.77 to 22.06 rad/s (ground resonance), both edges bisected (with every damper
# working the multiblade eigen analysis gives 12.37 to 21.77 rad/s); about 7 s. tests/verification_periodic.cpp checks the Floquet exponents
# of this rotor against the eigen analysis where one exists (an isotropic hub with the
# failed damper; the anisotropic hub with every damper, decay rates against multiblade).
# Run:  colibri run cases/ground_resonance_damper_failure_floquet.yaml
# Plot: /usr/bin/python3 postproc/coleman.py ground_resonance_damper_failure_floquet.h5
title: "Ground resonance, anisotropic hub, blade 2 damper failed: Floquet analysis"
analysis: floquet_fan_plot
sweep:
  omega_range: {from: 4.0, to: 40.0, points: 19}   # rad/s
periodic:
  steps_per_revolution: 360
rotor:
  blades: 4
  rigid_blade:
    hinge: lag
    hinge_offset: 0.3      # m
    length: 5.0            # m, hinge to tip
    mass: 50.0             # kg
    damper: 1000.0         # N m s/rad
  hub:
    mass: [1800.0, 2600.0]        # kg, x and y, without the blades
    stiffness: [3.2e5, 4.0e5]     # N/m
    damping: [2530.0, 2530.0]     # N s/m
  blade_changes:
    - {blade: 2, damper: 0.0}     # the failed damper
output:
  file: ground_resonance_damper_failure_floquet.h5
