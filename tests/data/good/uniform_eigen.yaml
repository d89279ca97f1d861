# Good case: a uniform rotating blade, eigen analysis; one section with engineering
# properties and offsets, every optional key given (read back in unit_case_reader).
title: "Uniform blade with offsets"
analysis: eigen
omega: 27.0
rotor:
  blades: 3
  hub_radius: 0.5
  precone_deg: 2.5
  blade:
    length: 8.0
    elements: 12
    root: clamped
    curvature_flap: 0.01
    curvature_lag: -0.02
    sections:
      - EA: 2.0e9
        GA_lag: 5.0e8
        GA_flap: 4.0e8
        GJ: 3.0e6
        EI_flap: 7.0e6
        EI_lag: 9.0e7
        elastic_axis: [0.05, -0.02]
        shear_centre: [0.03, 0.01]
        mass: 12.5
        cg: [0.04, -0.01]
        inertia_flap: 0.02
        inertia_lag: 0.3
        inertia_polar: 0.35
        twist_deg: -10.0
loads:
  - r: 8.0
    force: [0.0, 0.0, 150.0]
  - r: 4.0
    moment: [0.0, -20.0, 0.0]
equilibrium:
  steps: 2
  max_steps: 32
  tolerance: 1.0e-9
  max_iterations: 20
eigen:
  modes: 6
  target: 10.0
output:
  file: out/uniform_eigen.h5
