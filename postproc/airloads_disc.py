#!/usr/bin/python3
"""Blade 1's sectional airloads over the rotor disc (an "airloads disc").

Reads /points/NNNN/orbit of a colibri HDF5 results file (docs/output.md) from a periodic or
trim analysis of elastic blades: azimuth [rad] (rows), airload_radius [m] (the stations,
root to tip) and airload_m2cn, airload_m2cm (rows x stations: M^2 c_n and M^2 c_m, M the
station's Mach number, c_n the force coefficient normal to the chord). Draws both as filled
contours over radius and azimuth, seen from above with the flight direction up: azimuth 0
at the tail, 90 deg on the advancing side (right), the radius from the shaft. The title
gives the advance ratio and the controls.

Usage: /usr/bin/python3 postproc/airloads_disc.py RESULTS.h5 [--point K] [-o FILE.png]
"""
import argparse
import math
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--point", type=int, default=0, help="sweep point (default 0)")
    parser.add_argument("-o", "--output", default=None)
    args = parser.parse_args()
    with h5py.File(args.results, "r") as f:
        name = f"points/{args.point:04d}/orbit"
        if name not in f:
            sys.exit(f"{args.results}: no {name} (not a periodic or trim analysis?)")
        o = f[name]
        if "airload_m2cn" not in o:
            sys.exit(f"{args.results}: {name} has no sectional airloads (rigid blades carry none)")
        psi = o["azimuth"][:, 0]
        r = o["airload_radius"][:, 0]
        m2cn = o["airload_m2cn"][:]
        m2cm = o["airload_m2cm"][:]
        mu = float(o.attrs["advance_ratio"])
        controls = [math.degrees(float(o.attrs[k])) for k in ("theta0", "theta1c", "theta1s")]
    R, P = np.meshgrid(r, psi)
    fig, axes = plt.subplots(1, 2, subplot_kw={"projection": "polar"}, figsize=(11, 5.2))
    for ax, values, label in ((axes[0], m2cn, "M$^2$ c$_n$"), (axes[1], m2cm, "M$^2$ c$_m$")):
        ax.set_theta_zero_location("S")  # azimuth 0 at the tail, flight direction up
        ax.set_theta_direction(1)        # counter-clockwise seen from above
        levels = np.linspace(values.min(), values.max(), 21) if values.max() > values.min() else 3
        c = ax.contourf(P, R, values, levels=levels, cmap="viridis")
        fig.colorbar(c, ax=ax, shrink=0.8, pad=0.1)
        ax.set_title(label)
        ax.set_rlim(0.0, r.max())
        ax.set_yticklabels([])
    fig.suptitle(f"blade 1 airloads, mu = {mu:.3f}; theta0 {controls[0]:.2f}, theta1c "
                 f"{controls[1]:.2f}, theta1s {controls[2]:.2f} deg (advancing side right)")
    out = args.output or args.results.rsplit(".", 1)[0] + "_airloads.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
