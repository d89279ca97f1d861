#!/usr/bin/env python3
"""Dependencies point one way (STYLE.md): every `#include "..."` under src/ goes from a
folder to the same folder or to a lower one in LAYERS (docs/architecture.md says why
this order). Fails, naming file, line and edge, on an include from a lower layer to a
higher one (a back edge) or from or to a folder not in LAYERS.

Usage: /usr/bin/python3 tests/include_layers.py [SRC_DIR]   (default: src/ of this repository)
Exit status: 0 no violation, 1 violations (listed on stdout), 2 bad usage.
"""

import os
import re
import sys

# Lowest first. A folder may include its own headers and those of any folder before it.
LAYERS = [
    "math",       # rotations, fixed-size types
    "model",      # state, element interface, model, sparse assembly
    "solve",      # sparse LU, Newton, integrators: any model, no rotor
    "spec",       # the validated case (plain data, SI) and InputError
    "structure",  # beams, joints, rigid bodies, hub
    "aero",       # airfoil tables, strip aerodynamics, inflow
    "rotor",      # the rotor builder and its performance
    "analysis",   # equilibrium, eigen, sweeps, time march, the case runner
    "io",         # case reader, HDF5 and JSON writers
    "app",        # the colibri command
]

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = (".hpp", ".cpp", ".h", ".cc")


def folder_of_include(target, including_folder):
    """The src/ folder an include names: its first path part, or the including file's own
    folder for a bare file name ("x.hpp")."""
    parts = target.split("/")
    return parts[0] if len(parts) > 1 else including_folder


def violations(src_dir):
    """List of 'file:line: message' for every include that breaks LAYERS."""
    rank = {name: i for i, name in enumerate(LAYERS)}
    found = []
    for root, dirs, files in os.walk(src_dir):
        dirs.sort()
        for name in sorted(files):
            if not name.endswith(SOURCE_SUFFIXES):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path, src_dir).replace(os.sep, "/")
            folder = rel.split("/")[0] if "/" in rel else ""
            with open(path, encoding="utf-8") as f:
                for number, text in enumerate(f, start=1):
                    m = INCLUDE.match(text)
                    if not m:
                        continue
                    target = m.group(1)
                    to = folder_of_include(target, folder)
                    where = "src/%s:%d" % (rel, number)
                    if folder not in rank:
                        found.append('%s: folder "%s" is not in the layer order %s (include "%s")'
                                     % (where, folder, LAYERS, target))
                    elif to not in rank:
                        found.append('%s: include "%s" names folder "%s", not in the layer order %s'
                                     % (where, target, to, LAYERS))
                    elif rank[to] > rank[folder]:
                        found.append('%s: back edge %s -> %s (include "%s"): %s is above %s in %s'
                                     % (where, folder, to, target, to, folder, " < ".join(LAYERS)))
    return found


def main(argv):
    if len(argv) > 2:
        print(__doc__)
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    src_dir = argv[1] if len(argv) == 2 else os.path.join(here, "..", "src")
    if not os.path.isdir(src_dir):
        print("include_layers: no directory %s" % src_dir)
        return 2
    found = violations(src_dir)
    for line in found:
        print(line)
    if found:
        print("include_layers: %d include(s) break the layer order %s"
              % (len(found), " < ".join(LAYERS)))
        return 1
    print("include_layers: every include follows %s" % " < ".join(LAYERS))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
