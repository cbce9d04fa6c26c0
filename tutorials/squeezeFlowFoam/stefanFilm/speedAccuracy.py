"""speedAccuracy study of squeezeFlowFoam/stefanFilm (scripts/speedAccuracy,
interface in python/formflow/studies.py).

The planar squeeze film of fixed half-length L = 20 mm, closed at
V = 1 mm/s from h0 = 2 mm to 1 mm, where F/W = 8 mu V L^3/h^3 is exact
(see README.md).

level     mesh refinement: 80 x 8 cells times 2^level (8, 16, 32 cells
          across the gap, the aspect ratio of the tutorial mesh);
dtFactor  multiplies every time-step limit of system/controlDict: maxCo,
          maxAlphaCo, maxGapFraction and maxDeltaT (in this creeping flow
          the Courant numbers are far below 0.5 and the press limit
          maxGapFraction sets the step, so scaling maxCo alone would change
          nothing);
error     relative error of F/W against 8 mu V L^3/h^3 at the end of the
          closing (h = 1 mm, L/h = 20, the last step with V > 0).
"""

import pathlib

from formflow.foamcase import set_entry
from formflow.studies import (copyCase, pressForceAtClosure, runSize,
                     scaleStepLimits)

MU = 1e4        # [Pa s], constant/materialProperties
L = 20e-3       # [m], system/blockMeshDict
TUTORIAL = pathlib.Path(__file__).resolve().parent


class Study:
    name = "stefanFilm"
    refinementRatio = 2
    defaultDtFactors = [1.0, 0.5]
    hasMassScaling = False
    errorSource = "analytic"
    errorMeasure = ("relative F/W error against 8 mu V L^3/h^3 at "
                    "h = 1 mm (L/h = 20)")

    def prepare(self, runDir, level, dtFactor, massScaling):
        runDir = pathlib.Path(runDir)
        copyCase(TUTORIAL, runDir)
        n = 8 * 2 ** level
        set_entry(runDir / "system" / "blockMeshDict", "nX", 10 * n)
        set_entry(runDir / "system" / "blockMeshDict", "nGap", n)
        scaleStepLimits(runDir, dtFactor)

    def run(self, runDir, timing):
        timing.run(["blockMesh"], runDir)
        timing.run(["squeezeFlowFoam"], runDir)

    def measure(self, runDir):
        d, i = pressForceAtClosure(runDir)
        exact = 8 * MU * d["velocity"][i] * L ** 3 / d["gap"][i] ** 3
        cells, steps = runSize(runDir, "squeezeFlowFoam")
        return {"cells": cells,
                "steps": steps,
                "quantity": float(d["force"][i]),
                "error": float(abs(d["force"][i] / exact - 1))}
