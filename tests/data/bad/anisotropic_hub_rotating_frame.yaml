# Bad case: an anisotropic hub analysed in the rotating frame, where it is periodic.
# expect-line: 21
# expect-key: eigen.frame
analysis: eigen
omega: 20.0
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
    stiffness: 1240481.8
    damping: [51078.7, 25539.3]
eigen:
  modes: 6
  frame: rotating
