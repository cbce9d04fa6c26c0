#!/usr/bin/env python3
"""Cost of the bending (issue 18), explicit: the simply supported plate
of tests/test_sheetBending.py, 16 x 16 faces, a/t = 33, to 0.02 s, with
bending none and basicShellTriangle, one after the other.  Run it under
the shared timing lock: flock <lock> scripts/benchmarkBending.py [dir]"""
import os, sys, pathlib, shutil, re, tempfile
REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))
import test_sheetBending as T
env = dict(os.environ)
work = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp())
out = []
for name, bend, n, t in [("plate16 none", False, 16, T.PT), ("plate16 BST", True, 16, T.PT)]:
    base = work / name.replace(" ", "_")
    shutil.rmtree(base, ignore_errors=True); base.mkdir(parents=True)
    p, D, log, mon = T.plate(env, base, n, "simplySupported", 0.02, bending=bend)
    m = re.search(r"(\d+) steps, ([0-9.e+]+) element-steps per CPU second", log)
    steps, eps = int(m.group(1)), float(m.group(2))
    out.append((name, steps, 0.02/steps, 1e6/eps))
for o in out:
    print("%-14s steps %7d  dt %.3e s  %.3f us per face-step" % o)
print("dt ratio none/BST %.3f, cost per face-step ratio BST/none %.3f" % (out[0][2]/out[1][2], out[1][3]/out[0][3]))
