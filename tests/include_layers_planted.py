#!/usr/bin/env python3
"""The layer check (tests/include_layers.py) catches what it is there for: on a temporary
copy of src/ it passes, then fails on one planted back edge (math -> analysis) and on one
include from a folder not in the order, naming the file, the line and the edge.

Usage: /usr/bin/python3 tests/include_layers_planted.py
"""

import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "include_layers.py")
SRC = os.path.join(HERE, "..", "src")


def run_checker(src_dir):
    p = subprocess.run([sys.executable, CHECKER, src_dir], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def plant(path, text):
    """Append a line to a file; return its 1-based line number."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines + [text]) + "\n")
    return len(lines) + 1


def expect(condition, message, output):
    if not condition:
        print("FAIL: %s\nchecker output:\n%s" % (message, output))
        sys.exit(1)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "src")
        shutil.copytree(SRC, src)

        rc, out = run_checker(src)
        expect(rc == 0, "the unmodified copy of src/ should pass (rc %d)" % rc, out)

        # A back edge: the lowest layer includes an analysis header.
        line = plant(os.path.join(src, "math", "rotation.hpp"), '#include "analysis/results.hpp"')
        rc, out = run_checker(src)
        expect(rc == 1, "a planted back edge should fail with exit status 1 (rc %d)" % rc, out)
        expect("src/math/rotation.hpp:%d:" % line in out, "the file and line are named", out)
        expect("back edge math -> analysis" in out, "the edge is named", out)
        expect(out.count("\n") == 2, "exactly the planted edge is reported", out)
        print("planted back edge caught: " + out.splitlines()[0])

        # A folder outside the order (a new folder nobody placed).
        os.remove(os.path.join(src, "math", "rotation.hpp"))
        shutil.copy(os.path.join(SRC, "math", "rotation.hpp"), os.path.join(src, "math"))
        os.makedirs(os.path.join(src, "extra"))
        with open(os.path.join(src, "extra", "tool.cpp"), "w", encoding="utf-8") as f:
            f.write('// a planted file\n#include "math/types.hpp"\n')
        rc, out = run_checker(src)
        expect(rc == 1, "a folder not in the order should fail (rc %d)" % rc, out)
        expect('src/extra/tool.cpp:2: folder "extra" is not in the layer order' in out,
               "the file, line and folder are named", out)
        print("folder outside the order caught: " + out.splitlines()[0])
    print("include_layers_planted: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
