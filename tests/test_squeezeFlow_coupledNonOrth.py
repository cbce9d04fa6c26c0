"""coupling coupled, PIMPLE nonOrthogonalCorrection (issue 15): the
non-orthogonal correction of snGrad(p) (and of the momentum Laplacian)
linearised in the block matrix changes how the outer iterations get there,
not where they converge.

On the coarse hat-section flow (non-orthogonality 16.8 deg mean, 23.8 max)
the final press force of `implicit` must equal that of `explicit` (today's
lagged correction) to 1e-5 relative: both converge the same discrete
equations to the residualControl tolerance 1e-6 of the relative pressure
change, so their difference is of that order (measured 2.5e-7 to 8.1 s,
doc/benchmarks.md); an error in the linearisation that is not cancelled at
convergence (a J x0 term missing from the right-hand side) shifts the
pressure by the lagged correction itself, a few per cent of the force.
"""

import importlib.machinery
import importlib.util

import pytest

from formflow.foamcase import REPO


def _bench():
    path = str(REPO / "scripts" / "benchmarkCoupling")
    loader = importlib.machinery.SourceFileLoader("benchmarkCoupling", path)
    spec = importlib.util.spec_from_loader("benchmarkCoupling", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


@pytest.mark.slow
def test_implicit_nonorth_same_force(tmp_path):
    bench = _bench()
    runs = {
        mode: bench.measure("hatFlow", tmp_path, "coupled/" + mode, 8.02)
        for mode in ("explicit", "implicit")
    }
    for mode, r in runs.items():
        assert r["code"] == 0, (mode, r["dir"])
        assert r["steps"] > 0 and r["warnings"] == 0, (mode, r)
    e, i = runs["explicit"], runs["implicit"]
    assert i["steps"] == e["steps"]
    assert abs(i["force"] - e["force"]) <= 1e-5*abs(e["force"]), (e, i)
