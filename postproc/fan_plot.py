#!/usr/bin/python3
"""Fan (Campbell) diagram from a colibri results file: frequency against rotor speed.

Reads /sweep/omega, /sweep/frequency and /sweep/label (layout: docs/output.md), marks each
mode by its label (flap, lag, torsion, axial), draws the n/rev lines omega = n * Omega and
overlays reference CSV tables: '#' lines are comments, then a header row, then rows whose
first column is the rotor speed [rad/s] and every other column one frequency curve [rad/s].

Run with /usr/bin/python3 (Debian's numpy, matplotlib and h5py; deps.md pitfall 9):
    postproc/fan_plot.py out/sweep.h5 -o fan.png --reference ref.csv --modes 6
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {  # label -> (colour, marker)
    "flap": ("tab:blue", "o"),
    "lag": ("tab:red", "s"),
    "torsion": ("tab:green", "^"),
    "axial": ("tab:purple", "D"),
}
OTHER = ("tab:gray", ".")


def read_sweep(path):
    """omega (n_points,), frequency (n_points, n_modes_max) NaN-padded, labels as str."""
    with h5py.File(path, "r") as f:
        if "sweep" not in f:
            raise SystemExit(f"{path}: no /sweep group (not a colibri results file?)")
        sweep = f["sweep"]
        omega = np.asarray(sweep["omega"][()], dtype=float)
        freq = np.asarray(sweep["frequency"][()], dtype=float)
        if freq.ndim == 1:
            freq = freq.reshape(len(omega), -1)
        if freq.shape[0] != len(omega):
            raise SystemExit(f"{path}: /sweep/frequency has {freq.shape[0]} rows, "
                             f"/sweep/omega {len(omega)}")
        labels = np.full(freq.shape, "", dtype=object)
        if "label" in sweep and freq.size:
            raw = sweep["label"][()].reshape(freq.shape)  # fixed-length bytes, NUL-padded
            for idx, b in np.ndenumerate(raw):
                labels[idx] = b.decode("utf-8", "replace").rstrip("\0")
    return omega, freq, labels


def read_reference(path):
    """x (n,), curves (n, k), column names: NaN where a cell is empty or not a number."""
    rows = []
    header = None
    with open(path, newline="") as f:
        for row in csv.reader(f):
            if not row or row[0].lstrip().startswith("#"):
                continue
            if header is None:
                header = [c.strip() for c in row]
                continue
            values = []
            for cell in row:
                try:
                    values.append(float(cell))
                except ValueError:
                    values.append(math.nan)
            rows.append(values)
    if header is None or not rows:
        raise SystemExit(f"{path}: no header row or no data rows")
    width = len(header)
    data = np.full((len(rows), width), math.nan)
    for i, values in enumerate(rows):
        n = min(width, len(values))
        data[i, :n] = values[:n]
    return data[:, 0], data[:, 1:], header[1:]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results", help="colibri results file (HDF5)")
    p.add_argument("-o", "--output", help="output image (default: RESULTS stem + _fan.png)")
    p.add_argument("--reference", nargs="+", default=[], metavar="CSV",
                   help="reference tables to overlay (black lines, x markers)")
    p.add_argument("--modes", type=int, default=None, metavar="N",
                   help="plot only the N lowest modes of each point")
    p.add_argument("--per-rev", nargs="*", type=float, default=[1, 2, 3, 4, 5, 6], metavar="n",
                   help="n/rev lines omega = n Omega (default 1..6; none to omit)")
    p.add_argument("--hz", action="store_true",
                   help="frequency axis in Hz (rotor speed stays in rad/s)")
    p.add_argument("--title", default=None)
    args = p.parse_args(argv)

    omega, freq, labels = read_sweep(args.results)
    if len(omega) == 0:
        print(f"{args.results}: no sweep points yet; the plot has only the n/rev lines",
              file=sys.stderr)
    if args.modes is not None:
        freq, labels = freq[:, : args.modes], labels[:, : args.modes]
    scale = 1.0 / (2.0 * math.pi) if args.hz else 1.0
    unit = "Hz" if args.hz else "rad/s"

    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    y_max = 0.0
    # Known labels first, in STYLE's order; then any other label, then unlabelled padding.
    order = list(STYLE) + sorted(set(labels.ravel()) - set(STYLE))
    for label in order:
        mask = (labels == label) & np.isfinite(freq)
        if not mask.any():
            continue
        colour, marker = STYLE.get(label, OTHER)
        x = np.broadcast_to(omega[:, None], freq.shape)[mask]
        y = freq[mask] * scale
        y_max = max(y_max, float(y.max()))
        ax.plot(x, y, linestyle="none", marker=marker, color=colour, markersize=5,
                markerfacecolor="none", label=label or "unlabelled")

    line_styles = ["-", "-.", ":", (0, (5, 1, 1, 1))]  # one per reference file
    for i, path in enumerate(args.reference):
        x, curves, _ = read_reference(path)
        name = os.path.basename(path)
        for j in range(curves.shape[1]):
            ok = np.isfinite(x) & np.isfinite(curves[:, j])
            ax.plot(x[ok], curves[ok, j] * scale, color="black", linewidth=0.8, marker="x",
                    markersize=4, linestyle=line_styles[i % len(line_styles)],
                    label=name if j == 0 else None)
            if ok.any():
                y_max = max(y_max, float(np.nanmax(curves[ok, j] * scale)))

    x_lo = 0.0
    x_hi = float(np.nanmax(omega)) if np.isfinite(omega).any() else 1.0
    if x_hi <= x_lo:
        x_hi = x_lo + 1.0
    y_top = 1.08 * y_max if y_max > 0 else None
    xs = np.array([x_lo, x_hi])
    for n in args.per_rev:
        ys = n * xs * scale
        ax.plot(xs, ys, linestyle="--", color="0.6", linewidth=0.8, zorder=0)
        # Label each line at its end, or where it leaves the top of the plot.
        x_end, y_end = x_hi, ys[1]
        if y_top is not None and y_end > y_top:
            x_end, y_end = y_top / (n * scale), y_top
        ax.annotate(f"{n:g}/rev", (x_end, y_end), textcoords="offset points", xytext=(2, -8),
                    fontsize=8, color="0.4")

    ax.set_xlim(x_lo, x_hi * 1.05)
    if y_top is not None:
        ax.set_ylim(0.0, y_top)
    ax.set_xlabel("rotor speed $\\Omega$ [rad/s]")
    ax.set_ylabel(f"frequency [{unit}]")
    ax.set_title(args.title or os.path.basename(args.results))
    ax.grid(True, linewidth=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="best", fontsize=8)
    fig.tight_layout()

    out = args.output or os.path.splitext(args.results)[0] + "_fan.png"
    fig.savefig(out, dpi=150)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
