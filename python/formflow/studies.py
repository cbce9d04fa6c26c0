"""Studies of scripts/speedAccuracy.

A study is a class with
    name              the case name (CSV and PNG file names)
    refinementRatio   ratio of the resolution between successive levels
    defaultDtFactors  time-step factors run when none are given
    hasMassScaling    whether massScaling means anything for the case
    errorMeasure      what "error" is (printed with the table)
    errorSource       "analytic", "reference", or "Richardson"
    prepare(runDir, level, dtFactor, massScaling)
                      set up the case in runDir (a fresh directory)
    run(runDir, timing)
                      run it, every command through timing.run(...)
    measure(runDir) -> dict with cells, steps, quantity, error (a relative
                      error, or None for the Richardson extrapolate)

A tutorial provides its study as speedAccuracy.py (class Study) in its
directory; the built-in ones below check the material library's integrators
through materialCurves, the code path the solvers use.
"""

import math
import pathlib
import re
import shutil

import numpy as np

from .foamcase import get_entry, set_entry, write_foam_dict

CONTROL_DICT = """application     materialCurves;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         1;
deltaT          1;
writeControl    timeStep;
writeInterval   1;
"""

# Nakamura/Ziabicki coefficients of the shipped PA6/GF47 card
N_AVRAMI = 2.5
KMAX = 0.5
TMAX = 453.15
WIDTH = 30.0

CARD = """crystallisation
{
    model   Nakamura;
    NakamuraCoeffs
    {
        n       %g;
        dH      2.35e4;
        Kmax    %g;
        Tmax    %g;
        D       %g;
    }
}
""" % (N_AVRAMI, KMAX, TMAX, WIDTH)


# ---------------------------------------------------------------------------
# Pieces shared by the squeeze-flow tutorial studies (speedAccuracy.py of
# squeezeFlowFoam/stefanFilm and squeezeFlowFoam/stefanPlanar)
# ---------------------------------------------------------------------------

#: The time-step limits of a squeezeFlowFoam controlDict that dtFactor
#: scales (in creeping flow the press limit maxGapFraction often sets the
#: step, so scaling maxCo alone would change nothing)
SQUEEZE_STEP_LIMITS = ["maxCo", "maxAlphaCo", "maxGapFraction", "maxDeltaT"]


def copyCase(tutorial, runDir):
    """A tutorial's system and constant, and 0.orig as 0, into runDir."""
    tutorial, runDir = pathlib.Path(tutorial), pathlib.Path(runDir)
    for sub in ["system", "constant"]:
        shutil.copytree(tutorial / sub, runDir / sub)
    shutil.copytree(tutorial / "0.orig", runDir / "0")


def load_dat(path):
    """Columns of a postProcessing .dat file as {name: numpy array}: the
    column names are the last commented line ('# a b c') before the rows
    (pressForce.dat has one header line, membrane.dat and refinement's
    faces.dat a title line first; leading blanks allowed).  The one .dat
    loader of the project."""
    names = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if not line.startswith("#"):
                break
            names = line.lstrip("#").split()
    data = np.loadtxt(path, comments="#", ndmin=2)
    if data.size and data.shape[1] != len(names):
        raise ValueError("%s: %d columns, %d names in the header"
                         % (path, data.shape[1], len(names)))
    if not data.size:
        data = np.zeros((0, len(names)))
    return {name: data[:, i] for i, name in enumerate(names)}


def scaleStepLimits(runDir, dtFactor, keys=SQUEEZE_STEP_LIMITS):
    """Multiply the step limits of runDir/system/controlDict by dtFactor
    and write only at the end (the studies read postProcessing)."""
    path = pathlib.Path(runDir) / "system" / "controlDict"
    for key in keys:
        try:
            value = float(get_entry(path, key)) * dtFactor
        except KeyError:
            raise RuntimeError("study: no %s in %s" % (key, path)) from None
        set_entry(path, key, "%.12g" % value)
    set_entry(path, "writeInterval", 1)


def pressForceAtClosure(runDir):
    """The pressForce columns of a squeeze run and the index of its last
    step with the press still moving."""
    d = load_dat(pathlib.Path(runDir) / "postProcessing" / "pressForce"
                 / "0" / "pressForce.dat")
    return d, int(np.nonzero(d["velocity"] > 0)[0][-1])


def runSize(runDir, solver):
    """Cells (log.blockMesh) and time steps (log.<solver>) of a run."""
    runDir = pathlib.Path(runDir)
    cells = int(re.search(r"nCells: (\d+)",
                          (runDir / "log.blockMesh").read_text()).group(1))
    log = (runDir / ("log." + solver)).read_text()
    return cells, len(re.findall(r"(?m)^Time = ", log))


def ziabicki(T):
    return KMAX * np.exp(-4.0 * math.log(2.0) * (T - TMAX) ** 2 / WIDTH ** 2)


def read_csv(path):
    with open(path) as f:
        names = [n.strip() for n in f.readline().split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


class _CrystallisationStudy:
    refinementRatio = 2
    defaultDtFactors = [1.0]
    hasMassScaling = False
    errorSource = "analytic"
    errorMeasure = "max |X - X_exact| over the curve"
    baseSteps = 8

    def steps(self, level, dtFactor):
        return int(round(self.baseSteps * 2 ** level / dtFactor))

    def prepare(self, runDir, level, dtFactor, massScaling):
        runDir = pathlib.Path(runDir)
        write_foam_dict(runDir / "system" / "controlDict", CONTROL_DICT)
        write_foam_dict(runDir / "constant" / "materialProperties", CARD)
        self._steps = self.steps(level, dtFactor)
        write_foam_dict(
            runDir / "system" / "materialCurvesDict",
            "crystallisation\n{\n%s    steps %d;\n}\n"
            % (self.curves, self._steps))

    def run(self, runDir, timing):
        timing.run(["materialCurves", "-noPlot"], runDir)

    def table(self, runDir, name):
        return read_csv(pathlib.Path(runDir) / "postProcessing"
                        / "materialCurves" / (name + ".csv"))


class crystallisationIsothermal(_CrystallisationStudy):
    """Isothermal holds: X(t) against 1 - exp(-(K t)^n)."""

    name = "crystallisationIsothermal"
    curves = ("    isothermalTemperatures (433.15 453.15 473.15);\n"
              "    isothermalDuration 10;\n")

    def measure(self, runDir):
        t = self.table(runDir, "crystallisationIsothermal")
        exact = 1.0 - np.exp(-(ziabicki(t["T"]) * t["t"]) ** N_AVRAMI)
        return {"cells": 1, "steps": self._steps,
                "quantity": float(t["X"][-1]),
                "error": float(np.max(np.abs(t["X"] - exact)))}


class crystallisationCooling(_CrystallisationStudy):
    """Constant cooling rates: X(t) against an independent quadrature."""

    name = "crystallisationCooling"
    curves = ("    coolingRates (1 10 50);\n"
              "    Tstart 560;\n    Tend 350;\n")

    def measure(self, runDir):
        from scipy.integrate import quad

        t = self.table(runDir, "crystallisationCooling")
        error = 0.0
        for rate in np.unique(t["coolingRate"]):
            mask = t["coolingRate"] == rate
            for time, X in zip(t["t"][mask], t["X"][mask]):
                theta, _ = quad(lambda s: ziabicki(560.0 - rate * s),
                                0.0, time, epsabs=1e-14, epsrel=1e-12,
                                limit=200)
                error = max(error, abs(X - (1.0 - math.exp(-theta
                                                           ** N_AVRAMI))))
        return {"cells": 1, "steps": self._steps,
                "quantity": float(t["X"][-1]), "error": error}


BUILTIN = {c.name: c for c in (crystallisationIsothermal,
                               crystallisationCooling)}
