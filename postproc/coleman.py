#!/usr/bin/python3
"""Coleman and damping diagrams of a colibri stability sweep (ground and air resonance).

Three panels against rotor speed: the modal frequencies Im(s) (with the 1/rev line and,
in multiblade coordinates, the lines (1 -+ nu) Omega are what the regressing and advancing
modes follow), the real parts Re(s) and the damping ratios. Each tracked mode (the sweep's
/sweep/track, followed by the modal assurance criterion) is one line, coloured by the kind
it has most often; the unstable bands (/stability, located by bisection) are shaded.
Frequencies are those of the sweep's frame: seen from the fixed frame for
eigen.frame multiblade, from the rotating hub frame otherwise (/case attribute frame).

Run with /usr/bin/python3 (Debian's numpy, matplotlib and h5py):
    postproc/coleman.py hammond1974_ground_resonance_undamped.h5 -o coleman.png
"""
import argparse
import collections
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"hub": "tab:green", "lag regressing": "tab:red", "lag advancing": "tab:blue",
           "lag collective": "tab:orange", "lag differential": "tab:purple",
           "flap": "tab:blue", "lag": "tab:red", "torsion": "tab:olive", "inflow": "tab:cyan"}


def read(path):
    with h5py.File(path, "r") as f:
        if "sweep" not in f:
            raise SystemExit(f"{path}: no /sweep group (not a colibri results file?)")
        s = f["sweep"]
        omega = np.asarray(s["omega"][()], dtype=float)
        shape = (len(omega), -1)
        real = np.asarray(s["real"][()], dtype=float).reshape(shape)
        imag = np.asarray(s["imag"][()], dtype=float).reshape(shape)
        zeta = np.asarray(s["damping_ratio"][()], dtype=float).reshape(shape)
        if "track" not in s:
            raise SystemExit(f"{path}: no /sweep/track (written by colibri 0.1 with mode tracking)")
        track = np.asarray(s["track"][()], dtype=float).reshape(shape)
        raw = s["label"][()].reshape(real.shape)
        labels = np.vectorize(lambda b: b.decode("utf-8", "replace").rstrip("\0"))(raw) \
            if raw.size else np.zeros(real.shape, dtype=str)
        frame = "rotating"
        if "case" in f and "frame" in f["case"].attrs:
            frame = f["case"].attrs["frame"]
            frame = frame.decode() if isinstance(frame, bytes) else str(frame)
        bands = []
        if "stability" in f:
            w = np.asarray(f["stability/omega"][()], dtype=float)
            up = np.asarray(f["stability/becomes_unstable"][()], dtype=float)
            start = omega[0] if len(omega) else 0.0
            unstable = False
            # A sweep that starts unstable: its first boundary makes it stable again.
            if len(up) and up[0] == 0.0:
                unstable = True
            for wi, ui in zip(w, up):
                if ui == 1.0:
                    start, unstable = wi, True
                elif unstable:
                    bands.append((start, wi))
                    unstable = False
            if unstable:
                bands.append((start, omega[-1]))
    return omega, real, imag, zeta, track, labels, frame, bands


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results", help="colibri results file (HDF5) of a fan_plot sweep")
    p.add_argument("-o", "--output", help="output image (default: RESULTS stem + _coleman.png)")
    p.add_argument("--title", default=None)
    args = p.parse_args(argv)

    omega, real, imag, zeta, track, labels, frame, bands = read(args.results)
    if len(omega) == 0:
        raise SystemExit(f"{args.results}: no sweep points")
    # Zero roots (free hinges at rest) have no meaningful damping ratio.
    size = np.hypot(real, imag)
    zeta = np.where(size > 1e-6 * np.nanmax(size), zeta, np.nan)
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 9.0), sharex=True)
    # One thin line per tracked mode; markers coloured by each point's own label (a mode
    # can change character along its track, e.g. through a coalescence).
    tracks = sorted({int(t) for t in track[np.isfinite(track)]})
    for t in tracks:
        mask = track == t
        rows = np.nonzero(mask.any(axis=1))[0]
        cols = [np.nonzero(mask[r])[0][0] for r in rows]
        x = omega[rows]
        for ax, values in zip(axes, (imag, real, zeta)):
            ax.plot(x, values[rows, cols], "-", color="0.55", linewidth=0.8, zorder=1)
    kinds = [k for k in COLOURS if (labels == k).any()] + sorted(
        set(labels[np.isfinite(real)].ravel()) - set(COLOURS) - {""})
    for kind in kinds:
        mask = (labels == kind) & np.isfinite(real)
        x = np.broadcast_to(omega[:, None], real.shape)[mask]
        for i, (ax, values) in enumerate(zip(axes, (imag, real, zeta))):
            ax.plot(x, values[mask], "o", color=COLOURS.get(kind, "0.3"), markersize=3,
                    zorder=2, label=kind if i == 0 else None)
    xs = np.array([0.0, omega.max()])
    axes[0].plot(xs, xs, "--", color="0.6", linewidth=0.8, zorder=0, label="1/rev")
    for ax in axes:
        for lo, hi in bands:
            ax.axvspan(lo, hi, color="tab:red", alpha=0.12, linewidth=0)
        ax.grid(True, linewidth=0.3)
    axes[1].axhline(0.0, color="black", linewidth=0.6)
    axes[2].axhline(0.0, color="black", linewidth=0.6)
    seen = "fixed frame (multiblade coordinates)" if frame == "multiblade" else "rotating frame"
    axes[0].set_ylabel(f"frequency Im(s) [rad/s]\n{seen}")
    axes[1].set_ylabel("real part Re(s) [1/s]")
    axes[2].set_ylabel("damping ratio")
    axes[2].set_xlabel("rotor speed $\\Omega$ [rad/s]")
    axes[0].set_ylim(bottom=0.0)
    title = args.title or os.path.basename(args.results)
    if bands:
        title += "\nunstable: " + ", ".join(f"{lo:.3f}-{hi:.3f} rad/s" for lo, hi in bands)
    axes[0].set_title(title, fontsize=10)
    axes[0].legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    out = args.output or os.path.splitext(args.results)[0] + "_coleman.png"
    fig.savefig(out, dpi=150)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
