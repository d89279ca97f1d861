# Uniform Euler-Bernoulli cantilever of Wright, Smith, Thresher & Wang (1982), J. Appl.
# Mech. 49(1):197-202, as tabulated by Bir (2009), NREL/CP-500-44749, Table 3a.
# L = 31.623 m, m = 100 kg/m, EI = 1e8 N m^2: sqrt(m L^4 / EI) = 1 s, so rotor speed and
# frequencies in rad/s equal the nondimensional lambda and omega of the table.
# The reference is inextensible, shear-rigid and without rotary inertia: EA and GA are
# made very stiff (EA L^2 / EI = 1e5) and the bending rotary inertia is zero. A small
# polar inertia (0.01 kg m) keeps torsion (pi/(2L) sqrt(GJ/I_p) = 497 rad/s) far above the
# band and its centrifugal (propeller) coupling negligible.
blade:
  length: 31.623
  elements: 32
  root: clamped
  sections:
    - EA: 1.0e11          # N
      GA_lag: 1.0e11      # N
      GA_flap: 1.0e11     # N
      GJ: 1.0e6           # N m^2
      EI_flap: 1.0e8      # N m^2
      EI_lag: 1.0e8       # N m^2
      mass: 100.0         # kg/m
      inertia_polar: 0.01   # kg m
