# Spin-up of a flexible beam on a hub (Kane, Ryan and Banerjee 1987; the beam of Simo and
# Vu-Quoc 1986): L = 10 m, EA = 2.8e7 N, GA = 1e7 N, EI = GJ = 1.4e4 N m^2,
# rho A = 1.2 kg/m, rho I = 6e-4 kg m, spun up from rest with the smooth profile
#   Omega(t) = (Omega_s/T_s) (t - (T_s/2 pi) sin(2 pi t/T_s)),  T_s = 15 s, Omega_s = 6 rad/s,
# then held at 6 rad/s, above the first non-rotating bending frequency (3.80 rad/s).
# What to expect: the tip lags behind during the spin-up (in-plane deflection in the rotating
# frame, negative), then oscillates about the centrifugally stiffened equilibrium with a
# small amplitude; a model without geometric stiffening diverges at this speed (see
# tests/verification_spin_up.cpp). Plot: /usr/bin/python3 postproc/time_history.py spin_up.h5
title: "Spin-up of a flexible beam (Kane et al. 1987)"
analysis: march
speed:
  profile: spin_up
  omega: 6.0          # rad/s
  time: 15.0          # s
march:
  t_end: 25.0         # s
  dt: 0.005           # s
  rho_inf: 0.8
  start: rest
  output_every: 10
rotor:
  blade:
    length: 10.0
    elements: 10
    sections:
      - EA: 2.8e7
        GA_lag: 1.0e7
        GA_flap: 1.0e7
        GJ: 1.4e4
        EI_flap: 1.4e4
        EI_lag: 1.4e4
        mass: 1.2
        inertia_flap: 6.0e-4
        inertia_lag: 6.0e-4
        inertia_polar: 1.2e-3
output:
  file: spin_up.h5
