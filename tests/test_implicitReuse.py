"""Reuse in the implicit Newton iteration (issue 14, the fine hat forming):
tangentReuse (a modified Newton keeping the tangent over iterations and
steps of one step size) and the BiCGSTAB coefficients (BiCGSTABCoeffs:
tolerance, fillFactor, dropTolerance, reusePreconditioner).

Both only change the path to the converged step, not its convergence
test: the implicit inflation of the clamped Mooney-Rivlin disc with them
must meet the shooting reference within the 2% band of the default run
(test_implicitMembrane.py), reach the same nodes as the default (direct,
Newton-Raphson) run within the Newton tolerance, and the log must show
that the reuse happened (fewer tangents than iterations, fewer
factorisations than solves).
"""

import re

import numpy as np

from test_implicitMembrane import (final_points, implicit_case,  # noqa: F401
                                   implicit_inflation, newton_steps)
from test_membrane_inflation import mesh_and_run, pole_height_errors, \
    read_monitor

TANGENTS_RE = re.compile(r"\) solve \S+ s tangents (\d+)")
BICG_RE = re.compile(
    r"^BiCGSTAB: (\d+) solves, (\d+) iterations, (\d+) preconditioner "
    r"factorisations", re.M)


def test_tangent_and_preconditioner_reuse(tmp_path, foam_env,
                                          implicit_inflation):  # noqa: F811
    """The implicit inflation with tangentReuse 5 and BiCGSTAB reusing a
    cheaper incomplete LU (the fine hat's settings).  Bands: the pole
    height within 2% of the shooting reference (the default run's band);
    the nodes at 1.2 s within 1e-9 m of the default run: both converge
    Newton to 1e-8 of the force scale, about 1e-9 m of the 0.065 m pole
    height (the band of test_linear_solvers; measured 3.0e-11 m)."""
    case = implicit_case(
        tmp_path, "reuse", "implicit",
        "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; linearSolver BiCGSTAB;"
        " tangentReuse 5; BiCGSTABCoeffs { tolerance 1e-10;"
        " reusePreconditioner 10; fillFactor 3; dropTolerance 1e-4; } }")
    log = mesh_and_run(foam_env, case)
    for entry in ("tangentReuse", "reusePreconditioner", "fillFactor",
                  "dropTolerance"):
        assert entry in log, entry
    steps = newton_steps(log)
    assert steps and all(s[4] for s in steps)

    # The reuse happened
    nIter = sum(s[3] for s in steps)
    tangents = [int(m) for m in TANGENTS_RE.findall(log)]
    print("Newton iterations", nIter, "tangents", tangents[-1])
    assert tangents and tangents[-1] < nIter
    m = BICG_RE.search(log)
    assert m, "no BiCGSTAB summary"
    nSolves, nFact = int(m.group(1)), int(m.group(3))
    print("BiCGSTAB solves", nSolves, "factorisations", nFact)
    assert nFact < nSolves

    mon = read_monitor(case)
    errors = pole_height_errors(mon, [1000, 3000, 5000])
    print("reuse pole height errors", errors, len(steps), "steps")
    for pk, e in errors.items():
        assert abs(e) < 0.02, (pk, e)
    dx = np.abs(final_points(case)
                - final_points(implicit_inflation[0])).max()
    print("largest node difference to direct", dx, "m")
    assert dx < 1e-9
