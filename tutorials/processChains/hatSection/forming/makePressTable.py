#!/usr/bin/env python3
"""Press table of the hat-section forming case
(tutorials/processChains/hatSection/forming).

Writes constant/pressDisplacement: the upper tool's rigid displacement
(0 0 -(D0 - d(t))) as a table: at rest (d = D0) until tPress, then
d(t) = dEnd + vEnd (tEnd - t) + a (tEnd - t)^2 down to dEnd at tEnd, the
press velocity falling linearly to vEnd, the constant velocity of the
squeeze that follows (0.25 mm in 0.9 s, Doerr et al.).  The tools themselves
(constant/triSurface/lower.stl, upper.stl at D0) are written by
scripts/makeMouldSTL hat (Allrun.pre).

    makePressTable.py [-D0 0.06] [-dEnd 0.00025] [-vEnd 2.7778e-4]
                      [-tPress 6] [-tEnd 8] [-n 80]
"""

import argparse
import pathlib
import sys


def pressDisplacement(t, D0, dEnd, vEnd, tPress, tEnd):
    """Press displacement above closure d(t) [m]."""
    if t <= tPress:
        return D0
    tau = tEnd - t
    T = tEnd - tPress
    a = (D0 - dEnd - vEnd*T)/T**2
    return dEnd + vEnd*tau + a*tau**2


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-D0", type=float, default=0.06)
    ap.add_argument("-dEnd", type=float, default=0.00025)
    ap.add_argument("-vEnd", type=float, default=0.00025/0.9)
    ap.add_argument("-tPress", type=float, default=6.0)
    ap.add_argument("-tEnd", type=float, default=8.0)
    ap.add_argument("-n", type=int, default=80)
    args = ap.parse_args()

    T = args.tEnd - args.tPress
    a = (args.D0 - args.dEnd - args.vEnd*T)/T**2
    if a < 0:
        sys.exit("makePressTable.py: D0 too small for a decreasing press "
                 "velocity (a = %g < 0)" % a)

    rows = ["    (0 (0 0 0))", "    (%.9g (0 0 0))" % args.tPress]
    for k in range(1, args.n + 1):
        t = args.tPress + T*k/args.n
        d = pressDisplacement(t, args.D0, args.dEnd, args.vEnd,
                              args.tPress, args.tEnd)
        rows.append("    (%.9g (0 0 %.9g))" % (t, d - args.D0))
    rows.append("    (%.9g (0 0 %.9g))"
                % (args.tEnd + 1, args.dEnd - args.vEnd - args.D0))
    text = ("// Upper tool displacement [m] vs time [s], from makePressTable.py:"
            "\n"
            "// d(t) = dEnd + vEnd (tEnd - t) + a (tEnd - t)^2 after tPress,"
            "\n// D0 %g, dEnd %g, vEnd %g, tPress %g, tEnd %g, a %g\n"
            "displacement    table\n(\n%s\n);\n"
            % (args.D0, args.dEnd, args.vEnd, args.tPress, args.tEnd, a,
               "\n".join(rows)))
    pathlib.Path("constant/pressDisplacement").write_text(text)
    print("press: velocity %.4g m/s at %g s falling to %.4g m/s at %g s"
          % (2*a*T + args.vEnd, args.tPress, args.vEnd, args.tEnd))


if __name__ == "__main__":
    main()
