"""Speed-accuracy study of the inflationVerification tutorial (issue 7).

    scripts/speedAccuracy membraneFormingFoam/inflationVerification \
        [--levels 3] [--dt-factors 1 0.5 0.25] [--mass-scaling 1 10 100]

- level: mesh refinement, ratio 2 in faces per edge (n = 8 2^level,
  nr = 6 2^level in system/blockMeshDict: 256, 1024, 4096 faces).
- dtFactor: multiplier of the tutorial's deltaTFactor (0.9 of the stable
  limit).
- massScaling: factor k on the density of the triangles that limit the
  step: massScaling { deltaT sqrt(k) dt_min; } with dt_min the smallest
  element step of the mesh (found by a probe run, not timed), so that the
  smallest element gets k times its mass and the step grows by sqrt(k).
- --schemes explicit implicit quasiStatic (issue 14): explicit is the
  above; implicit the Newmark scheme with implicitCoeffs { deltaT
  0.01 f; maxDeltaT 0.02 f; } (f the dtFactor, the steps of
  tests/test_implicitMembrane.py at f = 1); quasiStatic the same implicit
  start to 0.2 s (the flat disc has no stiffness across its plane), then
  quasiStaticCoeffs { deltaT 0.01 f; maxDeltaT 0.05 f; }.  Under both a
  monitor line every step (their steps are few).
- error: relative pole-height error at the end of the pressure ramp
  (t = 1 s, p = 7 kPa) against the independent axisymmetric shooting
  reference of python/formflow/membraneReference.py (the one the tests use).
"""

import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np

_HERE = pathlib.Path(__file__).resolve().parent

from formflow.foamcase import foam_env, set_entry  # noqa: E402
from formflow.studies import copyCase  # noqa: E402
from formflow.membraneReference import read_monitor, reference_pole_height  # noqa

RAMP_END = 1.0          # [s] end of the pressure ramp
P_END = 7000.0          # [Pa] pressure at the end of the ramp
DELTA_T_FACTOR = 0.9    # the tutorial's deltaTFactor



def _run(args, cwd):
    with open(pathlib.Path(cwd) / ("log." + args[0]), "w") as log:
        subprocess.run(args, cwd=cwd, env=foam_env(), stdout=log,
                       stderr=subprocess.STDOUT, check=True)
    return (pathlib.Path(cwd) / ("log." + args[0])).read_text()


class Study:
    name = "circularInflation"
    refinementRatio = 2
    defaultDtFactors = [1.0, 0.5, 0.25]
    hasMassScaling = True
    errorSource = "reference"
    # relative, at the end of the ramp (7 kPa), against the axisymmetric
    # shooting reference
    errorMeasure = "pole height error at end of ramp"
    _reference = None

    def prepare(self, runDir, level, dtFactor, massScaling):
        runDir = pathlib.Path(runDir)
        copyCase(self.source, runDir)
        mesh = runDir / "system" / "blockMeshDict"
        set_entry(mesh, "n", 8 * 2 ** level)
        set_entry(mesh, "nr", 6 * 2 ** level)
        props = runDir / "constant" / "membraneProperties"
        set_entry(props, "deltaTFactor", "%.12g" % (DELTA_T_FACTOR
                                                    * dtFactor))
        # one progress line per run is enough
        set_entry(props, "reportInterval", 100000)
        # the meshing is set-up, not part of the trade: not timed
        _run(["blockMesh"], runDir)
        _run(["makeFaMesh"], runDir)
        if massScaling != 1.0:
            self._massScale(runDir, props, massScaling)

    def _massScale(self, runDir, props, k):
        """Probe run (mass scaling to a negligible step, 1e-20 s; one
        step) for the smallest element step, then
        massScaling { deltaT sqrt(k) dt_min; }"""
        control = runDir / "system" / "controlDict"
        saved = control.read_text()
        text = props.read_text()
        props.write_text(text + "\nmassScaling { deltaT 1e-20; }\n")
        set_entry(control, "endTime", 1e-9)
        log = _run(["membraneFormingFoam"], runDir)
        dtMin = float(re.search(r"smallest element step (\S+) s",
                                log).group(1))
        control.write_text(saved)
        props.write_text(text + "\nmassScaling { deltaT %.12g; }\n"
                         % (np.sqrt(k) * dtMin))
        for d in runDir.iterdir():
            if d.name == "postProcessing" or (
                    d.is_dir() and re.fullmatch(r"[0-9.eE+-]+", d.name)
                    and d.name != "0"):
                shutil.rmtree(d)

    schemes = ("explicit", "implicit", "quasiStatic")

    def setIntegration(self, runDir, scheme, dtFactor):
        """The entry integration of membraneProperties for scheme; the
        steps of the implicit schemes scaled by dtFactor."""
        if scheme == "explicit":
            return
        runDir = pathlib.Path(runDir)
        f = dtFactor
        text = ("\nintegration implicit;\n"
                "implicitCoeffs { deltaT %g; maxDeltaT %g; }\n"
                % (0.01 * f, 0.02 * f))
        if scheme == "quasiStatic":
            text = ("\nintegration ((0 implicit) (0.2 quasiStatic));\n"
                    "implicitCoeffs { deltaT %g; maxDeltaT %g; }\n"
                    "quasiStaticCoeffs { deltaT %g; maxDeltaT %g; }\n"
                    % (0.005 * f, 0.01 * f, 0.01 * f, 0.05 * f))
        with open(runDir / "constant" / "membraneProperties", "a") as fh:
            fh.write(text)
        control = runDir / "system" / "controlDict"
        cd = control.read_text()
        assert "writeInterval   10;" in cd
        control.write_text(cd.replace("writeInterval   10;",
                                      "writeInterval   1;"))

    def run(self, runDir, timing):
        timing.run(["membraneFormingFoam"], runDir)

    def measure(self, runDir):
        runDir = pathlib.Path(runDir)
        mon = read_monitor(runDir / "postProcessing" / "membrane" / "0"
                           / "membrane.dat")
        log = (runDir / "log.membraneFormingFoam").read_text()
        steps = int(re.search(r"(?m)^(\d+) steps, ", log).group(1))
        faces = int(re.search(r"Membrane elements: (\d+) faces",
                              log).group(1))
        H = float(np.interp(RAMP_END, mon["time"], mon["maxDisplacement"]))
        if Study._reference is None:
            Study._reference = reference_pole_height(P_END)
        return {"cells": faces, "steps": steps, "quantity": H,
                "error": abs(H / Study._reference - 1)}
