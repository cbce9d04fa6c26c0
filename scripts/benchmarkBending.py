#!/usr/bin/env python3
"""Cost of the bending (issue 18): the simply supported plate of
tests/test_sheetBending.py (formflow.bendingCases.plate), 16 x 16 faces,
a/t = 33, with bending none and basicShellTriangle, one after the other:
explicit to 0.02 s, then implicit (Newmark, 20 fixed steps of 1e-4 s;
the CPU per face-step and per face and Newton iteration from
ExecutionTime).  Run it under the shared timing lock:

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

    # Implicit: the same plate, fixed steps
    implicit = ("integration implicit;\n"
                "implicitCoeffs { deltaT 1e-4; maxDeltaT 1e-4; }\n")
    irows = []
    for name, bending in [("plate16 none", False), ("plate16 BST", True)]:
        base = work / ("implicit_" + name.replace(" ", "_"))
        shutil.rmtree(base, ignore_errors=True)
        base.mkdir(parents=True)
        _, _, log, _ = plate(env, base, 16, "simplySupported", 2e-3,
                             bending=bending, extra=implicit)
        newton = [int(n) for n in re.findall(r"Newton (\d+) ", log)]
        cpu = float(re.findall(r"ExecutionTime = (\S+) s", log)[-1])
        faces = 16*16
        irows.append((name, len(newton), sum(newton), cpu,
                      1e6*cpu/(faces*len(newton)),
                      1e6*cpu/(faces*sum(newton))))
    for row in irows:
        print("implicit %-14s steps %3d  Newton %4d  CPU %.2f s  %.1f us per"
              " face-step  %.1f us per face and iteration" % row)
    print("implicit: cost per face-step ratio BST/none %.2f, per face and"
          " iteration %.2f"
          % (irows[1][4]/irows[0][4], irows[1][5]/irows[0][5]))


if __name__ == "__main__":
    main()
