# Bad case: a second moment below first_moment^2 / mass (no mass distribution has it).
# expect-line: 13
# expect-key: rotor.rigid_blade.second_moment
analysis: eigen
omega: 20.0
rotor:
  blades: 4
  rigid_blade:
    hinge: lag
    hinge_offset: 0.3048
    mass: 94.9
    first_moment: 289.1
    second_moment: 800.0
