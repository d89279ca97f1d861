# Bad case: hub roll and pitch with rigid blades (modelled with elastic blades only).
# expect-line: 8
# expect-key: rotor.hub
analysis: eigen
omega: 10.0
rotor:
  blades: 4
  hub: {mass: 1800.0, stiffness: 3.2e5, tilt_inertia: 4000.0, tilt_stiffness: 2.5e6}   # <- error
  rigid_blade: {hinge: lag, hinge_offset: 0.3, mass: 50.0, length: 5.0}
