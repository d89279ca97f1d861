# The roll-up of cases/rollup_tip_moment.yaml with one step of 3 Newton iterations allowed: must fail cleanly.
title: "Cantilever rolled into a circle by a tip moment"
analysis: equilibrium
rotor:
  blade:
    length: 1.0
    elements: 16
    sections:
      - EA: 1.0e6
        GA_lag: 1.0e6
        GA_flap: 1.0e6
        GJ: 1.0
        EI_flap: 1.0
        EI_lag: 1.0
        mass: 1.0
        inertia_polar: 1.0e-3
loads:
  - r: 1.0
    moment: [0.0, 0.0, 6.283185307179586]   # 2 pi EI / L [N m]
equilibrium:
  steps: 1
  max_steps: 1
  max_iterations: 3
output:
  file: rollup_tip_moment.h5
