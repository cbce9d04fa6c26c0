"""Hyperelastic sheet laws (libformFlowHyperelasticity) through
materialCurves.

Incompressible membrane in plane stress, l3 = 1/(l1 l2).  The closed forms
of REFERENCE.md (uniaxial, equibiaxial, planar) are the library's own
principal-stress formulas evaluated for special states, so agreement to
round-off checks the implementation and the CSV plumbing rather than the
theory; the independent routes are the finite-difference derivatives of
the strain energy W (a different formula of the same law) and the balloon
instability derived from the equibiaxial stress.
"""

import re

import numpy as np
import pytest

from conftest import assert_fatal_io

# Same formula evaluated twice (library in C++, here in numpy) with a few
# dozen operations of relative error 1.1e-16, written with 15 digits:
# 1e-10 relative to the largest value of a column leaves a wide margin.
SAME_FORMULA = 1e-10

C10, C01 = 1.2e5, 3.0e4
OGDEN_MU, OGDEN_ALPHA = (6.3e5, 1.2e3, -1.0e4), (1.3, 5.0, -2.0)


def card(model, coeffs):
    return ("hyperelastic\n{\n    model %s;\n    %sCoeffs { %s }\n}\n"
            % (model, model, coeffs))


def neo_card(c10=C10):
    return card("neoHookean", "C10 %.17g;" % c10)


def mr_card(c10=C10, c01=C01):
    return card("MooneyRivlin", "C10 %.17g; C01 %.17g;" % (c10, c01))


def ogden_card(mu=OGDEN_MU, alpha=OGDEN_ALPHA):
    return card("Ogden", "mu (%s); alpha (%s);"
                % (" ".join("%.17g" % m for m in mu),
                   " ".join("%.17g" % a for a in alpha)))


def curves(stretchMax=5, points=81, extra=""):
    return ("hyperelastic { stretchMax %.17g; points %d; %s }\n"
            % (stretchMax, points, extra))


# Closed forms (REFERENCE.md, "Hyperelastic stresses")

def mr_closed(l, c10, c01):
    return dict(
        uniaxial=2*(l**2 - 1/l)*(c10 + c01/l),
        equibiaxial=2*(l**2 - l**-4)*(c10 + c01*l**2),
        planar=2*(l**2 - l**-2)*(c10 + c01))


def ogden_closed(l, mu, alpha):
    out = dict(uniaxial=0*l, equibiaxial=0*l, planar=0*l)
    for m, a in zip(mu, alpha):
        out["uniaxial"] = out["uniaxial"] + m*(l**a - l**(-a/2))
        out["equibiaxial"] = out["equibiaxial"] + m*(l**a - l**(-2*a))
        out["planar"] = out["planar"] + m*(l**a - l**-a)
    return out


def mr_principal(l1, l2, c10, c01):
    """sigma_i = 2 (l_i^2 - l3^2)(C10 + C01 l_j^2)"""
    l3s = 1/(l1*l2)**2
    return (2*(l1**2 - l3s)*(c10 + c01*l2**2),
            2*(l2**2 - l3s)*(c10 + c01*l1**2))


def ogden_principal(l1, l2, mu, alpha):
    l3 = 1/(l1*l2)
    s1 = sum(m*(l1**a - l3**a) for m, a in zip(mu, alpha))
    s2 = sum(m*(l2**a - l3**a) for m, a in zip(mu, alpha))
    return s1, s2


def mr_tangent(l1, l2, c10, c01):
    """max_i d sigma_i/d ln l_i, analytic"""
    a, b = l1**2, l2**2
    c = 1/(a*b)
    return np.maximum(4*(a + c)*(c10 + c01*b), 4*(b + c)*(c10 + c01*a))


def ogden_tangent(l1, l2, mu, alpha):
    l3 = 1/(l1*l2)
    t1 = sum(m*a*(l1**a + l3**a) for m, a in zip(mu, alpha))
    t2 = sum(m*a*(l2**a + l3**a) for m, a in zip(mu, alpha))
    return np.maximum(t1, t2)


def logged(run, key):
    match = re.findall(r"^\s*%s\s+(\S+) Pa" % key, run.log, re.M)
    assert match, run.log[-3000:]
    return float(match[-1])


def assert_columns(table, ref, rel=SAME_FORMULA):
    for name, values in ref.items():
        scale = np.abs(values).max()
        assert scale > 0
        np.testing.assert_allclose(table[name], values, rtol=0,
                                   atol=rel*scale, err_msg=name)


LAWS = {
    "neoHookean": (neo_card(), lambda l: mr_closed(l, C10, 0),
                   2*C10),
    "MooneyRivlin": (mr_card(), lambda l: mr_closed(l, C10, C01),
                     2*(C10 + C01)),
    "Ogden": (ogden_card(), lambda l: ogden_closed(l, OGDEN_MU, OGDEN_ALPHA),
              0.5*sum(m*a for m, a in zip(OGDEN_MU, OGDEN_ALPHA))),
}


# --------------------------------------------------------------------------
# Closed forms

@pytest.mark.parametrize("law", sorted(LAWS))
def test_closed_forms(material_curves, law):
    cardText, closed, mu0 = LAWS[law]
    run = material_curves(cardText)           # the defaults: 1 .. 5, 81
    assert "Selecting hyperelastic model %s" % law in run.log
    t = run.csv("hyperelastic")
    l = t["stretch"]
    np.testing.assert_allclose(l, np.linspace(1, 5, 81), rtol=0, atol=1e-14)
    assert_columns(t, closed(l))
    # shear modulus (log, 15 digits) and the membrane's P-wave modulus at
    # rest, 4 mu0 (tangent by central difference: error ~1e-10 (1+alpha^2))
    assert logged(run, "shearModulus") == pytest.approx(mu0, rel=1e-13)
    assert logged(run, "tangentModulus at rest") == pytest.approx(
        4*mu0, rel=1e-8)


@pytest.mark.parametrize("law", sorted(LAWS))
def test_equibiaxial_from_strain_energy(material_curves, law):
    # Independent route: W_eq(l) = W(l, l), and by symmetry
    # dW_eq/dl = 2 dW/dl1 = 2 sigma/l, so sigma = (l/2) dW_eq/dl.
    # Central differences on the uniform grid h = 1e-3: truncation
    # h^2/6 W'''/W' ~ 1e-7 relative (alpha up to 5), round-off
    # 1e-15 W/h ~ 1e-12: tolerance 1e-5 of the largest stress.
    cardText = LAWS[law][0]
    run = material_curves(cardText, curves(3, 2001))
    t = run.csv("hyperelastic")
    l, W = t["stretch"], t["W_equibiaxial"]
    h = l[1] - l[0]
    dW = (W[2:] - W[:-2])/(2*h)
    sigma = 0.5*l[1:-1]*dW
    scale = np.abs(t["equibiaxial"]).max()
    np.testing.assert_allclose(sigma, t["equibiaxial"][1:-1], rtol=0,
                               atol=1e-5*scale)
    assert W[0] == 0 and np.all(W[1:] > 0)


def test_pamform_ogden_is_mooney_rivlin(material_curves):
    # PAM-FORM's two-term Ogden: alpha = (2 -2), mu = (2 C10, -2 C01)
    # gives W = C10 (I1 - 3) + C01 (I2 - 3): same stresses, energies and
    # moduli up to round-off (pow(l, 2) against l*l): 1e-12 relative; the
    # tangent is a central difference of step 1e-5, which amplifies the
    # round-off by 1/h: 1e-9 for that column
    states = "states ((1.5 1.2) (2 0.8) (1.3 1.3) (3 0.5));"
    mr = material_curves(mr_card(), curves(extra=states), name="mr")
    og = material_curves(ogden_card((2*C10, -2*C01), (2, -2)),
                         curves(extra=states), name="ogden")
    assert "Selecting hyperelastic model MooneyRivlin" in mr.log
    assert "Selecting hyperelastic model Ogden" in og.log
    for table in ("hyperelastic", "hyperelasticStates"):
        a, b = mr.csv(table), og.csv(table)
        for name in a:
            scale = np.abs(a[name]).max()
            rel = 1e-9 if name == "tangentModulus" else 1e-12
            np.testing.assert_allclose(b[name], a[name], rtol=0,
                                       atol=rel*max(scale, 1e-300),
                                       err_msg=table + ":" + name)
    assert logged(og, "shearModulus") == pytest.approx(
        logged(mr, "shearModulus"), rel=1e-14)


def test_neo_hookean_balloon_instability(material_curves):
    # Thin spherical balloon: P R/(2 h) = sigma_eq with R = l R0 and
    # h = h0/l^2, so P R0/h0 = 2 sigma_eq/l^3.  For the neo-Hookean law
    # this is 4 C10 (1/l - 1/l^7), whose maximum is at l = 7^(1/6).
    # Parabola through the discrete maximum on h = 1e-4: vertex error
    # ~ h^2 ~ 1e-8 (a cubic term shifts it by O(h^2)): tolerance 1e-6.
    run = material_curves(neo_card(), curves(1.6, 6001))
    t = run.csv("hyperelastic")
    l = t["stretch"]
    P = 2*t["equibiaxial"]/l**3
    np.testing.assert_allclose(P, 4*C10*(1/l - l**-7), rtol=0,
                               atol=SAME_FORMULA*P.max())
    i = int(np.argmax(P))
    assert 0 < i < len(l) - 1
    c = np.polyfit(l[i-1:i+2] - l[i], P[i-1:i+2], 2)
    lMax = l[i] - c[1]/(2*c[0])
    assert lMax == pytest.approx(7**(1/6), abs=1e-6)
    assert P.max() == pytest.approx(4*C10*(7**(-1/6) - 7**(-7/6)), rel=1e-7)


def test_mooney_rivlin_balloon_pressure(material_curves):
    # REFERENCE.md: P R0/h0 = 4 (1/l - 1/l^7)(C10 + C01 l^2), against
    # 2 sigma_eq/l^3 from the library's equibiaxial stress
    run = material_curves(mr_card())
    t = run.csv("hyperelastic")
    l = t["stretch"]
    P = 2*t["equibiaxial"]/l**3
    ref = 4*(1/l - l**-7)*(C10 + C01*l**2)
    np.testing.assert_allclose(P, ref, rtol=0, atol=SAME_FORMULA*ref.max())


# --------------------------------------------------------------------------
# General biaxial states: secondPK, principalCauchy, W, tangentModulus

PRINCIPAL = {
    "neoHookean": (lambda l1, l2: mr_principal(l1, l2, C10, 0),
                   lambda l1, l2: mr_tangent(l1, l2, C10, 0)),
    "MooneyRivlin": (lambda l1, l2: mr_principal(l1, l2, C10, C01),
                     lambda l1, l2: mr_tangent(l1, l2, C10, C01)),
    "Ogden": (lambda l1, l2: ogden_principal(l1, l2, OGDEN_MU, OGDEN_ALPHA),
              lambda l1, l2: ogden_tangent(l1, l2, OGDEN_MU, OGDEN_ALPHA)),
}


@pytest.mark.parametrize("law", sorted(LAWS))
def test_second_pk_in_rotated_axes(material_curves, law):
    # C = R diag(l1^2, l2^2) R^T for several angles, including equal
    # stretches (1.3 1.3) and (1 1).  Reference: numpy's eigh of C gives
    # the principal stretches (checked against the table) and the stress
    # S = R diag(sigma1/l1^2, sigma2/l2^2) R^T is built with the angle of
    # the row (not with the library's eigenvectors).  Round-off of the
    # 2x2 eigen-decomposition ~1e-15 relative; near equal stretches the
    # axes are ill-defined but S1 ~ S2, so S stays accurate: 1e-10.
    run = material_curves(LAWS[law][0])        # default states and angles
    assert "Selecting hyperelastic model %s" % law in run.log
    t = run.csv("hyperelasticStates")
    assert len(t["l1"]) == 6*5
    principal, tangent = PRINCIPAL[law]
    scale = max(np.abs(t[k]).max() for k in ("Sxx", "Sxy", "Syy"))

    for row in range(len(t["l1"])):
        l1, l2, th = t["l1"][row], t["l2"][row], t["angle"][row]
        C = np.array([[t["Cxx"][row], t["Cxy"][row]],
                      [t["Cxy"][row], t["Cyy"][row]]])
        np.testing.assert_allclose(np.sqrt(np.linalg.eigvalsh(C)),
                                   sorted((l1, l2)), rtol=1e-12)

        s1, s2 = principal(l1, l2)
        assert t["sigma1"][row] == pytest.approx(s1, rel=1e-12, abs=1e-9)
        assert t["sigma2"][row] == pytest.approx(s2, rel=1e-12, abs=1e-9)

        R = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        S = R @ np.diag([s1/l1**2, s2/l2**2]) @ R.T
        got = np.array([[t["Sxx"][row], t["Sxy"][row]],
                        [t["Sxy"][row], t["Syy"][row]]])
        np.testing.assert_allclose(got, S, rtol=0,
                                   atol=SAME_FORMULA*scale,
                                   err_msg="row %d" % row)

        # tangent by central difference in the library, analytic here:
        # error (alpha h)^2/6 with h = 1e-5 and alpha <= 5: 1e-8 relative
        assert t["tangentModulus"][row] == pytest.approx(
            tangent(l1, l2), rel=1e-8)

    # objectivity in the plane: the same state at every angle gives the
    # same invariants of S (trace, determinant) to round-off
    for state in set(zip(t["l1"], t["l2"])):
        rows = (t["l1"] == state[0]) & (t["l2"] == state[1])
        trS = t["Sxx"][rows] + t["Syy"][rows]
        detS = t["Sxx"][rows]*t["Syy"][rows] - t["Sxy"][rows]**2
        np.testing.assert_allclose(trS, trS[0], rtol=0,
                                   atol=SAME_FORMULA*scale)
        np.testing.assert_allclose(detS, detS[0], rtol=0,
                                   atol=SAME_FORMULA*scale**2)


@pytest.mark.parametrize("law", sorted(LAWS))
def test_principal_cauchy_from_strain_energy(material_curves, law):
    # Independent route for general biaxial states: with the reduced
    # energy W(l1, l2) (l3 = 1/(l1 l2) eliminated) sigma_i = l_i dW/dl_i.
    # Central differences with relative step d = 1e-5: truncation
    # d^2/6 alpha^2 ~ 1e-10, round-off 1e-15 W/(d sigma) ~ 1e-10:
    # tolerance 1e-7 of the largest stress.
    d = 1e-5
    base = [(1.5, 1.2), (2.0, 0.8), (0.8, 0.9), (3.0, 1.7)]
    states = []
    for l1, l2 in base:
        states += [(l1, l2), (l1*(1 + d), l2), (l1*(1 - d), l2),
                   (l1, l2*(1 + d)), (l1, l2*(1 - d))]
    extra = ("states (%s); angles (0);"
             % " ".join("(%.17g %.17g)" % s for s in states))
    run = material_curves(LAWS[law][0], curves(extra=extra))
    t = run.csv("hyperelasticStates")
    W = t["W"].reshape(-1, 5)
    s1 = t["sigma1"].reshape(-1, 5)[:, 0]
    s2 = t["sigma2"].reshape(-1, 5)[:, 0]
    l1 = t["l1"].reshape(-1, 5)
    l2 = t["l2"].reshape(-1, 5)
    fd1 = l1[:, 0]*(W[:, 1] - W[:, 2])/(l1[:, 1] - l1[:, 2])
    fd2 = l2[:, 0]*(W[:, 3] - W[:, 4])/(l2[:, 3] - l2[:, 4])
    scale = max(np.abs(s1).max(), np.abs(s2).max())
    np.testing.assert_allclose(fd1, s1, rtol=0, atol=1e-7*scale)
    np.testing.assert_allclose(fd2, s2, rtol=0, atol=1e-7*scale)


# --------------------------------------------------------------------------
# Bad cards

def test_bad_unknown_model(material_curves):
    run = material_curves(card("MooneyRivlon", "C10 1;"), expect_fail=True)
    assert_fatal_io(run, "MooneyRivlon")
    assert "Unknown hyperelastic model type" in run.log


def test_bad_neo_hookean_negative(material_curves):
    run = material_curves(neo_card(-1e5), expect_fail=True)
    assert_fatal_io(run, "Entry 'C10'")


def test_bad_mooney_rivlin_negative_shear_modulus(material_curves):
    run = material_curves(mr_card(1e5, -2e5), expect_fail=True)
    assert_fatal_io(run, "C01")
    assert "initial shear modulus" in run.log


def test_mooney_rivlin_negative_c01_allowed(material_curves):
    # only mu0 = 2 (C10 + C01) > 0 is required
    run = material_curves(mr_card(1e5, -2e4))
    assert logged(run, "shearModulus") == pytest.approx(1.6e5, rel=1e-14)


def test_bad_mooney_rivlin_missing(material_curves):
    run = material_curves(card("MooneyRivlin", "C10 1e5;"), expect_fail=True)
    assert_fatal_io(run, "C01")
    assert "not found" in run.log


def test_bad_ogden_negative_shear_modulus(material_curves):
    run = material_curves(ogden_card((1e5, 2e5), (2, -2)), expect_fail=True)
    assert_fatal_io(run, "Entry 'mu'")
    assert "initial shear modulus" in run.log


def test_bad_ogden_unequal_lengths(material_curves):
    run = material_curves(ogden_card((1e5, 2e5), (2,)), expect_fail=True)
    assert_fatal_io(run, "Entry 'alpha'")
    assert "as many terms as mu" in run.log


def test_bad_ogden_zero_alpha(material_curves):
    run = material_curves(ogden_card((1e5, 2e5), (2, 0)), expect_fail=True)
    assert_fatal_io(run, "Entry 'alpha'")
    assert "non-zero" in run.log


def test_bad_ogden_empty(material_curves):
    run = material_curves(card("Ogden", "mu (); alpha ();"),
                          expect_fail=True)
    assert_fatal_io(run, "Entry 'mu'")


def test_bad_curves_points(material_curves):
    run = material_curves(neo_card(), curves(points=1), expect_fail=True)
    assert_fatal_io(run, "Entry 'points'", file="materialCurvesDict")
