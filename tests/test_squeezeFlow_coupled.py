"""squeezeFlowFoam's block-coupled pressure-velocity solve (issue 15):
system/fvSolution PIMPLE coupling coupled (coupledUpSolver, Eigen sparse
LU, serial) against the closed form of the Stefan film, its outer
iterations, and the convergence control of both couplings.

The film is tutorials/squeezeFlowFoam/stefanFilm (Newtonian, mu = 1e4 Pa s,
L = 20 mm fixed, h from 2 mm): F/W = 8 mu V L^3/h^3 is exact for it (see
test_squeezeFlow_stefanFilm.py).  Default tier, about 32 s in all (measured
12.1 s for the film, 17 s for the nonIsothermal check).
"""

import re
import shutil
import statistics

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import REPO, run_app
from formflow.foamcase import set_entry  # noqa: E402
from formflow.studies import load_dat  # noqa: E402

TUTORIAL = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilm"
MU, L = 1e4, 20e-3
PROGRESS = re.compile(r"(?m)^Time = \S+  step (\d+)  outer (\d+)  ")


def film(tmp_path, foam_env, name, coupling, endTime, nOuter=None):
    case = tmp_path / name
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    f = FoamFile(case / "system" / "fvSolution")
    f[("PIMPLE", "coupling")] = coupling
    if coupling == "coupled":
        f[("PIMPLE", "nOuterCorrectors")] = 20
        for key in ("p", "pFinal"):
            f[("relaxationFactors", "fields", key)] = 1
        for key in ("U", "UFinal"):
            f[("relaxationFactors", "equations", key)] = 1
    if nOuter is not None:
        f[("PIMPLE", "nOuterCorrectors")] = nOuter
    FoamFile(case / "system" / "controlDict")["endTime"] = endTime
    run_app(foam_env, ["blockMesh"], case)
    return case


def test_coupled_film_closed_form(tmp_path, foam_env):
    """The coupled solve to h = 1.8 mm: force within 1 % of the closed form
    at every step (the band of the segregated loop's test, its measured
    0.60 % plus 0.4 %; measured coupled: -0.23 % to -0.10 %), at most 5
    outer iterations per step (median; measured 3: 64 steps at 3, one at 5) and every step
    converged to the tutorial's residualControl (no warning)."""
    case = film(tmp_path, foam_env, "coupled", "coupled", 0.2)
    log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
    assert "Pressure-velocity coupling coupled" in log
    outer = [int(n) for _, n in PROGRESS.findall(log)]
    assert len(outer) > 20, log[-2000:]
    assert statistics.median(outer) <= 5, outer
    assert "not converged" not in log
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    err = d["force"]/(8*MU*d["velocity"]*L**3/d["gap"]**3) - 1
    assert np.all(np.abs(err) < 0.01), (err.min(), err.max())


def test_unconverged_step_warns(tmp_path, foam_env):
    """A step that ends at the outer-iteration cap says which step and
    what residual (segregated, 3 outer iterations: far from 1e-6)."""
    case = film(tmp_path, foam_env, "capped", "segregated", 3e-4, nOuter=3)
    log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
    m = re.search(r"Step 1 \(t = \S+ s\) not converged in 3 outer iterations:"
                  r" max\|dp\|/max\(range\(p\), pScale\) = (\S+) above"
                  r" residualControl p tolerance 1e-06", log)
    assert m, log[-3000:]
    assert float(m.group(1)) > 1e-6


def test_divergence_names_the_cause(tmp_path, foam_env):
    """Outer iterations that diverge in a film without air (U relaxation
    0.95: measured to blow up in step 1) stop naming the relaxation, not
    the air floor viscosityRatioMin, and suggest the coupled solve."""
    case = film(tmp_path, foam_env, "diverge", "segregated", 3e-4)
    f = FoamFile(case / "system" / "fvSolution")
    for key in ("U", "UFinal"):
        f[("relaxationFactors", "equations", key)] = 0.95
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    out = proc.stdout
    assert proc.returncode != 0
    assert "FOAM FATAL ERROR" in out, out[-3000:]
    msg = out[out.index("FOAM FATAL ERROR"):]
    assert "diverged within the time step" in msg, msg
    assert "largest air fraction 0)" in msg
    assert "there is no air" in msg and "p 0.3, U 0.95" in msg
    assert "viscosityRatioMin" not in msg
    assert "set coupling coupled" in msg


def test_unknown_coupling(tmp_path, foam_env):
    case = film(tmp_path, foam_env, "typo", "couple", 3e-4)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    assert proc.returncode != 0
    assert "Unknown coupling couple" in proc.stdout
    assert "valid: segregated, coupled" in proc.stdout


def test_coupled_parallel_stops(tmp_path, foam_env):
    """The block solve is serial (Eigen): a decomposed run stops at once
    naming the entry to change."""
    case = film(tmp_path, foam_env, "parallel", "coupled", 3e-4)
    FoamFile(case / "system" / "decomposeParDict")["numberOfSubdomains"] = 2
    run_app(foam_env, ["decomposePar"], case)
    proc = run_app(foam_env, ["mpirun", "-np", "2", "squeezeFlowFoam",
                              "-parallel"], case, check=False)
    assert proc.returncode != 0
    assert "serial only" in proc.stdout
    assert "coupling segregated" in proc.stdout


NONISO = REPO / "tutorials" / "squeezeFlowFoam" / "nonIsothermal"


def nonIsothermal(tmp_path, foam_env, name, reuseFactors, thermal=True):
    """tutorials/squeezeFlowFoam/nonIsothermal (Cross-WLF, Tait, energy,
    crystallisation, fibres, vents with air), coupled, 5 steps of 1e-4 s."""
    case = tmp_path / name
    shutil.copytree(NONISO, case)
    shutil.copytree(case / "0.orig", case / "0")
    f = FoamFile(case / "system" / "fvSolution")
    f[("PIMPLE", "coupling")] = "coupled"
    f[("PIMPLE", "nOuterCorrectors")] = 20
    f[("PIMPLE", "reuseFactors")] = reuseFactors
    for key in ("p", "pFinal"):
        f[("relaxationFactors", "fields", key)] = 1
    for key in ("U", "UFinal"):
        f[("relaxationFactors", "equations", key)] = 1
    c = FoamFile(case / "system" / "controlDict")
    if not thermal:
        props = case / "constant" / "squeezeFlowProperties"
        for key in ("thermal", "crystallisation", "fibreOrientation"):
            set_entry(props, key, "off")
        del c["functions", "energy"]
    c["endTime"] = 5.05e-4
    c["adjustTimeStep"] = False
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
    outer = [int(n) for _, n in PROGRESS.findall(log)]
    force = load_dat(case / "postProcessing" / "pressForce" / "0"
                     / "pressForce.dat")["force"]
    return log, outer, force


def test_coupled_nonIsothermal_converges(tmp_path, foam_env):
    """nonIsothermal with the coupled solve: every step converged to the
    tutorial's residualControl (no warning; before reuseFactorsMaxRate the
    factors of step 1, taken at rest without the flux linearisation,
    converged at 0.65 an iteration to the cap of 20 and step 2 diverged in
    the vent air), below the cap (measured 10 12 14 10 10), and the force
    of each step equal to that of fresh factors at every outer iteration
    (reuseFactors no, measured 8 12 13 10 10) to 1e-5 relative: both meet
    max|dp| < 1e-6 of the pressure range, the force is the integral of p
    (measured agreement 1e-9).  The cooled skin (Cross-WLF) carries more
    than the isothermal film: at step 5 +4.5 % measured (5135 N against
    4913 N with thermal off, coupled), at least +2 % demanded.  About
    15 s."""
    log, outer, force = nonIsothermal(tmp_path, foam_env, "reuse", True)
    assert len(outer) == 5, log[-3000:]
    assert "not converged" not in log, log[-3000:]
    assert max(outer) < 20, outer
    log0, outer0, force0 = nonIsothermal(tmp_path, foam_env, "fresh", False)
    assert "not converged" not in log0, log0[-3000:]
    assert np.allclose(force, force0, rtol=1e-5, atol=0), (force, force0)
    log1, outer1, force1 = nonIsothermal(tmp_path, foam_env, "isothermal",
                                         True, thermal=False)
    assert "not converged" not in log1, log1[-3000:]
    assert force[-1] > 1.02*force1[-1], (force[-1], force1[-1])
