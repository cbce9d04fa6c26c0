"""Shear-thinning squeeze film (issue 15, deliverable 4): squeezeFlowFoam
against the lubrication closed forms of formflow.shearThinningSqueeze
(power law, exact; Cross with a Newtonian plateau, by Gauss quadrature to
1e-12; derivation in doc/shearThinningSqueeze.md).

Case: tutorials/squeezeFlowFoam/stefanFilm (planar film, no slip, the melt
fills the gap between plates of half-length L = 20 mm, vent at x = L)
with h0 = 1 mm, so L/h = 20 (lubrication), the default 160 x 16 mesh;
three steps of 2 ms (0.2 % of the gap each; the force at a gap is
quasi-steady; two steps in the default tier), started from the
lubrication velocity of the law (at U = 0
a shear-thinning law sits at its cap etaMax everywhere and the first outer
iterations diverge).  Power law K = 1e4 Pa s^n, etaMax 1e5 Pa s (reached
only where the shear rate is below 0.01 1/s at n = 0.5, 0.056 1/s at
n = 0.2: the core of the film at the plates' centre); Cross eta0 = 1e4
Pa s, tauStar = 2e4 Pa, n = 0.3 (plateau in the centre and the core,
thinning by up to 60x at the edge).

faceShearRate yes (squeezeFlowProperties): the face viscosity from the
face's own shear rate.  Without it (the default, interpolated cell
viscosities, the tool face given the wall cell's viscosity) the error
converges at first order: +16.3, +7.6, +3.9 % (n = 0.2; 8, 16, 32 cells
across the gap, the last not converged in 400 outer iterations) and
+6.94, +2.89 % (Cross, 8 and 16).

Tolerances
- 1 % at the default mesh, the issue's band.  Measured (second step,
  h = 0.996 mm): n = 1 -0.60 %, n = 0.5 -0.18 %, n = 0.2 +0.87 %, Cross
  -0.12 %.  At n = 0.2 this rests on the cancellation of about -1.1 %
  discretisation error and +2.0 % of non-lubrication stress (the
  mesh-converged limit, doc/shearThinningSqueeze.md).  The n = 1 error
  is that of the tutorial stefanFilm at L/h = 20
  (its README: -0.60 %).
- Slow tier, three meshes (8, 16, 32 cells across the gap): observed
  order log2(e8 - e16)/(e16 - e32) above 1.8 (second order; first order
  gives 1); measured with four steps 1.93 (n = 0.5), 1.95 (n = 1), 1.88
  (Cross; not in the test: 40 s), 1.75 (n = 0.2, not in the test: its
  32-cell run needs up to 950 outer iterations a step).
"""

import re
import shutil

import numpy as np
import pytest

from conftest import REPO, run_app
from formflow.shearThinningSqueeze import (crossSqueezeForce,
                                           powerLawFilmVelocity,
                                           powerLawPlanarForce)
from formflow.studies import load_dat

TUTORIAL = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilm"
L = 20e-3       # [m], plate half-length (blockMeshDict)
H0 = 1e-3       # [m], initial gap of these runs
V = 1e-3        # [m/s], pressProperties
K = 1e4         # [Pa s^n]
CROSS = dict(eta0=1e4, tauStar=2e4, n=0.3)


def sub(path, pattern, repl):
    text = path.read_text()
    new, k = re.subn(pattern, repl, text, count=1, flags=re.M)
    assert k == 1, (path, pattern)
    path.write_text(new)


def film_case(env, root, name, law, nGap=16, steps=3, faceShearRate=True):
    """The planar film at L/h = 20, nGap cells across (10 nGap along),
    with viscosity card law = ("powerLaw", n) or ("Cross", n)."""
    case = root / name
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    bm = case / "system" / "blockMeshDict"
    sub(bm, r"^h0 .*$", "h0      1;")
    sub(bm, r"^nX .*$", "nX      %d;" % (10*nGap))
    sub(bm, r"^nGap .*$", "nGap    %d;" % nGap)
    sub(case / "constant" / "pressProperties", r"^finalGap .*$",
        "finalGap 0.5e-3;")
    cd = case / "system" / "controlDict"
    sub(cd, r"^endTime .*$", "endTime %g;" % (0.002*steps))
    sub(cd, r"^deltaT .*$", "deltaT 0.002;")
    sub(cd, r"^writeInterval .*$", "writeInterval %g;" % (0.002*steps))
    sub(cd, r"^maxDeltaT .*$", "maxDeltaT 0.002;")
    sub(case / "system" / "fvSolution", r"nOuterCorrectors +\d+;",
        "nOuterCorrectors 400;")
    model, n = law
    if model == "powerLaw":
        card = ("viscosity { model powerLaw; powerLawCoeffs { K %g; n %g; "
                "etaMax 1e5; } }" % (K, n))
    else:
        card = ("viscosity { model Cross; CrossCoeffs { eta0 %g; "
                "tauStar %g; n %g; } }"
                % (CROSS["eta0"], CROSS["tauStar"], n))
    mp = case / "constant" / "materialProperties"
    text, k = re.subn(r"viscosity\s*\{.*?\n\}\n", card + "\n",
                      mp.read_text(), flags=re.S)
    assert k == 1
    mp.write_text(text)
    if faceShearRate:
        with open(case / "constant" / "squeezeFlowProperties", "a") as f:
            f.write("\nfaceShearRate yes;\n")
    run_app(env, ["blockMesh"], case)

    # Start field: the lubrication velocity (n of the power law, the
    # Newtonian profile for Cross), cell centres of the uniform block
    nX = 10*nGap
    x = (np.arange(nX) + 0.5)*L/nX
    y = (np.arange(nGap) + 0.5)*H0/nGap
    X, Y = np.meshgrid(x, y)
    u, v = powerLawFilmVelocity(n if model == "powerLaw" else 1.0, V, X, Y,
                                H0)
    Uf = case / "0" / "U"
    body = "\n".join("(%.10g %.10g 0)" % uv for uv in zip(u.ravel(),
                                                          v.ravel()))
    sub(Uf, r"^internalField .*$", "internalField   nonuniform "
        "List<vector> %d\n(\n%s\n);" % (u.size, body.replace("\\", "")))
    return case


def force_error(env, case, law):
    log = run_app(env, ["squeezeFlowFoam"], case).stdout
    assert "\nEnd\n" in log
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    model, n = law
    h, Vd = d["gap"][-1], d["velocity"][-1]
    if model == "powerLaw":
        F = powerLawPlanarForce(K, n, Vd, L, h)
    else:
        F = crossSqueezeForce(CROSS["eta0"], CROSS["tauStar"], n, Vd, L, h)
    return d["force"][-1]/F - 1, log


LAWS = [("powerLaw", 1.0), ("powerLaw", 0.5), ("powerLaw", 0.2),
        ("Cross", 0.3)]


@pytest.mark.parametrize("law", LAWS, ids=["n1", "n0.5", "n0.2", "Cross"])
def test_default_mesh_within_one_percent(tmp_path, foam_env, law):
    case = film_case(foam_env, tmp_path, "film", law, steps=2)
    err, log = force_error(foam_env, case, law)
    print(law, "error %+.4f %%" % (100*err))
    assert "faceShearRate  yes" in log
    assert abs(err) < 0.01, err


@pytest.mark.slow
@pytest.mark.parametrize("law", [("powerLaw", 0.5), ("powerLaw", 1.0)],
                         ids=["n0.5", "n1"])
def test_second_order_on_three_meshes(tmp_path, foam_env, law):
    errs = []
    for nGap in (8, 16, 32):
        case = film_case(foam_env, tmp_path, "g%d" % nGap, law, nGap=nGap)
        errs.append(force_error(foam_env, case, law)[0])
    order = np.log2((errs[0] - errs[1])/(errs[1] - errs[2]))
    print(law, "errors", errs, "order", order)
    assert order > 1.8, (errs, order)
