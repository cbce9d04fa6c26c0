"""Where squeezeFlowFoam's outer iterations of a step start and end
(issue 15): PIMPLE initialGuess extrapolated (U, p and phi linear in time
from the last two steps, formFlow::stepExtrapolation), extraFinalIteration
no (the step ends at the outer iteration whose measure met residualControl,
formFlow::outerControl, instead of one iteration later) and
convergenceMeasure errorEstimate (the increment max|dp|/max(range(p),
mu V/h) times r/(1 - r), formFlow::convergenceMeasure).

None changes the equations a step converges to, only how many outer
iterations reach them: the forces of the default and the new settings are
compared at the tutorial's residualControl (p 1e-6).  The reference band:
a converged step's iterate differs from the exact discrete solution by
about the last increment, below 1e-6 of the pressure scale in every cell,
so the force (the integral of p over the tool) of two converged runs may
differ by a few 1e-7 relative; the band is 1e-6 (the task's).  (On the
coarse hat flow, where range(p) is several times the mean tool pressure,
errorEstimate accepted iterates up to 3.6e-6 off in the force:
doc/benchmarks.md.)

The cases: tutorials/squeezeFlowFoam/nonIsothermal (Cross-WLF n = 0.3,
Tait, energy, crystallisation, fibres, vents with air), coupled, 5 steps
of 1e-4 s, as tests/test_squeezeFlow_coupledNewton.py runs it (where the
extrapolated start gains nothing in these first steps); stefanFilm
(Newtonian) for the extrapolated start.
"""

import re
import shutil

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import REPO, run_app
from formflow.studies import load_dat

NONISO = REPO / "tutorials" / "squeezeFlowFoam" / "nonIsothermal"
FILM = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilm"
PROGRESS = re.compile(r"(?m)^Time = \S+  step (\d+)  outer (\d+)  ")


def case_of(tmp_path, foam_env, name, pimple):
    """nonIsothermal, coupled (relaxation 1, cap 20), 5 steps of 1e-4 s,
    with the PIMPLE entries of pimple."""
    case = tmp_path / name
    shutil.copytree(NONISO, case)
    shutil.copytree(case / "0.orig", case / "0")
    f = FoamFile(case / "system" / "fvSolution")
    f[("PIMPLE", "coupling")] = "coupled"
    f[("PIMPLE", "nOuterCorrectors")] = 20
    for key, value in pimple.items():
        f[("PIMPLE", key)] = value
    for key in ("p", "pFinal"):
        f[("relaxationFactors", "fields", key)] = 1
    for key in ("U", "UFinal"):
        f[("relaxationFactors", "equations", key)] = 1
    c = FoamFile(case / "system" / "controlDict")
    c["endTime"] = 5.05e-4
    c["adjustTimeStep"] = False
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    return case


def run(foam_env, case):
    log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
    outer = [int(n) for _, n in PROGRESS.findall(log)]
    force = load_dat(case / "postProcessing" / "pressForce" / "0"
                     / "pressForce.dat")["force"]
    assert len(outer) == 5, log[-3000:]
    assert "not converged" not in log, log[-3000:]
    return log, outer, np.asarray(force)


def test_end_of_the_outer_iterations(tmp_path, foam_env):
    """nonIsothermal: every step converged to residualControl (no warning)
    in each setting, the forces equal to the default's to 1e-6 relative
    (see the module text; measured within 3e-8), and
    - extraFinalIteration no: exactly one iteration fewer in each step (the
      same iterates, the loop ends one earlier; measured 10 12 14 10 10 ->
      9 11 13 9 9);
    - convergenceMeasure errorEstimate: at most as many in each step,
      fewer in all (measured 8 10 13 8 8).  About 15 s."""
    old = run(foam_env, case_of(tmp_path, foam_env, "old", {}))
    last = run(foam_env, case_of(tmp_path, foam_env, "noFinal",
                                 {"extraFinalIteration": False}))
    estimate = run(foam_env, case_of(
        tmp_path, foam_env, "estimate",
        {"extraFinalIteration": False, "convergenceMeasure": "errorEstimate"}))

    assert "extraFinalIteration yes" in old[0]
    assert "outer iterations: previous" in old[0]
    assert "outer iterations: increment" in old[0]
    assert "extraFinalIteration no" in last[0]
    assert "outer iterations: errorEstimate" in estimate[0]

    assert last[1] == [n - 1 for n in old[1]], (last[1], old[1])
    assert all(e <= n for e, n in zip(estimate[1], last[1])), \
        (estimate[1], last[1])
    assert sum(estimate[1]) < sum(last[1]), (estimate[1], last[1])
    for other in (last, estimate):
        assert np.allclose(other[2], old[2], rtol=1e-6, atol=0), \
            np.max(np.abs(other[2]/old[2] - 1))


def test_extrapolated_start(tmp_path, foam_env):
    """stefanFilm (Newtonian, coupled, extraFinalIteration no, 22 steps to
    0.03 s): from the third step on the extrapolated start takes fewer
    outer iterations in all than the previous solution (measured 1 in steps
    3 to 9 against 2, 2 in the later ones as before), steps 1 and 2 the
    same (no two solutions to extrapolate from), every step converged, the
    forces equal to 1e-6 relative.  About 10 s."""
    def film(name, guess):
        case = tmp_path / name
        shutil.copytree(FILM, case)
        shutil.copytree(case / "0.orig", case / "0")
        f = FoamFile(case / "system" / "fvSolution")
        f[("PIMPLE", "coupling")] = "coupled"
        f[("PIMPLE", "nOuterCorrectors")] = 20
        f[("PIMPLE", "extraFinalIteration")] = False
        f[("PIMPLE", "initialGuess")] = guess
        for key in ("p", "pFinal"):
            f[("relaxationFactors", "fields", key)] = 1
        for key in ("U", "UFinal"):
            f[("relaxationFactors", "equations", key)] = 1
        FoamFile(case / "system" / "controlDict")["endTime"] = 0.03
        run_app(foam_env, ["blockMesh"], case)
        log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
        outer = [int(n) for _, n in PROGRESS.findall(log)]
        force = load_dat(case / "postProcessing" / "pressForce" / "0"
                         / "pressForce.dat")["force"]
        assert len(outer) > 10, log[-3000:]
        assert "not converged" not in log, log[-3000:]
        return log, outer, np.asarray(force)

    previous = film("previous", "previous")
    extrapolated = film("extrapolated", "extrapolated")
    assert "outer iterations: extrapolated" in extrapolated[0]
    assert extrapolated[1][:2] == previous[1][:2], \
        (extrapolated[1], previous[1])
    assert sum(extrapolated[1][2:]) < sum(previous[1][2:]), \
        (extrapolated[1], previous[1])
    assert np.allclose(extrapolated[2], previous[2], rtol=1e-6, atol=0), \
        np.max(np.abs(extrapolated[2]/previous[2] - 1))


@pytest.mark.parametrize("entry, value, text", [
    ("initialGuess", "linear", "Unknown initialGuess linear"),
    ("convergenceMeasure", "residual", "Unknown convergenceMeasure residual"),
])
def test_unknown_entry(tmp_path, foam_env, entry, value, text):
    """A misspelt initialGuess or convergenceMeasure stops at the start
    naming the entry and the file."""
    case = case_of(tmp_path, foam_env, "bad", {entry: value})
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    assert proc.returncode != 0
    msg = proc.stdout[proc.stdout.index("FOAM FATAL"):]
    assert text in msg, msg
    assert "fvSolution" in msg, msg


def test_error_estimate_needs_coupled(tmp_path, foam_env):
    """convergenceMeasure errorEstimate with the segregated loop stops at
    the start naming the entry."""
    case = case_of(tmp_path, foam_env, "segregated",
                   {"coupling": "segregated",
                    "convergenceMeasure": "errorEstimate"})
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    assert proc.returncode != 0
    msg = proc.stdout[proc.stdout.index("FOAM FATAL"):]
    assert "convergenceMeasure errorEstimate" in msg, msg
    assert "needs coupling coupled" in msg, msg
