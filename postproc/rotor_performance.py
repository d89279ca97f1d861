#!/usr/bin/python3
"""Thrust, power and figure of merit against the swept value (collective or parameter sweeps).

Reads every /points/NNNN of a colibri HDF5 file (docs/output.md): the point's collective
attribute [rad] (a collective_sweep) or its parameter attribute (SI; a parameter_sweep, the
swept key read from the case text in /case/text) and its equilibrium/rotor attributes
(thrust [N], power [W], figure_of_merit), and plots them against it (angles in degrees).

Usage: /usr/bin/python3 postproc/rotor_performance.py RESULTS.h5 [-o FILE.png]
"""
import argparse
import math
import re

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--output", default=None)
    args = parser.parse_args()
    theta, thrust, power, fm = [], [], [], []
    with h5py.File(args.results, "r") as f:
        analysis = f["/case"].attrs.get("analysis", "")
        analysis = analysis.decode() if isinstance(analysis, bytes) else str(analysis)
        key, label, scale = "collective", "collective [deg]", math.degrees(1.0)
        if analysis == "parameter_sweep":
            text = f["/case/text"][()]
            text = text.decode() if isinstance(text, bytes) else str(text)
            found = re.search(r"^\s*parameter:\s*([\w.]+)", text, re.M)
            name = found.group(1) if found else "parameter"
            key = "parameter"
            if name.endswith("_deg"):
                label, scale = name + " [deg]", math.degrees(1.0)
            else:
                label, scale = name + " (SI)", 1.0
        for name in sorted(f["/points"].keys()):
            g = f["/points"][name]
            if "rotor" not in g["equilibrium"]:
                raise SystemExit("%s: point %s has no rotor aerodynamics" % (args.results, name))
            r = g["equilibrium/rotor"]
            theta.append(scale * float(g.attrs[key]))
            thrust.append(float(r.attrs["thrust"]) / 1e3)
            power.append(float(r.attrs["power"]) / 1e3)
            fm.append(float(r.attrs["figure_of_merit"]))
    fig, ax = plt.subplots(3, 1, figsize=(6, 8), sharex=True)
    ax[0].plot(theta, thrust, "o-")
    ax[0].set_ylabel("thrust [kN]")
    ax[1].plot(theta, power, "o-")
    ax[1].set_ylabel("shaft power [kW]")
    ax[2].plot(theta, fm, "o-")
    ax[2].set_ylabel("figure of merit")
    ax[2].set_xlabel(label)
    for a in ax:
        a.grid(True, alpha=0.3)
    fig.tight_layout()
    out = args.output or args.results.rsplit(".", 1)[0] + "_performance.png"
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
