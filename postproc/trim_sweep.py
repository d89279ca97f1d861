#!/usr/bin/python3
"""Trimmed controls and power against advance ratio (analysis trim_sweep).

Reads every /points/NNNN/orbit of a colibri HDF5 results file (docs/output.md): the
trimmed controls theta0, theta1c, theta1s [rad], the advance ratio, the mean power [W]
and thrust [N], and whether the point trimmed; draws the controls (deg) and the power
(kW) against the advance ratio. Points that did not trim are drawn hollow.

Usage: /usr/bin/python3 postproc/trim_sweep.py RESULTS.h5 [-o FILE.png]
"""
import argparse
import math

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--output", default=None)
    args = parser.parse_args()
    rows = []
    with h5py.File(args.results, "r") as f:
        n = f["/sweep/omega"].shape[0]  # completed points (docs/output.md)
        for k in range(n):
            name = "/points/%04d/orbit" % k
            if name not in f:
                raise SystemExit("error: %s has no %s (not a trim sweep?)" % (args.results, name))
            a = f[name].attrs
            rows.append((float(a["advance_ratio"]), float(a["theta0"]), float(a["theta1c"]),
                         float(a["theta1s"]), float(a["power"]), int(a["trimmed"])))
    if not rows:
        raise SystemExit("error: %s holds no points" % args.results)
    rows.sort()
    mu = [r[0] for r in rows]
    d = math.degrees(1.0)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(6.5, 6.5), sharex=True)
    for col, label in ((1, "theta0"), (2, "theta1c"), (3, "theta1s")):
        ax.plot(mu, [r[col] * d for r in rows], "o-", label=label)
    for r in rows:
        if not r[5]:
            ax.plot([r[0]], [r[1] * d], "o", mfc="white", color="k")
    ax.set_ylabel("trimmed controls [deg]")
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.legend(fontsize="small")
    bx.plot(mu, [r[4] / 1e3 for r in rows], "o-", color="tab:red")
    bx.set_ylabel("power [kW]")
    bx.set_xlabel("advance ratio mu")
    fig.suptitle("wind-tunnel trim against advance ratio")
    fig.tight_layout()
    out = args.output or args.results.rsplit(".", 1)[0] + "_trim.png"
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
