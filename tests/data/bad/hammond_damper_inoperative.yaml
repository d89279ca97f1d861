# Bad case: Hammond's rotor with the damper of blade 2 inoperative, on its anisotropic hub:
# periodic in every frame (needs Floquet analysis), refused naming the changed blade.
# expect-line: 22
# expect-key: rotor.blade_changes
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 40.0, points: 41}
rotor:
  blades: 4
  rigid_blade:
    hinge: lag
    hinge_offset: 0.3048
    mass: 94.9
    first_moment: 289.1
    second_moment: 1084.7
    damper: 4067.5
  hub:
    mass: [8026.6, 3283.6]
    stiffness: [1240481.8, 1240481.8]
    damping: [51078.7, 25539.3]
  blade_changes:
    - {blade: 2, damper: 0.0}
