# Lag damper sweep at a fixed rotor speed (rotor issue): the isotropic ground-resonance
# rotor (4 lag-hinged rigid blades of 50 kg and 5 m, hinge offset 0.3 m, hub of 1800 kg on
# 3.2e5 N/m and 2530 N s/m) at 18 rad/s, inside its unstable band, with the lag damper of
# every blade swept from 0 to 8000 N m s/rad.
# What it models: each point its own model (analysis parameter_sweep), the modes in the
# rotating hub frame; the change of stability located by bisection on the damper.
# What to expect: unstable with weak dampers (the regressing lag mode), stable beyond a
# damper of about 4662 N m s/rad (the "stability boundary" line of the summary);
# tests/verification_multiblade.cpp checks it against the independent multiblade model.
# Run:  colibri run cases/ground_resonance_damper_sweep.yaml
title: "Isotropic ground resonance at 18 rad/s, lag damper sweep"
analysis: parameter_sweep
omega: 18.0                # rad/s
sweep:
  parameter: rotor.rigid_blade.damper
  range: {from: 0.0, to: 8000.0, points: 17}   # N m s/rad
rotor:
  blades: 4
  rigid_blade:
    hinge: lag
    hinge_offset: 0.3      # m
    length: 5.0            # m, hinge to tip
    mass: 50.0             # kg
  hub:
    mass: 1800.0           # kg, without the blades
    stiffness: 3.2e5       # N/m
    damping: 2530.0        # N s/m
eigen:
  modes: 8
output:
  file: ground_resonance_damper_sweep.h5
