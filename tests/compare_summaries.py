#!/usr/bin/python3
"""Compare two colibri JSON summaries: every number within a relative tolerance.

usage: compare_summaries.py A.json B.json [--rtol 1e-9] [--atol 0] [--ignore KEY ...]

Strings and the structure must match exactly; numbers |a - b| <= max(rtol * max(|a|, |b|), atol)
(or both zero). Keys given with --ignore (e.g. seconds, the wall time of a point) are skipped.
Exit status 0 when they agree, 1 with the first differences listed otherwise.
"""
import argparse
import json
import sys


def walk(a, b, path, rtol, atol, ignore, out):
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) - ignore != set(b) - ignore:
            out.append(f"{path}: keys differ: {sorted((set(a) ^ set(b)) - ignore)}")
            return
        for k in a:
            if k not in ignore:
                walk(a[k], b[k], f"{path}.{k}", rtol, atol, ignore, out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{path}: lengths {len(a)} and {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", rtol, atol, ignore, out)
    elif isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or a is None:
        if a != b:
            out.append(f"{path}: {a!r} and {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if abs(a - b) > max(rtol * max(abs(a), abs(b), 1e-300), atol) and not (a == 0 and b == 0):
            out.append(f"{path}: {a!r} and {b!r} (relative {abs(a - b) / max(abs(a), abs(b)):.2e})")
    elif a != b:
        out.append(f"{path}: {a!r} and {b!r}")


def degenerate(modes, rel=1e-6):
    """Indices of the modes that share their root with another mode of the same point
    (repeated roots of identical blades): their eigenvectors are any basis of the shared
    space, so their MAC, track and energy shares are decided by rounding, not physics."""
    out = set()
    for i, a in enumerate(modes):
        for j, b in enumerate(modes):
            if i == j:
                continue
            size = max(abs(a.get("frequency_rad_s", 0.0)), abs(b.get("frequency_rad_s", 0.0)), 1e-300)
            if (abs(a.get("imag", 0.0) - b.get("imag", 0.0)) <= rel * size
                    and abs(a.get("real", 0.0) - b.get("real", 0.0)) <= rel * size):
                out.add(i)
    return out


def drop_basis_dependent(summary):
    """With --repeated-roots: remove mac, track and share of the modes in repeated roots."""
    for point in summary.get("points", []) if isinstance(summary, dict) else []:
        modes = point.get("modes", [])
        for i in degenerate(modes):
            for key in ("mac", "track", "share"):
                modes[i].pop(key, None)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--rtol", type=float, default=1e-9)
    p.add_argument("--atol", type=float, default=0.0)
    p.add_argument("--ignore", nargs="*", default=[])
    p.add_argument("--repeated-roots", action="store_true",
                   help="skip mac, track and share of modes whose root another mode shares")
    args = p.parse_args()
    with open(args.a) as f:
        a = json.load(f)
    with open(args.b) as f:
        b = json.load(f)
    if args.repeated_roots:
        drop_basis_dependent(a)
        drop_basis_dependent(b)
    out = []
    walk(a, b, "", args.rtol, args.atol, set(args.ignore), out)
    if out:
        print(f"{len(out)} differences between {args.a} and {args.b}:")
        for line in out[:20]:
            print("  " + line)
        return 1
    tol = f"{args.rtol:g} relative" + (f" or {args.atol:g} absolute" if args.atol > 0 else "")
    print(f"{args.a} and {args.b} agree (every number within {tol})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
