# Hover of the 4-blade elastic hingeless rotor with 1 % structural damping at the lag
# frequency (issue 18, item 5): cases/hover_elastic_rotor.yaml with the same blade
# (models/hover_blade_10m.yaml, written out here) and `structural_damping`.
# What it models: the aeroelastic equilibrium in the rotating frame and the eigen analysis
# about it, as the undamped case; the beam's section loads gain a viscous part
# D_v e_dot with D_v = 2 (0.01) / (22.5 rad/s) D (stiffness proportional), which vanishes
# at the equilibrium (same thrust to the last digit) and adds damping to G.
# What to expect: the same equilibrium as undamped (thrust 30321.4 N: the viscous loads
# vanish at rest in the rotating frame); the coupled flap-lag modes near 22.5 rad/s (the
# lag modes, labelled flap at 50-56 % flap share) go from damping ratios 0.00879 (mode 5,
# 22.44 rad/s) and 0.02418 (modes 6-8, 22.68 rad/s) without structural damping to 0.01702
# and 0.03259: +0.82 and +0.84 %, a little below the 1 % given (part of their stiffness is
# centrifugal, which is not damped); the first flap modes (11.6 rad/s, mostly centrifugal
# stiffness, 92 % aerodynamic damping) go from 0.9189 to 0.9201.
# The numbers are asserted in tests/verification_structural_damping.cpp.
# Run:  colibri run cases/hover_elastic_rotor_damped.yaml
title: "Hover, 4-blade elastic rotor, 1 % lag structural damping"
analysis: eigen
omega: 12.0                # rad/s
rotor:
  blades: 4
  hub_radius: 0.0          # m
  collective_deg: 8.0
  blade:
    length: 10.0           # m, from the shaft (no hub offset)
    elements: 10
    root: clamped
    structural_damping:
      ratio: 0.01          # damping ratio of a non-rotating mode at `frequency`
      frequency: 22.5      # rad/s, the lag modes of the undamped case
    sections:
      - EA: 1.0e9          # N
        GA_lag: 1.0e9      # N
        GA_flap: 1.0e9     # N
        GJ: 1.0e5          # N m^2
        EI_flap: 1.0e5     # N m^2
        EI_lag: 4.0e6      # N m^2
        mass: 10.0         # kg/m
        inertia_polar: 0.1    # kg m
        inertia_flap: 0.005   # kg m
        inertia_lag: 0.095    # kg m
aerodynamics:
  inflow: uniform
  root_cutout: 2.0         # m, from the shaft
  stations: 2              # Gauss points per node volume
  air: {altitude: 0.0}     # m, ISA sea level
  sections:
    - {chord: 0.6, ac_offset: 0.0, airfoil: ../airfoils/naca0012.c81}
eigen:
  modes: 12
output:
  file: hover_elastic_rotor_damped.h5
