"""The Cross-WLF melt under integration implicit with the analytic element
tangent (membraneElement, membraneLaws::viscous::tangents): the explicit
verifications' closed forms and bands, and Newton's convergence.

- test_membrane_inflation.test_viscous_equibiaxial's square patch, its
  edge stretched equibiaxially at the constant rate 1/s for 0.2 s: sigma
  = 6 eta e (the biaxial Trouton ratio) with eta at the shear rate
  sqrt(12) e within 0.5 % (the explicit band: inertia 18 Pa against 1e5
  Pa and the rate's lag), h = h0/lambda^2 within 5e-3 (see below);
- every step converged, and quadratically: in the steps of three or more
  iterations each residual between 1e-5 and 1e-3 of the first is followed
  by one at most ~|R|^2
  relative (r_k+1/r0 < 10 (r_k/r0)^2), which a tangent without the rate
  part dS/dEdot (linear convergence at dt = 1e-3 s) does not meet.
"""
import re

import numpy as np

from test_membrane_hatFeatures import read_area_scalar
from test_membrane_inflation import (H0, cross_wlf, mesh_and_run,
                                     viscous_stretch_case)

IMPLICIT = ("integration implicit;\n"
            "implicitCoeffs { deltaT 1e-3; maxDeltaT 5e-3; }\n")


def test_viscous_equibiaxial_implicit(tmp_path, foam_env):
    case, rate, lam = viscous_stretch_case(tmp_path, "viscous", "viscous",
                                           IMPLICIT)
    log = mesh_and_run(foam_env, case)
    assert "model viscous" in log
    assert "NOT CONVERGED" not in log
    s1 = read_area_scalar(case / "0.2" / "sigma1", 36)
    s2 = read_area_scalar(case / "0.2" / "sigma2", 36)
    h = read_area_scalar(case / "0.2" / "h", 36)
    sigma = 6 * cross_wlf(533.15, np.sqrt(12) * rate) * rate
    print("implicit viscous sigma", s1.mean(), s2.mean(), sigma)
    assert np.allclose(s1, sigma, rtol=5e-3)
    assert np.allclose(s2, sigma, rtol=5e-3)
    # h: 5e-3, not the explicit 1e-3: the implicit solution is not quite
    # homogeneous next to the clamped edge (measured -0.26 % to +0.27 %
    # at maxDeltaT 5e-3, -0.17 % to +0.17 % at 1e-3); a property of the
    # scheme, not of the tangent (Newton converges on calcForces'
    # residual whatever the tangent)
    assert np.allclose(h, H0 / lam**2, rtol=5e-3)

    steps = re.findall(r"^implicit: t = \S+ dt = \S+ Newton (\d+) \|R\| ="
                       r"([ 0-9.eE+-]+)\(tol", log, re.M)
    assert len(steps) > 20
    checked = 0
    for n, hist in steps:
        r = [float(v) for v in hist.split()]
        if len(r) < 3:
            continue
        for a, b in zip(r[:-1], r[1:]):
            # above 1e-5 r0: the quadratic prediction (1e-10 r0) stays
            # above the round-off floor of the residual (~1e-13 r0)
            if 1e-5 * r[0] < a < 1e-3 * r[0]:
                assert b / r[0] < 10 * (a / r[0])**2, (n, r)
                checked += 1
    print("quadratic checks", checked, "of", len(steps), "steps")
    assert checked > 10
