#!/usr/bin/python3
"""Floquet stability of a colibri floquet or floquet_sweep result.

Reads every /points/NNNN of the HDF5 results file (docs/output.md): the point's omega and
swept parameter (attributes) and its modes (modes/real, modes/imag: the characteristic
exponents eta, Re in 1/s and the resolved frequency in rad/s). Draws the frequencies and the
decay rates Re(eta) against the swept value (a Coleman-style diagram; the 1/2 rev and
1/rev lines dashed), and the Floquet multipliers z = exp(eta T), T = 2 pi / omega, with
their conjugates, in the complex plane with the unit circle (outside it: unstable).

Usage: /usr/bin/python3 postproc/floquet.py RESULTS.h5 [-o FILE.png]
"""
import argparse
import re

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("-o", "--output", default=None)
    args = parser.parse_args()
    with h5py.File(args.results, "r") as f:
        text = f["/case/text"][()]
        text = text.decode() if isinstance(text, bytes) else str(text)
        found = re.search(r"^\s*parameter:\s*([\w.]+)", text, re.M)
        name = found.group(1) if found else None
        n = f["/sweep/omega"].shape[0]
        rows = []
        for k in range(n):
            g = f["/points/%04d" % k]
            omega = float(g.attrs["omega"])
            x = float(g.attrs["parameter"]) if name else float(k)
            rows.append((x, omega, g["modes/real"][()], g["modes/imag"][()]))
    if not rows:
        raise SystemExit("error: %s holds no points" % args.results)
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(13, 4))
    for x, omega, re_, im_ in rows:
        a1.plot([x] * len(im_), im_, "o", color="tab:blue", ms=4)
        a2.plot([x] * len(re_), re_, "o", color="tab:red", ms=4)
        z = np.exp((re_ + 1j * im_) * 2 * np.pi / omega)
        a3.plot(z.real, z.imag, "o", ms=4, color=plt.cm.viridis(x / max(r[0] for r in rows)
                                                               if max(r[0] for r in rows) else 0))
        a3.plot(z.real, -z.imag, "o", ms=4, mfc="none",
                color=plt.cm.viridis(x / max(r[0] for r in rows) if max(r[0] for r in rows) else 0))
    omega = rows[0][1]
    xs = [r[0] for r in rows]
    for m in (0.5, 1.0):
        a1.plot([min(xs), max(xs)], [m * omega, m * omega], "--", color="0.6", lw=0.8)
    a1.set_ylabel("frequency [rad/s]")
    a2.axhline(0.0, color="k", lw=0.8)
    a2.set_ylabel("Re(eta) [1/s] (> 0: unstable)")
    for a in (a1, a2):
        a.set_xlabel(name or "point")
    t = np.linspace(0, 2 * np.pi, 200)
    a3.plot(np.cos(t), np.sin(t), color="k", lw=0.8)
    a3.set_aspect("equal")
    a3.set_xlabel("Re z")
    a3.set_ylabel("Im z")
    a3.set_title("multipliers (colour: swept value)")
    fig.suptitle("Floquet analysis")
    fig.tight_layout()
    out = args.output or args.results.rsplit(".", 1)[0] + "_floquet.png"
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
