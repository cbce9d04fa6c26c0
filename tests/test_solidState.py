"""Solid-state stress (libformFlowSolidState) through materialCurves.

St. Venant-Kirchhoff (Doerr et al., eq. 9): S = C : E with
E = (F^T F - Fmolten^T Fmolten)/2 and sigma = F S F^T / J.  The reference
values are computed here independently with numpy: the fourth-order
stiffness is built from the engineering constants, rotated to the global
axes with einsum and contracted with the strain, while the library works
with a Voigt-like normal block and rotates the strain instead.
"""

import re

import numpy as np
import pytest
from scipy.optimize import minimize

from conftest import assert_fatal_io

# Round-off: the library and numpy evaluate the same stress with a few
# dozen floating-point operations of relative error 1.1e-16 each, and the
# CSV keeps 15 significant digits (5e-16): 1e-12 of the largest stress
# leaves a margin of about 100 on both.
ROUND_OFF = 1e-12

E_ISO, NU_ISO = 3e9, 0.35

ORTHO = dict(E1=20e9, E2=10e9, E3=4e9, nu12=0.3, nu13=0.35, nu23=0.4,
             G12=3e9, G13=1.5e9, G23=1.2e9)


def isotropic_card(model="StVenantKirchhoff", coeffs=None):
    coeffs = coeffs or "E %g; nu %g;" % (E_ISO, NU_ISO)
    return ("solidState\n{\n    model %s;\n    %sCoeffs { %s }\n}\n"
            % (model, model, coeffs))


def orthotropic_card(e1=None, e2=None, **overrides):
    values = dict(ORTHO, **overrides)
    body = " ".join("%s %.17g;" % kv for kv in values.items())
    if e1 is not None:
        body += " e1 (%g %g %g);" % tuple(e1)
    if e2 is not None:
        body += " e2 (%g %g %g);" % tuple(e2)
    return ("solidState\n{\n    model StVenantKirchhoff;\n"
            "    StVenantKirchhoffCoeffs { %s }\n}\n" % body)


def curves(stretchMin=0.7, stretchMax=1.4, points=29, Fmolten=None,
           extra=""):
    text = ("solidState { stretchMin %g; stretchMax %g; points %d; %s"
            % (stretchMin, stretchMax, points, extra))
    if Fmolten is not None:
        text += " Fmolten (%s);" % " ".join("%.17g" % v
                                            for v in np.ravel(Fmolten))
    return text + " }\n"


def lame(E, nu):
    return E*nu/((1 + nu)*(1 - 2*nu)), E/(2*(1 + nu))


def stiffness_material(E1, E2, E3, nu12, nu13, nu23, G12, G13, G23):
    """Fourth-order stiffness in the material axes."""
    compliance = np.array([
        [1/E1, -nu12/E1, -nu13/E1],
        [-nu12/E1, 1/E2, -nu23/E2],
        [-nu13/E1, -nu23/E2, 1/E3]])
    Cn = np.linalg.inv(compliance)
    C = np.zeros((3, 3, 3, 3))
    for i in range(3):
        for j in range(3):
            C[i, i, j, j] = Cn[i, j]
    for (i, j), G in {(0, 1): G12, (0, 2): G13, (1, 2): G23}.items():
        C[i, j, i, j] = C[i, j, j, i] = C[j, i, i, j] = C[j, i, j, i] = G
    return C


def axes(e1=(1, 0, 0), e2=(0, 1, 0)):
    """Rows e1, e2, e3 (orthonormalised as documented)."""
    e1 = np.asarray(e1, float)/np.linalg.norm(e1)
    e2 = np.asarray(e2, float)
    e2 = e2 - e2.dot(e1)*e1
    e2 /= np.linalg.norm(e2)
    return np.array([e1, e2, np.cross(e1, e2)])


def stiffness_global(C, R):
    return np.einsum("ai,bj,ck,dl,abcd->ijkl", R, R, R, R, C)


def reference_table(C, stretches, Fm=np.eye(3)):
    """Columns S11..sigma33 of solidState.csv from numpy."""
    out = {}
    for k, name in enumerate(("11", "22", "33")):
        S_k, sigma_k = [], []
        for l in stretches:
            Fs = np.eye(3)
            Fs[k, k] = l
            F = Fs @ Fm
            E = 0.5*(F.T @ F - Fm.T @ Fm)
            S = np.einsum("ijkl,kl->ij", C, E)
            sigma = F @ S @ F.T/np.linalg.det(F)
            S_k.append(S[k, k])
            sigma_k.append(sigma[k, k])
        out["S" + name] = np.array(S_k)
        out["sigma" + name] = np.array(sigma_k)
    return out


def max_wave_modulus(C):
    """Largest eigenvalue of the acoustic tensor C_ijkl n_j n_l over unit
    n, by multi-start Nelder-Mead."""
    def lam(x):
        t, p = x
        n = np.array([np.sin(t)*np.cos(p), np.sin(t)*np.sin(p), np.cos(t)])
        return np.linalg.eigvalsh(np.einsum("ijkl,j,l->ik", C, n, n))[-1]

    starts = [(t, p) for t in np.linspace(0, np.pi, 13)
              for p in np.linspace(0, 2*np.pi, 25)]
    starts.sort(key=lambda x: -lam(x))
    best = max(lam(x) for x in starts)
    for x0 in starts[:8]:
        res = minimize(lambda x: -lam(x), x0, method="Nelder-Mead",
                       options=dict(xatol=1e-12, fatol=1e-6, maxiter=4000))
        best = max(best, -res.fun)
    return best


def logged(run, key):
    match = re.findall(r"^\s*%s\s+(\S+) Pa" % key, run.log, re.M)
    assert match, run.log[-3000:]
    return float(match[-1])


def assert_close(a, b, scale, rel=ROUND_OFF):
    np.testing.assert_allclose(a, b, rtol=0, atol=rel*scale)


# --------------------------------------------------------------------------
# Isotropic St. Venant-Kirchhoff: closed forms at finite strain

def test_isotropic_uniaxial_strain_closed_form(material_curves):
    run = material_curves(isotropic_card(), curves())
    assert "Selecting solidState model StVenantKirchhoff" in run.log
    t = run.csv("solidState")
    l = t["stretch"]
    assert len(l) == 29 and l[0] == 0.7 and l[-1] == 1.4

    # Uniaxial strain F = diag(l, 1, 1): E11 = (l^2 - 1)/2 only, so
    # S11 = (lambda + 2 mu)(l^2 - 1)/2 exactly, and J = l gives
    # sigma11 = l^2 S11 / l = l S11; the same along y and z (isotropy)
    lam, mu = lame(E_ISO, NU_ISO)
    S = (lam + 2*mu)*(l**2 - 1)/2
    scale = np.abs(S).max()
    for c in ("11", "22", "33"):
        assert_close(t["S" + c], S, scale)
        assert_close(t["sigma" + c], l*S, scale)

    # P-wave modulus of the isotropic solid; the log keeps 15 digits
    assert logged(run, "maxWaveModulus") == pytest.approx(
        lam + 2*mu, rel=1e-13)


def test_defaults(material_curves):
    # A bare run (no materialCurvesDict): 41 stretches over 0.9 .. 1.1
    run = material_curves(isotropic_card())
    t = run.csv("solidState")
    np.testing.assert_allclose(t["stretch"], np.linspace(0.9, 1.1, 41),
                               rtol=0, atol=1e-15)
    assert "stretchMin     0.9 (default)" in run.log
    lam, mu = lame(E_ISO, NU_ISO)
    S = (lam + 2*mu)*(t["stretch"]**2 - 1)/2
    assert_close(t["S11"], S, np.abs(S).max())
    b = run.csv("solidStateBlend")
    assert len(b["X"]) == 5*6


def test_isotropic_small_strain_limit(material_curves):
    # Near l = 1 the uniaxial-strain stress is linear elastic,
    # sigma11 = (lambda + 2 mu)(l - 1) + O((l - 1)^2); with |l - 1| <= 1e-4
    # the relative nonlinearity is 3/2 |l - 1| <= 1.5e-4 (l S11 expanded):
    # tolerance 2e-4
    run = material_curves(isotropic_card(), curves(1 - 1e-4, 1 + 1e-4, 5))
    t = run.csv("solidState")
    lam, mu = lame(E_ISO, NU_ISO)
    dl = t["stretch"] - 1
    linear = (lam + 2*mu)*dl
    mask = np.abs(dl) > 1e-6
    np.testing.assert_allclose(t["sigma11"][mask], linear[mask], rtol=2e-4)


def test_isotropic_general_strain_matches_numpy(material_curves):
    # A general (sheared, non-symmetric) Fmolten: the whole table against
    # the numpy contraction of the isotropic fourth-order stiffness
    Fm = np.array([[1.1, 0.2, 0.0], [-0.05, 0.95, 0.1], [0.03, 0.0, 1.05]])
    run = material_curves(isotropic_card(), curves(Fmolten=Fm))
    t = run.csv("solidState")
    lam, mu = lame(E_ISO, NU_ISO)
    I = np.eye(3)
    C = (lam*np.einsum("ij,kl->ijkl", I, I)
         + mu*(np.einsum("ik,jl->ijkl", I, I)
               + np.einsum("il,jk->ijkl", I, I)))
    ref = reference_table(C, t["stretch"], Fm)
    scale = max(np.abs(v).max() for v in ref.values())
    for name, values in ref.items():
        assert_close(t[name], values, scale)


# --------------------------------------------------------------------------
# Orthotropic stiffness and material axes

@pytest.mark.parametrize("e1,e2,seen", [
    (None, None, (0, 1, 2)),             # default axes: x sees E1 ...
    ((0, 1, 0), (1, 0, 0), (1, 0, 2)),   # swapped: x sees material 2
    ((0, 0, 1), (1, 0, 0), (1, 2, 0)),   # e1 = z: z sees material 1
])
def test_orthotropic_axes(material_curves, e1, e2, seen):
    run = material_curves(orthotropic_card(e1, e2), curves())
    assert "Selecting solidState model StVenantKirchhoff" in run.log
    t = run.csv("solidState")
    l = t["stretch"]

    # Uniaxial strain along a material axis a: S = C_aaaa (l^2 - 1)/2
    # along that axis, C_aaaa the diagonal of the inverse compliance
    Cmat = stiffness_material(**ORTHO)
    scale = np.abs(Cmat).max()*np.abs(l**2 - 1).max()/2
    for k, c in enumerate(("11", "22", "33")):
        a = seen[k]
        S = Cmat[a, a, a, a]*(l**2 - 1)/2
        assert_close(t["S" + c], S, scale)
        assert_close(t["sigma" + c], l*S, scale)

    # The three columns differ, so the test can tell which axis is which
    assert np.abs(t["S11"] - t["S22"]).max() > 0.1*scale


def test_orthotropic_oblique_axes_match_numpy(material_curves):
    # Non-orthogonal input axes (e2 is orthonormalised against e1) and a
    # general Fmolten: the whole table against the rotated numpy stiffness
    e1, e2 = (1, 1, 0.5), (0, 1, 1)
    Fm = np.array([[1.05, 0.1, 0.0], [0.0, 0.9, -0.08], [0.02, 0.0, 1.1]])
    run = material_curves(orthotropic_card(e1, e2), curves(Fmolten=Fm))
    t = run.csv("solidState")
    C = stiffness_global(stiffness_material(**ORTHO), axes(e1, e2))
    ref = reference_table(C, t["stretch"], Fm)
    scale = max(np.abs(v).max() for v in ref.values())
    for name, values in ref.items():
        assert_close(t[name], values, scale)


@pytest.mark.parametrize("G12", [3e9, 12e9])
def test_orthotropic_max_wave_modulus(material_curves, G12):
    # Independent search of the largest acoustic eigenvalue (numpy
    # eigvalsh, multi-start Nelder-Mead on the whole sphere).  Both
    # searches converge on the same smooth maximum to about 1e-12 in
    # value; 1e-9 allows for the optimisers' stopping criteria.  With
    # G12 = 3e9 the fastest wave runs along e1 (M = C1111); with the stiff
    # shear G12 = 12e9 it runs off the axes, in the 1-2 plane.
    e1, e2 = (1, 2, 0), (0, 0, 1)
    run = material_curves(orthotropic_card(e1, e2, G12=G12), curves())
    Cmat = stiffness_material(**dict(ORTHO, G12=G12))
    C = stiffness_global(Cmat, axes(e1, e2))
    M = max_wave_modulus(C)
    assert logged(run, "maxWaveModulus") == pytest.approx(M, rel=1e-9)
    onAxis = max(Cmat[a, a, a, a] for a in range(3))
    if G12 > 1e10:
        assert M > 1.05*onAxis
    else:
        assert M == pytest.approx(onAxis, rel=1e-12)


# --------------------------------------------------------------------------
# Physical properties: stress-free reference, objectivity

@pytest.mark.parametrize("card", ["isotropic", "orthotropic"])
def test_stress_free_at_Fmolten(material_curves, card):
    # At stretch 1, F = Fmolten exactly, so E_solid = 0 and the stress is
    # exactly zero (no round-off: Fs = I multiplies by ones and zeros)
    Fm = np.array([[1.2, 0.3, 0.0], [0.1, 0.9, 0.0], [0.0, -0.2, 1.05]])
    cardText = (isotropic_card() if card == "isotropic"
                else orthotropic_card((1, 1, 0), (0, 0, 1)))
    # 0.5, 0.75, 1, 1.25, 1.5 are exact in binary
    run = material_curves(cardText, curves(0.5, 1.5, 5, Fmolten=Fm))
    t = run.csv("solidState")
    i = np.flatnonzero(t["stretch"] == 1.0)
    assert len(i) == 1
    for name in ("S11", "sigma11", "S22", "sigma22", "S33", "sigma33"):
        assert t[name][i[0]] == 0.0, name
        # and not zero elsewhere, so the check can fail
        assert np.abs(t[name]).max() > 1e6, name


@pytest.mark.parametrize("card", ["isotropic", "orthotropic"])
def test_objectivity(material_curves, card):
    # sigma(Q F, Fm) and sigma(Q F, Q Fm) against Q sigma(F, Fm) Q^T for
    # three rotations, relative to the largest stress of the table: equal
    # up to round-off of the rotations (a few hundred operations of
    # 1.1e-16): 1e-12.  A law using F instead of F^T F would give errors
    # of order 1.
    Fm = np.array([[1.1, 0.2, 0.0], [0.0, 0.95, 0.1], [0.05, 0.0, 1.0]])
    cardText = (isotropic_card() if card == "isotropic"
                else orthotropic_card((1, 2, 3), (0, 1, 0)))
    run = material_curves(cardText, curves(Fmolten=Fm))
    t = run.csv("solidState")
    assert np.all(np.isfinite(t["objectivityError"]))
    assert t["objectivityError"].max() < 1e-12


# --------------------------------------------------------------------------
# Blend of the solid and molten stresses (Doerr et al., eq. 4)

def test_blend(material_curves):
    run = material_curves(isotropic_card(),
                          curves(extra="X (-0.5 0 0.3 1 1.5);"))
    b = run.csv("solidStateBlend")
    t = run.csv("solidState")
    solid = b["solid"].reshape(-1, 6)
    molten = b["molten"].reshape(-1, 6)
    blend = b["blend"].reshape(-1, 6)
    X = b["X"].reshape(-1, 6)[:, 0]
    np.testing.assert_array_equal(X, [-0.5, 0, 0.3, 1, 1.5])

    # the solid stress is the Cauchy stress at the largest stretch along
    # x (sigma11 of the last row) and the default molten stress
    assert solid[0, 0] == pytest.approx(t["sigma11"][-1], rel=1e-14)
    np.testing.assert_array_equal(
        molten[0], [-1e6, 2e5, 0, -1e6, 0, -1e6])

    # X sigma_solid + (1 - X) sigma_molten with X clipped to [0, 1];
    # one multiply-add per component: 1e-14 relative
    for k, x in enumerate(X):
        xc = min(max(x, 0), 1)
        ref = xc*solid[k] + (1 - xc)*molten[k]
        assert_close(blend[k], ref, np.abs(solid).max(), rel=1e-14)
    np.testing.assert_array_equal(blend[1], molten[1])   # X = 0
    np.testing.assert_array_equal(blend[3], solid[3])    # X = 1


# --------------------------------------------------------------------------
# none

def test_none_gives_zero(material_curves):
    run = material_curves("solidState { model none; }\n", curves())
    assert "Selecting solidState model none" in run.log
    t = run.csv("solidState")
    for name in ("S11", "sigma11", "S22", "sigma22", "S33", "sigma33",
                 "objectivityError"):
        assert np.all(t[name] == 0), name
    assert logged(run, "maxWaveModulus") == 0
    b = run.csv("solidStateBlend")
    # blend = (1 - X) sigma_molten with X clipped
    Xc = np.clip(b["X"], 0, 1)
    np.testing.assert_allclose(b["blend"], (1 - Xc)*b["molten"],
                               rtol=0, atol=1e-9)


# --------------------------------------------------------------------------
# Bad cards

def test_bad_both_forms(material_curves):
    card = orthotropic_card().replace("E1 ", "E 3e9; E1 ", 1)
    run = material_curves(card, expect_fail=True)
    assert_fatal_io(run, "E1")
    assert "not both" in run.log


def test_bad_neither_form(material_curves):
    run = material_curves(isotropic_card(coeffs="G 1e9;"), expect_fail=True)
    assert_fatal_io(run, "E1")
    assert "found neither" in run.log


def test_bad_negative_E(material_curves):
    run = material_curves(isotropic_card(coeffs="E -3e9; nu 0.3;"),
                          expect_fail=True)
    assert_fatal_io(run, "Entry 'E'")


@pytest.mark.parametrize("nu", [0.5, 0.6, -1])
def test_bad_nu_isotropic(material_curves, nu):
    run = material_curves(isotropic_card(coeffs="E 3e9; nu %g;" % nu),
                          expect_fail=True)
    assert_fatal_io(run, "Entry 'nu'")


def test_bad_missing_nu(material_curves):
    run = material_curves(isotropic_card(coeffs="E 3e9;"), expect_fail=True)
    assert_fatal_io(run, "nu")
    assert "not found" in run.log


def test_bad_missing_orthotropic_entry(material_curves):
    card = orthotropic_card().replace("G23 1200000000;", "")
    run = material_curves(card, expect_fail=True)
    assert_fatal_io(run, "G23")


@pytest.mark.parametrize("overrides", [
    dict(nu12=2.0),                         # 1 - nu12^2 E2/E1 < 0
    dict(E2=20e9, E3=20e9, nu12=0.6, nu13=0.6, nu23=0.6),  # minor 2 > 0,
                                                           # det < 0
])
def test_bad_not_positive_definite(material_curves, overrides):
    # check the numpy verdict first, so the card really is indefinite
    values = dict(ORTHO, **overrides)
    compliance = np.array([
        [1/values["E1"], -values["nu12"]/values["E1"],
         -values["nu13"]/values["E1"]],
        [-values["nu12"]/values["E1"], 1/values["E2"],
         -values["nu23"]/values["E2"]],
        [-values["nu13"]/values["E1"], -values["nu23"]/values["E2"],
         1/values["E3"]]])
    assert np.linalg.eigvalsh(compliance).min() < 0
    run = material_curves(orthotropic_card(**overrides), expect_fail=True)
    assert_fatal_io(run, "nu12")
    assert "positive definite" in run.log


def test_bad_parallel_axes(material_curves):
    run = material_curves(orthotropic_card((1, 1, 0), (2, 2, 0)),
                          expect_fail=True)
    assert_fatal_io(run, "Entry 'e2'")


def test_bad_unknown_model(material_curves):
    run = material_curves("solidState { model StVenantKirchof; }\n",
                          expect_fail=True)
    assert_fatal_io(run, "StVenantKirchof")
    assert "Unknown solidState model type" in run.log


def test_bad_curves_range(material_curves):
    run = material_curves(isotropic_card(), curves(1.2, 1.1, 5),
                          expect_fail=True)
    assert_fatal_io(run, "Entry 'stretchMax'", file="materialCurvesDict")
