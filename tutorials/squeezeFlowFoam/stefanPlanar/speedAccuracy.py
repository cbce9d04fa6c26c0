"""speedAccuracy study of squeezeFlowFoam/stefanPlanar (scripts/speedAccuracy,
interface in python/formflow/studies.py).

The free-front planar Stefan squeeze (README.md): a melt strip of
half-length L0 = 12 mm closed at V = 1 mm/s from h0 = 2 mm to 1 mm.  The
flat-front closed form F/W = 8 mu V L^3/h^3 is off by the O(h/L) end
effect of the fountain front (python/formflow/stefanTheory.py), so the error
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

from formflow.foamcase import set_entry
from formflow.studies import (copyCase, pressForceAtClosure, runSize,
                     scaleStepLimits)

TUTORIAL = pathlib.Path(__file__).resolve().parent
BASE_MESH = {"nMelt": 24, "nAir": 32, "nGap": 4}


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
        copyCase(TUTORIAL, runDir)
        for key, n in BASE_MESH.items():
            set_entry(runDir / "system" / "blockMeshDict", key,
                      n * 2 ** level)
        scaleStepLimits(runDir, dtFactor)

    def run(self, runDir, timing):
        timing.run(["blockMesh"], runDir)
        timing.run(["setFields"], runDir)
        timing.run(["squeezeFlowFoam"], runDir)

    def measure(self, runDir):
        d, i = pressForceAtClosure(runDir)
        cells, steps = runSize(runDir, "squeezeFlowFoam")
        return {"cells": cells,
                "steps": steps,
                "quantity": float(d["force"][i]),
                "error": None}
