"""speedAccuracy study of squeezeFlow/stefanPlanar (scripts/speedAccuracy,
interface in scripts/pylib/studies.py).

The free-front planar Stefan squeeze (README.md): a melt strip of
half-length L0 = 12 mm closed at V = 1 mm/s from h0 = 2 mm to 1 mm.  The
flat-front closed form F/W = 8 mu V L^3/h^3 is off by the O(h/L) end
effect of the fountain front (scripts/pylib/stefanTheory.py), so the error
of this study is measured against the Richardson extrapolate of the force
itself; the table also lists the force, from which the flat-front and the
cap-corrected errors follow.

level     mesh refinement: nMelt x nAir x nGap = (24, 32, 4) times 2^level
          (level 2 is the tutorial's mesh, 16 cells across the gap);
dtFactor  multiplies every time-step limit of system/controlDict: maxCo,
          maxAlphaCo, maxGapFraction and maxDeltaT;
quantity  F/W [N/m] at the end of the closing (h = 1 mm, L/h = 24, the
          last step with V > 0).
"""

import pathlib
import re
import shutil

import numpy as np

TUTORIAL = pathlib.Path(__file__).resolve().parent
LIMITS = ["maxCo", "maxAlphaCo", "maxGapFraction", "maxDeltaT"]
BASE_MESH = {"nMelt": 24, "nAir": 32, "nGap": 4}


def load_dat(path):
    with open(path) as f:
        names = f.readline().lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(names)}


def set_entry(text, key, value, path):
    text, n = re.subn(r"(?m)^(%s\s+)[^;\s]+;" % key,
                      lambda m: m.group(1) + value + ";", text)
    if n != 1:
        raise RuntimeError("stefanPlanar study: no %s in %s" % (key, path))
    return text


class Study:
    name = "stefanPlanar"
    refinementRatio = 2
    defaultDtFactors = [1.0, 0.5]
    hasMassScaling = False
    errorSource = "Richardson"
    errorMeasure = ("relative F/W error against the Richardson extrapolate "
                    "at h = 1 mm (L/h = 24)")

    def prepare(self, runDir, level, dtFactor, massScaling):
        runDir = pathlib.Path(runDir)
        for sub in ["system", "constant"]:
            shutil.copytree(TUTORIAL / sub, runDir / sub)
        shutil.copytree(TUTORIAL / "0.orig", runDir / "0")
        path = runDir / "system" / "blockMeshDict"
        text = path.read_text()
        for key, n in BASE_MESH.items():
            text = set_entry(text, key, "%d" % (n * 2 ** level), path)
        path.write_text(text)
        path = runDir / "system" / "controlDict"
        text = path.read_text()
        for key in LIMITS:
            match = re.search(r"(?m)^%s\s+([^;\s]+);" % key, text)
            if match is None:
                raise RuntimeError("stefanPlanar study: no %s in %s"
                                   % (key, path))
            text = set_entry(text, key,
                             "%.12g" % (float(match.group(1)) * dtFactor),
                             path)
        # write only at the end: the study reads postProcessing
        text = set_entry(text, "writeInterval", "1", path)
        path.write_text(text)

    def run(self, runDir, timing):
        timing.run(["blockMesh"], runDir)
        timing.run(["setFields"], runDir)
        timing.run(["squeezeFlowFoam"], runDir)

    def measure(self, runDir):
        runDir = pathlib.Path(runDir)
        d = load_dat(runDir / "postProcessing" / "pressForce" / "0"
                     / "pressForce.dat")
        i = np.nonzero(d["velocity"] > 0)[0][-1]
        log = (runDir / "log.squeezeFlowFoam").read_text()
        cells = int(re.search(r"nCells: (\d+)",
                              (runDir / "log.blockMesh").read_text())
                    .group(1))
        return {"cells": cells,
                "steps": len(re.findall(r"(?m)^Time = ", log)),
                "quantity": float(d["force"][i]),
                "error": None}
