#!/usr/bin/python3
"""Trimmed controls and power against advance ratio (analysis trim_sweep).

Reads every /points/NNNN/orbit of a colibri HDF5 results file (docs/output.md): the
trimmed controls theta0, theta1c, theta1s [rad], the shaft's tilt and roll [rad], the
advance ratio, the mean power [W] and its induced, parasite and profile parts, and whether
the point trimmed; draws the controls (deg, with the shaft angles of a free-flight trim)
and the power split (kW) against the advance ratio. Points that did not trim are drawn
hollow.

Usage: /usr/bin/python3 postproc/trim_sweep.py RESULTS.h5 [-o FILE.png]
"""
import argparse
import math

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def text_attr(attrs, key):
    value = attrs.get(key, b"")
    return value.decode() if isinstance(value, bytes) else str(value)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--output", default=None)
    args = parser.parse_args()
    rows = []
    free_flight = False
    with h5py.File(args.results, "r") as f:
        n = f["/sweep/omega"].shape[0]  # completed points (docs/output.md)
        for k in range(n):
            name = "/points/%04d/orbit" % k
            if name not in f:
                raise SystemExit("error: %s has no %s (not a trim sweep?)" % (args.results, name))
            a = f[name].attrs
            free_flight = free_flight or text_attr(a, "trim_kind") == "free_flight"
            rows.append({"mu": float(a["advance_ratio"]), "theta0": float(a["theta0"]),
                         "theta1c": float(a["theta1c"]), "theta1s": float(a["theta1s"]),
                         "tilt": float(a["shaft_tilt"]), "roll": float(a.get("shaft_roll", 0.0)),
                         "power": float(a["power"]),
                         "induced": float(a.get("induced_power", math.nan)),
                         "parasite": float(a.get("parasite_power", math.nan)),
                         "profile": float(a.get("profile_power", math.nan)),
                         "trimmed": int(a["trimmed"])})
    if not rows:
        raise SystemExit("error: %s holds no points" % args.results)
    rows.sort(key=lambda r: r["mu"])
    mu = [r["mu"] for r in rows]
    d = math.degrees(1.0)
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(6.5, 7.0), sharex=True)
    keys = [("theta0", "theta0"), ("theta1c", "theta1c"), ("theta1s", "theta1s")]
    if free_flight:
        keys += [("tilt", "shaft tilt (forward)"), ("roll", "shaft roll")]
    for key, label in keys:
        ax.plot(mu, [r[key] * d for r in rows], "o-", label=label)
    for r in rows:
        if not r["trimmed"]:
            ax.plot([r["mu"]], [r["theta0"] * d], "o", mfc="white", color="k")
    ax.set_ylabel("trimmed controls [deg]")
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.legend(fontsize="small")
    bx.plot(mu, [r["power"] / 1e3 for r in rows], "o-", color="k", label="total")
    for key, color in (("induced", "tab:blue"), ("parasite", "tab:green"),
                       ("profile", "tab:orange")):
        bx.plot(mu, [r[key] / 1e3 for r in rows], ".--", color=color, label=key)
    bx.set_ylabel("power [kW]")
    bx.set_xlabel("advance ratio mu")
    bx.legend(fontsize="small")
    fig.suptitle(("free-flight" if free_flight else "wind-tunnel") +
                 " trim against advance ratio")
    fig.tight_layout()
    out = args.output or args.results.rsplit(".", 1)[0] + "_trim.png"
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
