// The commented case printed by `colibri template`. It is a valid case (a test reads it back
// through read_case), so every default and range written here is checked against the reader.
#include "io/case_reader.hpp"

namespace colibri {

std::string case_template() {
  return R"yaml(# colibri case file: every key, with its default, unit, accepted range and meaning.
# SI units throughout; keys ending in _deg are in degrees (converted to radians on input).
# Check a case with `colibri check CASE`. Full reference: docs/case_schema.md.
#
# Section frame S: axis 1 along the blade reference line (span), axis 2 in the rotor plane
# towards the leading edge (lag), axis 3 normal to it (flap). Offsets are given as
# [lag, flap] = components along axes 2 and 3.

title: "Two-station rotating cantilever"  # optional text, default ""

analysis: fan_plot   # required: equilibrium | eigen | fan_plot | collective_sweep |
                     #   parameter_sweep | march
                     #   equilibrium: static equilibrium in the rotating hub frame at omega
                     #   eigen:       equilibrium at omega, then the modes about it
                     #   fan_plot:    eigen at every rotor speed of the sweep
                     #   collective_sweep: eigen at omega for every collective of the sweep
                     #                (sweep: collective_deg: [list] or collective_deg_range:
                     #                {from, to, points}; needs aerodynamics)
                     #   parameter_sweep: eigen at omega for every value of one case
                     #                parameter (sweep: parameter: NAME, values: [list] or
                     #                range: {from, to, points}, in the parameter's case
                     #                unit; NAME one of rotor.collective_deg,
                     #                rotor.rigid_blade.damper, rotor.rigid_blade.spring,
                     #                rotor.hub.damping, rotor.hub.stiffness, rotor.hub.mass);
                     #                changes of stability located by bisection
                     #   march:       time integration under the speed history `speed`
                     #                (keys `speed` and `march`, accepted only then):
# speed:             # march only, required there: rotor speed history Omega(t)
#   profile: constant  # constant | ramp | spin_up, default constant
#                      #   ramp: Omega = omega t / time, then omega
#                      #   spin_up: (omega/time) (t - (time/2 pi) sin(2 pi t/time)), then omega
#   omega: 6.0       # rad/s, >= 0, required: the constant or final rotor speed
#   time: 15.0       # s, > 0, required by ramp and spin_up (not accepted by constant)
# march:             # march only, required there
#   t_end: 25.0      # s, > 0, required: end time
#   dt: 0.005        # s, in (0, t_end], required: time step (at most 1e8 steps)
#   rho_inf: 0.8     # 0..1, default 0.8: spectral radius at infinite frequency (1: no
#                    # numerical dissipation, 0: the most)
#   start: equilibrium  # equilibrium | rest, default equilibrium: start from the static
#                    # equilibrium at the t = 0 speed and loads, or from the blade at rest
#   output_every: 1  # integer >= 1, default 1: steps between recorded instants
#   flush_every: 100 # integer >= 1, default 100: records between HDF5 flushes
#   tolerance: 1.0e-8   # dimensionless, in (0, 0.01], default 1e-8: Newton tolerance on
#                    # the position error relative to the model size
#   initial:         # optional, rigid rotors: disturbances of generalized coordinates
#     - {coordinate: hub.x, value: 0.01}  # label (blade<k>.lag|flap, hub.x, hub.y); rad or m

# omega: 0.0         # rad/s, >= 0, default 0: rotor speed (equilibrium and eigen only;
                     # a fan_plot takes its speeds from sweep)

sweep:               # required for fan_plot, not accepted otherwise; exactly one of:
  omega_range: {from: 0.0, to: 12.0, points: 13}
                     # rad/s: `points` (integer 2..100000) equally spaced speeds,
                     # from `from` (>= 0) to `to` (> from), both ends included
  # omega: [0.0, 4.0, 8.0, 12.0]   # rad/s: an explicit list, >= 1 entries, each >= 0

rotor:               # required
  blades: 1          # integer >= 1, default 1: identical blades, equally spaced in azimuth
  hub_radius: 0.0    # m, >= 0, default 0: blade root offset from the shaft axis
  precone_deg: 0.0   # deg, -30..30, default 0: precone angle, positive tip up
  collective_deg: 0.0  # deg, -90..90, default 0: blade root pitch about the span axis,
                     # nose up (rotates the whole blade, structure included; rigid blades:
                     # the pitch of their aerodynamic sections)
  # cyclic_cos_deg: 0.0  # deg, -30..30, default 0: swashplate theta_1c (rigid blades with
  #                  # aerodynamics, or elastic blades with a pitch hinge; analysis march
  #                  # only): pitch theta_0 + theta_1c cos psi
  # cyclic_sin_deg: 0.0  # deg, -30..30, default 0: theta_1s (+ theta_1s sin psi)
  # rigid_blade:      # instead of `blade`: a rigid blade on a hinge (no hub_radius,
  #                  # precone_deg or loads with it)
  #   hinge: lag     # lag | flap, required
  #   hinge_offset: 0.3  # m, >= 0, default 0: hinge distance from the shaft
  #   length: 5.0    # m, > 0: hinge to tip, a uniform rod (required with aerodynamics);
  #                  # or, instead, both moments below
  #   first_moment: 125.0   # kg m, > 0: S = int s dm about the hinge
  #   second_moment: 416.7  # kg m^2, >= first_moment^2 / mass: I = int s^2 dm
  #   mass: 50.0     # kg, > 0, required: the blade's mass
  #   spring: 0.0    # N m/rad, >= 0, default 0: hinge spring
  #   damper: 0.0    # N m s/rad, >= 0, default 0: hinge (lag) damper (slope below the knee)
  #   damper_law: linear   # linear | piecewise_linear, default linear
  #   damper_knee_rate: 0.02  # rad/s, > 0, required with piecewise_linear: knee of the law
  #   damper_post_knee: 300.0 # N m s/rad, >= 0, required with piecewise_linear: slope beyond
  # blade_changes:   # optional: blades made different (damper failure studies); refused
  #                  # where it makes the rotor periodic
  #   - {blade: 2, damper: 0.0, spring: 0.0}  # blade 1..blades; damper, spring as above
  #   - {blade: 3, hinge: lag, damper: 0.0}   # elastic blades: hinge, the type of one of
  #                                           # the blade's hinges (optional if it has one)
  # hub:             # optional: the hub on in-plane springs and dampers in the
  #                  # non-rotating frame; each value a number (x and y) or a list [x, y]
  #                  # (a list: rigid_blade only; elastic blades need an isotropic hub)
  #   mass: 1800.0   # kg, > 0, required: hub/airframe mass without the blades
  #   stiffness: 3.2e5   # N/m, > 0, required
  #   damping: 0.0   # N s/m, >= 0, default 0
  #   tilt_inertia: 4000.0    # kg m^2, > 0, elastic blades only: the hub rolls and pitches
  #                           # with the airframe (inertia about its centre of mass)
  #   tilt_stiffness: 2.5e6   # N m/rad, > 0, required with tilt_inertia
  #   tilt_damping: 0.0       # N m s/rad, >= 0, default 0
  #   centre_below_hub: 0.0   # m, >= 0, default 0: the airframe's centre of mass below the hub
  blade:             # required: a map as below, or the path of a blade file (text, relative
                     # to this case file's directory) whose only top-level key is `blade:`
    length: 10.0     # m, > 0, required: length of the blade reference line
    elements: 16     # integer 1..10000, required: three-node beam elements (2 elements + 1
                     # nodes, spaced at least 1e-9 m apart)
    root: clamped    # clamped | free, default clamped (free: a free-free beam)
    curvature_flap: 0.0  # 1/m, default 0: initial curvature of the reference line about axis 2
    curvature_lag: 0.0   # 1/m, default 0: initial curvature about axis 3
    # hinges:        # optional, root to tip (none: hingeless); each splits the blade at an
    #                # element boundary and joins the parts by a revolute joint
    #   - type: flap   # flap | lag | pitch | spherical, required (spherical: flap and lag
    #                  # free, the pitch through its spring, the pitch link; alone at its station)
    #     station: 0.0 # m, 0 <= station < length, default 0: a multiple of length / elements
    #     spring: 0.0  # N m/rad, >= 0, default 0 (pitch with control link: > 0, the
    #                  # pitch-link stiffness towards the swashplate command)
    #     spring_law: linear  # linear | piecewise_linear, default linear (a flap stop)
    #     spring_knee_deg: 2.0    # deg, in (0, 90], required with piecewise_linear
    #     spring_post_knee: 2.0e5 # N m/rad, >= 0, required with piecewise_linear
    #     damper: 0.0  # N m s/rad, >= 0, default 0 (a lag damper on a lag hinge)
    #     damper_law: linear  # linear | piecewise_linear, default linear (relief valve)
    #     damper_knee_rate: 0.02  # rad/s, > 0, required with piecewise_linear
    #     damper_post_knee: 300.0 # N m s/rad, >= 0, required with piecewise_linear
    #     control: link  # pitch only: link | prescribed, default link
    # masses:       # optional: rigid bodies on nodes (tip weights, balance masses)
    #   - {station: 10.0, mass: 20.0, offset: [0.0, 0.05, 0.0], inertia: [0.2, 0.0, 0.0]}
    #                # m (a node: a multiple of length / (2 elements)), kg > 0, m (section
    #                # frame), kg m^2 >= 0 (polar, flap, lag about the body's centre of mass)
    # kink: {station: 8.0, sweep_deg: 20.0, droop_deg: 0.0}  # optional: sweep (aft) and
    #                # droop (down) outboard of station (an element boundary, inside the blade)
    sections:        # required list of >= 1 sections, properties about the reference line.
                     # One entry: a uniform blade (its r is optional and must be 0).
                     # Several: r strictly increasing, the first at 0, the last at length
                     # (both within 1e-9 length).
      - r: 0.0       # m: span station along the reference line
        # Stiffness: either the six engineering properties (all required) and two offsets...
        EA: 1.0e9        # N, > 0: axial stiffness, acting at the elastic axis
        GA_lag: 3.0e8    # N, > 0: shear stiffness along axis 2, at the shear centre
        GA_flap: 3.0e8   # N, > 0: shear stiffness along axis 3, at the shear centre
        GJ: 2.0e5        # N m^2, > 0: torsional stiffness, about the shear centre
        EI_flap: 1.0e5   # N m^2, > 0: bending stiffness about axis 2 (flap deflection)
        EI_lag: 2.0e6    # N m^2, > 0: bending stiffness about axis 3 (lag deflection)
        elastic_axis: [0.0, 0.0]  # m, default [0, 0]: [lag, flap] offset of the
                                  # tension and bending centre from the reference line
        shear_centre: [0.0, 0.0]  # m, default [0, 0]: [lag, flap] offset of the shear centre
        # ...or a full symmetric positive definite 6x6 about the reference line (not together
        # with the eight keys above), strain order (nu1, nu2, nu3, kappa1, kappa2, kappa3),
        # units N (rows/columns 1-3), N m (coupling), N m^2 (rows/columns 4-6):
        # stiffness_matrix:
        #   - [1.0e9, 0,     0,     0,     0,     0    ]
        #   - [0,     3.0e8, 0,     0,     0,     0    ]
        #   - [0,     0,     3.0e8, 0,     0,     0    ]
        #   - [0,     0,     0,     2.0e5, 0,     0    ]
        #   - [0,     0,     0,     0,     1.0e5, 0    ]
        #   - [0,     0,     0,     0,     0,     2.0e6]
        mass: 10.0       # kg/m, > 0, required: mass per unit length
        cg: [0.0, 0.0]   # m, default [0, 0]: [lag, flap] offset of the centre of mass
        inertia_flap: 0.01  # kg m, >= 0, default 0: rotary inertia per unit length about
                            # axis 2, through the centre of mass
        inertia_lag: 0.2    # kg m, >= 0, default 0: the same about axis 3
        # inertia_polar: 0.21  # kg m, > 0, default inertia_flap + inertia_lag: the same
                               # about axis 1; the final value must be > 0
        twist_deg: 0.0   # deg, default 0: pretwist, rotation of the section about axis 1
      - r: 10.0
        EA: 1.0e9
        GA_lag: 3.0e8
        GA_flap: 3.0e8
        GJ: 2.0e5
        EI_flap: 1.0e5
        EI_lag: 2.0e6
        mass: 10.0
        inertia_flap: 0.01
        inertia_lag: 0.2
        twist_deg: -8.0

loads:               # optional list, default none: dead (fixed-direction) loads,
                     # components in the blade root frame
  - r: 10.0          # m, 0..length, required: span station (the load goes to the nearest node)
    force: [0.0, 0.0, 0.0]   # N, default [0, 0, 0]
    moment: [0.0, 0.0, 0.0]  # N m, default [0, 0, 0]
    history:         # optional, default constant: time history multiplying the load
      type: constant # constant | harmonic | pulse (required when history is given)
      # frequency: 12.0  # rad/s, >= 0: harmonic cos(frequency t + phase) (harmonic only)
      # phase_deg: 0.0   # deg, default 0 (harmonic only)
      # t_on: 0.0        # s, >= 0: pulse on for t_on <= t < t_off (pulse only, required)
      # t_off: 0.1       # s, > t_on (pulse only, required)

# aerodynamics:      # optional: quasi-steady strip theory on the beams or the rigid blades
#                    # (rigid blades: inflow none or uniform, no hub; sections' r from the
#                    # hinge; none without it)
#   inflow: uniform  # none | uniform | linear | bemt | pitt_peters, default uniform:
#                    # Glauert momentum inflow as an unknown (uniform), with linear
#                    # gradients (linear), blade-element momentum solved station by station
#                    # (bemt, hover/axial), or Pitt-Peters three-state dynamic inflow
#   tip_loss: false  # true | false, default false: Prandtl tip loss (bemt only)
#   stations: 2      # integer 1..20, default 2: Gauss points per node volume (rigid
#                    # blades: over the whole aerodynamic span)
#   root_cutout: 0.0 # m, >= 0, default 0: radius from the shaft where the airfoil begins
#   air: {altitude: 0.0}   # ISA altitude, m, -1000..11000; or {density: 1.225 (kg/m^3, > 0),
#                    # speed_of_sound: 340.294 (m/s, > 0)}, the defaults
#   flight: {climb_velocity: 0.0, forward_velocity: 0.0, shaft_tilt_deg: 0.0}
#                    # m/s (finite), m/s (>= 0; not with bemt), deg forward tilt (-90..90)
#   linear_inflow: {kx: 1.2, ky: 0.0}   # linear only: v_i = v_0 (1 + kx x/R + ky y/R),
#                    # x downstream, y to the advancing side; each in -10..10
#   sections:        # required: one map (uniform) or a span table from r = 0 to length
#     - {r: 0.0, chord: 0.6, ac_offset: 0.0, airfoil: ../airfoils/naca0012.c81}
#                    # r: m, span station; chord: m, > 0; ac_offset: m, aerodynamic centre
#                    # ahead of the reference line, default 0; airfoil: C81 file, relative
#                    # to this case file (blended linearly between two stations)

equilibrium:         # optional: Newton with continuation on the load factor
  steps: 1           # integer >= 1, default 1: initial number of continuation steps
  max_steps: 64      # integer >= steps, default 64: give up after this many (cut) steps
  tolerance: 1.0e-10 # dimensionless, in (0, 0.01], default 1e-10: on the scaled residual
  max_iterations: 30 # integer >= 1, default 30: Newton iterations per continuation step

eigen:               # optional
  modes: 10          # integer 1..500, default 10: number of modes
  target: 0.0        # rad/s, >= 0, default 0: shift-invert target frequency
  frame: auto        # auto | rotating | multiblade, default auto: coordinates of the modes:
                     # rotating (hub frame H; time-invariant on an isotropic hub) or
                     # multiblade (identical rigid blades, the hub in the fixed frame;
                     # frequencies seen from the fixed frame); auto: multiblade for an
                     # anisotropic hub, rotating otherwise
  neutral_damping_ratio: 0.0  # 0..0.01, default 0: damping ratios within +- this count as
                     # neutral in stability verdicts and boundaries (the finite-volume
                     # beam's own O(h^2) damping of coupled modes; 0: rounding only)

output:              # optional
  file: results.h5   # text, default "" (no results file): HDF5 results file; a relative
                     # path is used as written (relative to the working directory)
)yaml";
}

}  // namespace colibri
