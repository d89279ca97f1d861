# Good case: a fan plot over an omega_range, the blade read from a separate file
# (three stations, the middle one given as a full 6x6 stiffness matrix).
analysis: fan_plot
sweep:
  omega_range: {from: 0.0, to: 12.0, points: 9}
rotor:
  blade: blades/three_station_blade.yaml
