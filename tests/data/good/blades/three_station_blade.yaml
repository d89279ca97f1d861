# Blade file (used by ../fan_plot_blade_file.yaml): a tapered 10 m blade, three stations.
blade:
  length: 10.0
  elements: 20
  root: free
  sections:
    - r: 0.0
      EA: 1.0e9
      GA_lag: 3.0e8
      GA_flap: 3.0e8
      GJ: 2.0e5
      EI_flap: 1.0e5
      EI_lag: 2.0e6
      mass: 10.0
      inertia_flap: 0.01
      inertia_lag: 0.2
    - r: 4.0
      stiffness_matrix:
        - [8.0e8, 0, 0, 0, 1.0e6, 0]
        - [0, 2.5e8, 0, 0, 0, 0]
        - [0, 0, 2.5e8, 0, 0, 0]
        - [0, 0, 0, 1.5e5, 0, 0]
        - [1.0e6, 0, 0, 0, 8.0e4, 0]
        - [0, 0, 0, 0, 0, 1.5e6]
      mass: 8.0
      inertia_polar: 0.15
    - r: 10.0
      EA: 5.0e8
      GA_lag: 1.5e8
      GA_flap: 1.5e8
      GJ: 1.0e5
      EI_flap: 5.0e4
      EI_lag: 1.0e6
      mass: 5.0
      inertia_flap: 0.005
      inertia_lag: 0.1
      twist_deg: -8.0
