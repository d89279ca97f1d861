# Roll-up of a cantilever under a tip moment M = 2 pi EI / L (validation case 2, DESIGN.md).
# What it models: a straight clamped beam, L = 1 m, EI = 1 N m^2, 16 finite-volume
# elements, loaded by a dead moment about the blade-root z axis (in-plane bending).
# What to expect: the beam rolls into a closed circle of radius L / (2 pi) = 0.159155 m:
# the tip returns to the root (0, 0, 0) and the mid-span node sits at (0, L/pi, 0) =
# (0, 0.318310, 0), within 1e-5 L (exact elastica), reached in a few continuation steps.
# Run: colibri run cases/rollup_tip_moment.yaml   (positions in /points/0000/equilibrium)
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
  steps: 2
output:
  file: rollup_tip_moment.h5
