"""Compare the formed sheet of two membraneFormingFoam runs of one case
(same mesh) at one written time: the largest distance between the
mid-surface nodes (the faMesh patch points) [m], the largest relative
difference of the face thickness h [-] and the largest difference of the
face temperature T [K] (when both runs have it).

    python -m formflow.compareSheets <caseA> <caseB> [-time 8]

Used for the explicit/implicit agreement of the hat forming (issue 14:
mid-surface within 0.2 mm, thickness within 1 %, T within 1 K).
"""

import argparse
import pathlib
import sys

import numpy as np

from formflow.foamcase import read_internal, read_list


def midSurfacePoints(case, time):
    case = pathlib.Path(case)
    faces = read_list(case / "constant" / "polyMesh" / "faces")
    labels = read_list(case / "constant" / "faMesh" / "faceLabels")
    nodes = sorted({int(p) for f in labels for p in faces[int(f)]})
    pts = np.asarray(read_list(case / str(time) / "polyMesh" / "points"),
                     dtype=float)
    return pts[nodes]


def compare(caseA, caseB, time="8"):
    """{'dx': m, 'dh': relative, 'dT': K (nan without heat)}"""
    a = midSurfacePoints(caseA, time)
    b = midSurfacePoints(caseB, time)
    n = len(read_list(pathlib.Path(caseA) / "constant" / "faMesh"
                      / "faceLabels"))
    out = {"dx": float(np.max(np.linalg.norm(a - b, axis=1)))}
    ha = np.asarray(read_internal(pathlib.Path(caseA) / str(time) / "h", n))
    hb = np.asarray(read_internal(pathlib.Path(caseB) / str(time) / "h", n))
    out["dh"] = float(np.max(np.abs(ha - hb) / hb))
    TA = pathlib.Path(caseA) / str(time) / "T"
    TB = pathlib.Path(caseB) / str(time) / "T"
    if TA.exists() and TB.exists():
        out["dT"] = float(np.max(np.abs(np.asarray(read_internal(TA, n))
                                        - np.asarray(read_internal(TB, n)))))
    else:
        out["dT"] = float("nan")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("caseA")
    ap.add_argument("caseB")
    ap.add_argument("-time", default="8")
    args = ap.parse_args(argv)
    d = compare(args.caseA, args.caseB, args.time)
    print("time %s: mid-surface %.4g mm, thickness %.4g %%, T %.4g K"
          % (args.time, 1e3 * d["dx"], 100 * d["dh"], d["dT"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
