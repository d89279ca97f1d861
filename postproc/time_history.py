#!/usr/bin/python3
"""Time history of one blade from a colibri time-march file: tip deflection and root loads.

Reads /history/time, /history/azimuth, /history/tip_deflection (n, n_blades, 3) and
/history/root_loads (n, n_blades, 6) (layout: docs/output.md, "Time-history file") and draws
three stacked panels against time [s] or revolutions (azimuth / 2 pi):
  1. tip deflection in the blade root frame B: lead-lag y, flap z, axial x [m]
  2. root force on the blade, B: Fx, Fy, Fz [N]
  3. root moment on the blade, B: Mx, My, Mz [N m]
It works on a file whose run is still going or was killed: it reads the complete records,
/history@records (a read that races a flush of the running march may fail; run it again).

Run with /usr/bin/python3 (Debian's numpy, matplotlib and h5py; deps.md pitfall 9):
    postproc/time_history.py out/march.h5 -o march.png --blade 0 --x revs
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_history(path):
    """time (n,), azimuth (n,), tip (n, n_blades, 3), loads (n, n_blades, 6), thrust (n,) or None.

    n is the number of complete records, /history@records: a run killed (or still running)
    while flushing may leave datasets with more rows, partly written; those are ignored.
    """
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise SystemExit(f"{path}: cannot open as HDF5: {e}")
    with f:
        if "history" not in f or "time" not in f["history"]:
            raise SystemExit(f"{path}: no /history/time (not a colibri time-history file?)")
        h = f["history"]
        n = int(h.attrs.get("records", len(h["time"])))
        if n == 0 or "tip_deflection" not in h or "root_loads" not in h:
            raise SystemExit(f"{path}: no records written yet")
        time = np.asarray(h["time"][:n], dtype=float)
        azimuth = np.asarray(h["azimuth"][:n], dtype=float)
        tip = np.asarray(h["tip_deflection"][:n], dtype=float)
        loads = np.asarray(h["root_loads"][:n], dtype=float)
        thrust = np.asarray(h["thrust"][:n], dtype=float) if "thrust" in h else None
        coords, labels = None, []
        if "coordinates" in h:  # generalized coordinates (rigid blades, hub, inflow)
            coords = np.asarray(h["coordinates"][:n], dtype=float)
            raw = h["coordinates"].attrs.get("labels", "")
            labels = (raw.decode() if isinstance(raw, bytes) else str(raw)).split()
    return time, azimuth, tip, loads, thrust, coords, labels


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Tip deflection and root loads of one blade against time or revolutions.")
    parser.add_argument("history", metavar="FILE.h5", help="colibri time-history file")
    parser.add_argument("-o", "--output", help="image file (format from the extension); "
                        "default FILE_blade<K>.png next to the input")
    parser.add_argument("--blade", type=int, default=0, metavar="K",
                        help="blade index, from 0 (default 0)")
    parser.add_argument("--x", choices=("time", "revs"), default="time",
                        help="abscissa: time [s] or revolutions = azimuth / 2 pi (default time)")
    parser.add_argument("--title", help="figure title (default: file name and blade)")
    args = parser.parse_args(argv)

    time, azimuth, tip, loads, thrust, coords, labels = read_history(args.history)
    # Rigid blades have no root loads (NaN): their hinge angles and the hub instead.
    rigid = coords is not None and np.all(np.isnan(loads))
    aero = thrust is not None and np.any(thrust != 0.0)
    n_blades = tip.shape[1]
    if not 0 <= args.blade < n_blades:
        raise SystemExit(f"{args.history}: --blade {args.blade} out of range, the file has "
                         f"{n_blades} blade(s) (0 to {n_blades - 1})")
    k = args.blade
    if args.x == "revs":
        x, xlabel = azimuth / (2 * math.pi), "revolutions (azimuth / 2$\\pi$)"
    else:
        x, xlabel = time, "time [s]"

    # Elastic blades on hinges: the blade's hinge angles (labels bladeK.<type>_hinge.angle).
    hinge_cols = [] if rigid else [j for j, label in enumerate(labels)
                                   if label.startswith(f"blade{k + 1}.") and label.endswith(".angle")]
    rows = 3 + (1 if aero else 0) + (1 if hinge_cols else 0)
    fig, axes = plt.subplots(rows, 1, sharex=True, figsize=(8, 3 * rows), constrained_layout=True)
    ax = axes[0]
    ax.plot(x, tip[:, k, 1], color="tab:red", label="lead-lag $u_y$")
    ax.plot(x, tip[:, k, 2], color="tab:blue", label="flap $u_z$")
    ax.plot(x, tip[:, k, 0], color="tab:gray", label="axial $u_x$")
    ax.set_ylabel("tip deflection [m]")
    ax.legend(loc="best", fontsize="small")

    colours = ("tab:gray", "tab:red", "tab:blue")
    if rigid:
        for j, label in enumerate(labels):
            ax = axes[1] if label.startswith("hub") else axes[2]
            ax.plot(x, coords[:, j], label=label)
        axes[1].set_ylabel("hub displacement [m]")
        axes[2].set_ylabel("hinge angles [rad]")
        for ax in axes[1:3]:
            if ax.get_legend_handles_labels()[0]:
                ax.legend(loc="best", fontsize="small")
    for ax, offset, name, unit in (() if rigid else ((axes[1], 0, "F", "N"), (axes[2], 3, "M", "N m"))):
        for j, axis in enumerate("xyz"):
            ax.plot(x, loads[:, k, offset + j], color=colours[j], label=f"${name}_{axis}$")
        ax.set_ylabel(f"root {'force' if name == 'F' else 'moment'} [{unit}]")
        ax.legend(loc="best", fontsize="small")
    if aero:  # rotor thrust (aerodynamics)
        axes[3].plot(x, thrust / 1e3, color="tab:green")
        axes[3].set_ylabel("rotor thrust [kN]")
    if hinge_cols:
        ax = axes[-1]
        for j in hinge_cols:
            ax.plot(x, np.degrees(coords[:, j]), label=labels[j].split(".")[1].replace("_", " "))
        ax.set_ylabel("hinge angles [deg]")
        ax.legend(loc="best", fontsize="small")
    axes[-1].set_xlabel(xlabel)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    title = args.title or (f"{os.path.basename(args.history)}: blade {k} (root frame B), "
                           f"{len(time)} records")
    axes[0].set_title(title)

    out = args.output or os.path.splitext(args.history)[0] + f"_blade{k}.png"
    fig.savefig(out, dpi=120)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
