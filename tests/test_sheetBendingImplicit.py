"""The bending tangent of the implicit schemes (issue 18): bending
basicShellTriangle under integration implicit and quasiStatic
(sheetBending::tangents: central differences of every face's bending
element, its triangles and the nodes across their edges, over its nodes'
coordinates with the scheme's velocities v(x); assembled with the
membrane triangles' blocks by membraneSheet::triangleTangents).

- the cantilever strip under its own weight (tests/test_sheetBending.py's
  case and band, q L^4/(8 D)), Newmark with the explicit test's damping to
  rest;
- the simply supported plate against Navier's series in one quasiStatic
  step (bending makes the flat sheet's static problem regular: no
  implicit start);
- Newton's convergence order on a large-deflection cantilever.

The strip runs with wrinkling false: bent about its mid-surface its
membrane strain is O(w^2/L^2) ~ 1e-5 of either sign, at the kink of the
tension-field relaxation (sigma_2 = 0), where the residual is not
differentiable: with wrinkling Newton converges linearly there (measured
0.77 per iteration, stuck at 1e-2 of the first residual after 15
iterations).  The strain is 1e-5: the static answer is that of the
explicit test with wrinkling (+0.4859 % there and here).
"""

import numpy as np
import pytest

from test_implicitMembrane import newton_steps
from test_sheetBending import (CB, CL, CT, MODELS, PA, PT, RHO,
                               cantilever_reference, navier_centre,
                               rect_case, rigidity, run)


def cantilever_implicit(env, path, g, endTime, dt=0.005, damping=True,
                        model="basicShellTriangle"):
    """The strip of test_sheetBending.cantilever (20 faces) under Newmark
    with steps dt, the explicit test's damping 2 omega_1."""
    D = rigidity(CT)
    omega1 = 1.875**2 * np.sqrt(D / (RHO * CT)) / CL**2
    case = rect_case(path / ("implicit%s%g" % (model, g)), 20, 1, CL, CB, CT,
                     f"""
clampedPatches (left);
gravity (0 0 -{g});
pressure constant 0;
planeStrainDirection (0 1 0);
damping {2 * omega1 if damping else 0};
wrinkling false;
bending {model};
integration implicit;
implicitCoeffs {{ deltaT {dt}; maxDeltaT {dt}; }}
""", endTime=endTime, monitor=1)
    return run(env, case)


@pytest.mark.parametrize("model", MODELS)
def test_cantilever_implicit(tmp_path, foam_env, model):
    """Tip deflection within 2 % at 20 faces (the explicit test's band;
    measured +0.4859 %, explicit +0.4859 %), at rest (kinetic energy below
    1e-6 of the strain energy, the explicit test's criterion), every step
    converged (measured 70 steps, 2 to 4 Newton iterations)."""
    log, mon = cantilever_implicit(foam_env, tmp_path, 1.0, 0.35,
                                   model=model)
    steps = newton_steps(log)
    assert len(steps) == 70 and all(s[4] for s in steps)
    assert mon["kineticEnergy"][-1] < 1e-6 * mon["internalEnergy"][-1]
    err = mon["maxDisplacement"][-1] / cantilever_reference() - 1
    print("implicit cantilever error", err,
          "iterations", [s[3] for s in steps])
    assert abs(err) < 0.02


@pytest.mark.parametrize("model", MODELS)
def test_simply_supported_plate_quasi_static(tmp_path, foam_env, model):
    """Centre deflection against Navier's series within 2 % at 16 x 16
    (the explicit test's band; measured +1.2276 %, explicit +1.2275 %)
    in one quasiStatic step of at most 3 Newton iterations."""
    D = rigidity(PT)
    p = 1e-3 * PT * D / PA**4
    case = rect_case(tmp_path / "plate", 16, 16, PA, PA, PT, f"""
clampedPatches (left right front rear);
gravity (0 0 0);
pressure constant {p};
bending {model};
{model}Coeffs {{ clampedEdges simplySupported; }}
integration quasiStatic;
quasiStaticCoeffs {{ deltaT 1; maxDeltaT 1; }}
""", endTime=1, monitor=1)
    log, mon = run(foam_env, case)
    steps = newton_steps(log)
    assert len(steps) == 1 and steps[0][4] and steps[0][3] <= 3
    err = mon["maxDisplacement"][-1] / navier_centre(p, PA, D) - 1
    print("quasiStatic plate error", err, "Newton", steps[0][5])
    assert abs(err) < 0.02


@pytest.mark.parametrize("model", MODELS)
def test_newton_quadratic_with_bending(tmp_path, foam_env, model):
    """Large deflection (g = 60: q L^4/(8 D) = 0.27 L), undamped, 10
    steps of 2 ms: near the solution the residual falls quadratically.
    test_implicitMembrane's measure: with e_k = |R_k|/|R_0|, log
    e_(k+1)/log e_k -> 2 (a linear rate rho gives 1 + log rho/log e_k ->
    1) on the last pair of every step above the round-off floor; band 1.6
    to 3.0 on the median, as there.  Floor 1e-8 N: 100 x the residual's
    round-off (measured 3e-11 to 1.2e-10 N, the in-plane stiffness E t
    times the positions' round-off)."""
    log, mon = cantilever_implicit(foam_env, tmp_path, 60.0, 0.02, 0.002,
                                   damping=False, model=model)
    steps = newton_steps(log)
    assert len(steps) == 10 and all(s[4] for s in steps)
    ratios = []
    for s in steps:
        e = np.array(s[5]) / s[5][0]
        k = max(i for i in range(len(e)) if s[5][i] > 1e-8)
        ratios.append(np.log(e[k]) / np.log(e[k - 1]))
    print("log ratios", np.round(ratios, 2), "iterations",
          [s[3] for s in steps], "tip", mon["maxDisplacement"][-1])
    assert 1.6 < np.median(ratios) < 3.0
