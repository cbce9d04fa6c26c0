"""Speed-accuracy study of the coarse hat forming (issue 14 deliverable 4).

    scripts/speedAccuracy processChains/hatSection/forming --levels 1 \
        --dt-factors 1 --schemes implicit quasiStatic --reference

- One level: the coarse plane-strain strip of the tutorial (the 3D blank
  of ./Allrun -fine is the benchmark of doc/benchmarks.md, not a study).
- Schemes (--schemes): explicit (the central difference at the case's
  mass scaling, deltaTFactor 0.9 f), implicit (the case: Newmark with the
  tools as constraints, contact activeSet, maxDeltaT 5e-3 f), quasiStatic
  (no inertia for the drape: an implicit start to 0.1 s, the flat strip
  has no stiffness across its plane, quasiStatic to 6 s, the press
  implicit), f the dtFactor.
- Reference (errorSource "reference run"): the explicit run of the case
  at f = 1, made with --reference (about 6 CPU minutes) or named with
  --reference-case DIR.  error: the largest relative thickness difference
  to it at 8 s; the detail column gives the mid-surface distance [mm] and
  the temperature difference [K] (formflow.compareSheets, the measures of
  the issue's Done-when: 0.2 mm, 1 %, 1 K).
"""

import pathlib
import re
import shutil
import subprocess

from formflow.compareSheets import compare  # noqa: E402
from formflow.foamcase import foam_env, set_entry  # noqa: E402

IMPLICIT_ENTRY = "integration     implicit;"
MAX_DELTA_T = "maxDeltaT       5e-3;"      # of implicitCoeffs


def _results(folder, names):
    """What a copy of the tutorial leaves out: its runs' results."""
    return [n for n in names
            if re.fullmatch(r"[0-9.eE+-]+", n) or n.startswith("log.")
            or n in ("postProcessing", "triSurface", "pressDisplacement")]


class Study:
    name = "hatForming"
    refinementRatio = 2
    defaultDtFactors = [1.0]
    hasMassScaling = False
    errorSource = "reference run"
    referenceScheme = "explicit"
    errorMeasure = ("largest relative thickness difference to the explicit "
                    "reference at 8 s")
    schemes = ("explicit", "implicit", "quasiStatic")
    referenceDir = None

    def prepare(self, runDir, level, dtFactor, massScaling):
        runDir = pathlib.Path(runDir)
        shutil.rmtree(runDir)
        shutil.copytree(self.source, runDir, ignore=_results)
        # the meshes, tools and press table: set-up, not timed
        subprocess.run(["./Allrun.pre"], cwd=runDir, env=foam_env(),
                       check=True, capture_output=True)

    def setIntegration(self, runDir, scheme, dtFactor):
        props = pathlib.Path(runDir) / "constant" / "membraneProperties"
        text = props.read_text()
        assert IMPLICIT_ENTRY in text
        f = dtFactor
        if scheme == "explicit":
            text = text.replace(IMPLICIT_ENTRY, "integration     explicit;")
            props.write_text(text)
            set_entry(props, "deltaTFactor", "%.12g" % (0.9 * f))
            return
        if scheme == "quasiStatic":
            text = text.replace(
                IMPLICIT_ENTRY,
                "integration     ((0 implicit) (0.1 quasiStatic) "
                "(6 implicit));\n"
                "quasiStaticCoeffs { deltaT 1e-3; maxDeltaT %g; "
                "contact activeSet; }" % (0.05 * f))
        assert text.count(MAX_DELTA_T) == 1
        props.write_text(text.replace(MAX_DELTA_T, "maxDeltaT       %g;"
                                      % (5e-3 * f)))

    def makeReference(self, refDir, timing):
        self.prepare(refDir, 0, 1.0, 1.0)
        self.setIntegration(refDir, self.referenceScheme, 1.0)
        self.run(refDir, timing)

    def run(self, runDir, timing):
        timing.run(["membraneFormingFoam"], runDir)

    def measure(self, runDir):
        runDir = pathlib.Path(runDir)
        log = (runDir / "log.membraneFormingFoam").read_text()
        steps = int(re.search(r"(?m)^(\d+) steps, ", log).group(1))
        faces = int(re.search(r"Membrane elements: (\d+) faces",
                              log).group(1))
        d = compare(runDir, self.referenceDir, "8")
        return {"cells": faces, "steps": steps, "quantity": d["dh"],
                "error": d["dh"],
                "detail": "mid-surface %.4g mm, thickness %.4g %%, T %.4g K"
                          % (1e3 * d["dx"], 100 * d["dh"], d["dT"])}
