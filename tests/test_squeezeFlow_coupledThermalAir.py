"""squeezeFlowFoam's block-coupled solve (PIMPLE coupling coupled) on
tutorials/squeezeFlowFoam/nonIsothermal with the tutorial's adjustable
time step (maxCo 0.5), issue 15.

Why it diverged in step 5: the air between the tools (150 C) cools from
290 C within the first milliseconds and contracts (the energy equation's
wall-cell conduction), which draws air in through the vent at 2-5 m/s.
At the tutorial's air viscosity floor, viscosityRatioMin 1e-4 of the melt's
zero-shear viscosity (about 6 Pa s, 3e5 times air), that inflow needs a
suction beyond the ambient pressure: the air next to the vent fell to
67 kPa in the last converged step and the next outer iteration went
negative.  The segregated loop never converges these steps (100 outer
iterations, residual about 1e-4) and so never meets it.  With the floor at
1e-6 the coupled run converges every step.
"""

import re
import shutil
import statistics

import pytest
from foamlib import FoamFile

from conftest import REPO, run_app

NONISO = REPO / "tutorials" / "squeezeFlowFoam" / "nonIsothermal"
PROGRESS = re.compile(r"(?m)^Time = \S+  step (\d+)  outer (\d+)  ")


def coupled_case(tmp_path, foam_env, name, viscosityRatioMin, endTime):
    case = tmp_path / name
    shutil.copytree(NONISO, case)
    shutil.copytree(case / "0.orig", case / "0")
    f = FoamFile(case / "system" / "fvSolution")
    f[("PIMPLE", "coupling")] = "coupled"
    f[("PIMPLE", "nOuterCorrectors")] = 20
    for key in ("p", "pFinal"):
        f[("relaxationFactors", "fields", key)] = 1
    for key in ("U", "UFinal"):
        f[("relaxationFactors", "equations", key)] = 1
    FoamFile(case / "system" / "controlDict")["endTime"] = endTime
    props = FoamFile(case / "constant" / "squeezeFlowProperties")
    props[("air", "viscosityRatioMin")] = viscosityRatioMin
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    return case


def test_coupled_adjustable_step_converges(tmp_path, foam_env):
    """Floor 1e-6, the tutorial's adjustable step to t = 6e-4 s (through
    the steps of dt 1.5-3e-5 s where the floor 1e-4 diverges): every step
    converged to residualControl (no warning) below the cap of 20 (measured
    11 11 11 11 10 10 8 7 8 8 8 8 8).  About 6 s."""
    case = coupled_case(tmp_path, foam_env, "floor1e-6", 1e-6, 6e-4)
    log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
    outer = [int(n) for _, n in PROGRESS.findall(log)]
    assert len(outer) >= 10, log[-3000:]
    assert "not converged" not in log, log[-3000:]
    assert max(outer) < 20, outer


@pytest.mark.slow
def test_air_floor_divergence_names_the_floor(tmp_path, foam_env):
    """The tutorial's floor 1e-4: the run stops (in step 9, measured) and
    says the air was sucked below the vent pressure and that the floor is
    to be lowered, not raised (at a fixed 3e-5 s step, crystallisation and
    fibres off, floors 1e-4 and 1e-3 diverge in step 2, 1e-5 and 1e-6 run
    15 steps converged: measured).  About 25 s."""
    case = coupled_case(tmp_path, foam_env, "floor1e-4", 1e-4, 6e-4)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    out = proc.stdout
    assert proc.returncode != 0
    msg = out[out.index("FOAM FATAL ERROR"):]
    assert "makes the air too viscous" in msg, msg
    assert "the air was sucked to" in msg, msg
    assert "lower viscosityRatioMin" in msg, msg
    assert "raise the air viscosity floor" not in msg, msg
