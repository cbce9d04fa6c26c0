#!/usr/bin/env python3
"""Cost of the bending (issue 18), explicit: the simply supported plate
of tests/test_sheetBending.py (formflow.bendingCases.plate), 16 x 16
faces, a/t = 33, to 0.02 s, with bending none and basicShellTriangle, one
after the other.  Run it under the shared timing lock:

    flock <lock> scripts/benchmarkBending.py [dir]
"""

import os
import pathlib
import re
import shutil
import sys
import tempfile

from formflow.bendingCases import PT, plate


def main():
    work = pathlib.Path(sys.argv[1] if len(sys.argv) > 1
                        else tempfile.mkdtemp())
    env = dict(os.environ)
    rows = []
    for name, bending in [("plate16 none", False), ("plate16 BST", True)]:
        base = work / name.replace(" ", "_")
        shutil.rmtree(base, ignore_errors=True)
        base.mkdir(parents=True)
        _, _, log, _ = plate(env, base, 16, "simplySupported", 0.02,
                             bending=bending)
        m = re.search(r"(\d+) steps, ([0-9.e+]+) element-steps per CPU"
                      r" second", log)
        steps, rate = int(m.group(1)), float(m.group(2))
        rows.append((name, steps, 0.02/steps, 1e6/rate))
    for row in rows:
        print("%-14s steps %7d  dt %.3e s  %.3f us per face-step" % row)
    print("plate thickness %g m; dt ratio none/BST %.3f, cost per face-step"
          " ratio BST/none %.3f"
          % (PT, rows[0][2]/rows[1][2], rows[1][3]/rows[0][3]))


if __name__ == "__main__":
    main()
