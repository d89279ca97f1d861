#!/usr/bin/python3
"""Work-precision plot (error against wall time) from bench/work_precision.csv.

Usage: work_precision.py [CSV] [-o out.png]
One panel per case; one line per method (generalized-alpha at several rho_inf over the
time step, IDA over its relative tolerance).
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv", nargs="?", default="bench/work_precision.csv")
    p.add_argument("-o", "--output", default="work_precision.png")
    a = p.parse_args()
    rows = []
    with open(a.csv) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows.append(r)
    cases = sorted({r["case"] for r in rows})
    fig, axes = plt.subplots(1, len(cases), figsize=(6 * len(cases), 4.5), squeeze=False)
    for ax, case in zip(axes[0], cases):
        for method in sorted({r["method"] for r in rows if r["case"] == case}):
            pts = [(float(r["wall_s"]), float(r["error_m"]), float(r["parameter"]))
                   for r in rows if r["case"] == case and r["method"] == method]
            pts = [q for q in pts if math.isfinite(q[1]) and q[1] > 0]
            if not pts:
                continue
            pts.sort(key=lambda q: -q[2])  # along the refinement (dt or rtol), not the noisy time
            ax.loglog([q[0] for q in pts], [q[1] for q in pts], "o-", label=method)
        ax.set_title(case)
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("max tip error [m]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print(a.output)


if __name__ == "__main__":
    main()
