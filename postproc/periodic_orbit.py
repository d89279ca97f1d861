#!/usr/bin/python3
"""The periodic orbit of a periodic or trim analysis against azimuth.

Reads /points/NNNN/orbit of a colibri HDF5 results file (docs/output.md): azimuth [rad],
flap [rad] (one column per blade: the flap hinge angle of rigid blades, the tip's elevation
above the hub plane of elastic ones), thrust_history [N], power_history [W], and for elastic
blades blade 1's tip_deflection [m] and root_loads [N, N m] (root frame B). Draws the flap
angle of every blade, the rotor thrust and power, and, for elastic blades, blade 1's tip
flap deflection and root flap moment, against the azimuth of blade 1 in degrees; the title
gives the controls and the advance ratio.

Usage: /usr/bin/python3 postproc/periodic_orbit.py RESULTS.h5 [--point K] [-o FILE.png]
"""
import argparse
import math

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
        name = "/points/%04d/orbit" % args.point
        if name not in f:
            raise SystemExit("error: %s has no %s (not a periodic or trim result?)"
                             % (args.results, name))
        o = f[name]
        psi = np.degrees(o["azimuth"][()].ravel())
        flap = np.degrees(o["flap"][()])
        thrust = o["thrust_history"][()].ravel()
        power = o["power_history"][()].ravel()
        tip = o["tip_deflection"][()]
        root = o["root_loads"][()]
        a = {k: float(o.attrs[k]) for k in ("theta0", "theta1c", "theta1s", "advance_ratio")}
    elastic = root.size > 0 and np.all(np.isfinite(root))
    rows = 3 if elastic else 2
    fig, axes = plt.subplots(rows, 1, figsize=(7, 2.6 * rows), sharex=True)
    for b in range(flap.shape[1]):
        axes[0].plot(psi, flap[:, b], label="blade %d" % (b + 1))
    axes[0].set_ylabel("flap angle [deg]")
    axes[0].legend(fontsize="small", ncol=min(4, flap.shape[1]))
    axes[1].plot(psi, thrust / 1e3, color="k", label="thrust")
    axes[1].set_ylabel("rotor thrust [kN]")
    twin = axes[1].twinx()
    twin.plot(psi, power / 1e3, color="tab:red", label="power")
    twin.set_ylabel("power [kW]", color="tab:red")
    if elastic:
        axes[2].plot(psi, tip[:, 2], label="tip flap deflection [m]")
        axes[2].plot(psi, root[:, 4] / 1e3, label="root flap moment [kN m]")
        axes[2].legend(fontsize="small")
    axes[-1].set_xlabel("azimuth of blade 1 [deg]")
    axes[-1].set_xticks(np.arange(0, 361, 90))
    d = math.degrees(1.0)
    fig.suptitle("mu = %.3f, theta0 %.2f deg, theta1c %.2f deg, theta1s %.2f deg"
                 % (a["advance_ratio"], a["theta0"] * d, a["theta1c"] * d, a["theta1s"] * d))
    fig.tight_layout()
    out = args.output or args.results.rsplit(".", 1)[0] + "_orbit.png"
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
