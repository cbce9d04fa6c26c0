"""Fibre orientation library (src/fibreOrientation): closures and Jeffery.

Runs materialCurves on small cards and checks its fibreShear.csv and
closureStates.csv against closed forms (REFERENCE.md, "Fibre orientation")
and against an independent numpy evaluation of the full fourth-order
closures (all 24 index permutations, no contraction shortcuts).
"""

import itertools

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import scipy.optimize

from conftest import assert_fatal_io

CLOSURES = ["linear", "quadratic", "hybrid", "IBOF"]

COMPONENTS = ["Axx", "Axy", "Axz", "Ayy", "Ayz", "Azz"]

# The states of closureStates.csv (see src/fibreOrientation/README.md)
STATES = [
    np.eye(3)/3,
    np.diag([0.5, 0.5, 0.0]),
    np.diag([1.0, 0.0, 0.0]),
    np.array([[0.5, 0.15, 0.05], [0.15, 0.3, -0.04], [0.05, -0.04, 0.2]]),
]

# Columns of closureStates.csv and their index quadruples (0-based)
A4_COLUMNS = {
    "A1111": (0, 0, 0, 0), "A1122": (0, 0, 1, 1), "A1133": (0, 0, 2, 2),
    "A2222": (1, 1, 1, 1), "A2233": (1, 1, 2, 2), "A3333": (2, 2, 2, 2),
    "A1212": (0, 1, 0, 1), "A1112": (0, 0, 0, 1),
}


def jeffery_card(closure="IBOF", CI=0.0, shape="lambda 1;"):
    return """fibreOrientation
{
    model       Jeffery;
    JefferyCoeffs
    {
        %s
        CI          %r;
        closure     %s;
    }
}
""" % (shape, CI, closure)


def foam_list(values):
    """An OpenFOAM vector-space value, e.g. a tensor: (a b c ...)."""
    return "(%s)" % " ".join("%.17g" % v for v in np.ravel(values))


def symm_components(A):
    """The six components xx xy xz yy yz zz of a symmetric 3x3 array."""
    return [A[0, 0], A[0, 1], A[0, 2], A[1, 1], A[1, 2], A[2, 2]]


def curves(**entries):
    body = "".join("    %s %s;\n" % item for item in entries.items())
    return "fibreOrientation\n{\n%s}\n" % body


def tensor_of(csv, i=None):
    """The symmetric 3x3 A of the rows of fibreShear.csv (or row i)."""
    xx, xy, xz, yy, yz, zz = (csv[c] for c in COMPONENTS)
    A = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    A = np.moveaxis(A, -1, 0)
    return A if i is None else A[i]


# ------------------------------------------------------- Reference closures

# Chung and Kwon (2002) IBOF coefficients, as in REFERENCE.md (b4 II term
# 0.234980797511405E+02), terms 1 II II^2 III III^2 II.III II^2.III
# II.III^2 II^3 III^3 II^3.III II^2.III^2 II.III^3 II^4 III^4 II^4.III
# II^3.III^2 II^2.III^3 II.III^4 II^5 III^5
BETA3 = [
    0.24940908165786E+02, -0.435101153160329E+03, 0.372389335663877E+04,
    0.703443657916476E+04, 0.823995187366106E+06, -0.133931929894245E+06,
    0.880683515327916E+06, -0.991630690741981E+07, -0.159392396237307E+05,
    0.800970026849796E+07, -0.237010458689252E+07, 0.379010599355267E+08,
    -0.337010820273821E+08, 0.322219416256417E+05, -0.257258805870567E+09,
    0.214419090344474E+07, -0.449275591851490E+08, -0.213133920223355E+08,
    0.157076702372204E+10, -0.232153488525298E+05, -0.395769398304473E+10]
BETA4 = [
    -0.497217790110754E+00, 0.234980797511405E+02, -0.391044251397838E+03,
    0.153965820593506E+03, 0.152772950743819E+06, -0.213755248785646E+04,
    -0.400138947092812E+04, -0.185949305922308E+07, 0.296004865275814E+04,
    0.247717810054366E+07, 0.101013983339062E+06, 0.732341494213578E+07,
    -0.147919027644202E+08, -0.104092072189767E+05, -0.635149929624336E+08,
    -0.247435106210237E+06, -0.902980378929272E+07, 0.724969796807399E+07,
    0.487093452892595E+09, 0.138088690964946E+05, -0.160162178614234E+10]
BETA6 = [
    0.234146291570999E+02, -0.412048043372534E+03, 0.319553200392089E+04,
    0.573259594331015E+04, -0.485212803064813E+05, -0.605006113515592E+05,
    -0.477173740017567E+05, 0.599066486689836E+07, -0.110656935176569E+05,
    -0.460543580680696E+08, 0.203042960322874E+07, -0.556606156734835E+08,
    0.567424911007837E+09, 0.128967058686204E+05, -0.152752854956514E+10,
    -0.499321746092534E+07, 0.132124828143333E+09, -0.162359994620983E+10,
    0.792526849882218E+10, 0.466767581292985E+04, -0.128050778279459E+11]


def full_symmetrisation(T):
    return sum(np.transpose(T, p)
               for p in itertools.permutations(range(4)))/24


def dyad(X, Y):
    return np.einsum("ij,kl->ijkl", X, Y)


def reference_A4(closure, A):
    """The fourth-order tensor of a closure, built index by index."""
    d = np.eye(3)
    if closure == "quadratic":
        return dyad(A, A)
    linear = (-3/35*full_symmetrisation(dyad(d, d))
              + 6/7*full_symmetrisation(dyad(d, A)))
    if closure == "linear":
        return linear
    if closure == "hybrid":
        f = 1 - 27*np.linalg.det(A)
        return (1 - f)*linear + f*dyad(A, A)
    A2 = A @ A
    II = 0.5*(np.trace(A)**2 - np.trace(A2))
    III = np.linalg.det(A)
    terms = [1, II, II**2, III, III**2, II*III, II**2*III, II*III**2, II**3,
             III**3, II**3*III, II**2*III**2, II*III**3, II**4, III**4,
             II**4*III, II**3*III**2, II**2*III**3, II*III**4, II**5, III**5]
    b3, b4, b6 = (np.dot(beta, terms) for beta in (BETA3, BETA4, BETA6))
    b1 = 3/5*(-1/7 + 1/5*b3*(1/7 + 4/7*II + 8/3*III)
              - b4*(1/5 - 8/15*II - 14/15*III)
              - b6*(1/35 - 24/105*III - 4/35*II + 16/15*II*III
                    + 8/35*II**2))
    b2 = 6/7*(1 - 1/5*b3*(1 + 4*II) + 7/5*b4*(1/6 - II)
              - b6*(-1/5 + 2/3*III + 4/5*II - 8/5*II**2))
    b5 = -4/5*b3 - 7/5*b4 - 6/5*b6*(1 - 4/3*II)
    return full_symmetrisation(
        b1*dyad(d, d) + b2*dyad(d, A) + b3*dyad(A, A) + b4*dyad(d, A2)
        + b5*dyad(A, A2) + b6*dyad(A2, A2))


def reference_DADt(A, L, lam, CI, closure):
    """Advani-Tucker DA/Dt with L_ij = du_i/dx_j, gammaDot = sqrt(2 D:D)."""
    D = 0.5*(L + L.T)
    W = 0.5*(L - L.T)
    A4D = np.einsum("ijkl,kl->ij", reference_A4(closure, A), D)
    gammaDot = np.sqrt(2*np.sum(D*D))
    return (W @ A - A @ W + lam*(D @ A + A @ D - 2*A4D)
            + 2*CI*gammaDot*(np.eye(3) - 3*A))


# ------------------------------------------------------ Jeffery, one fibre

@pytest.mark.parametrize("closure", ["IBOF", "quadratic"])
def test_single_fibre_simple_shear(material_curves, closure):
    """lambda = 1: A11 = cos^2(phi), cot(phi) = cot(phi0) + gammaDot t."""
    shearRate = 2.0
    run = material_curves(
        jeffery_card(closure),
        curves(shearRate=shearRate, duration=10.0, steps=2000))
    assert "Selecting fibreOrientation model Jeffery" in run.log
    assert "Selecting orientation closure %s" % closure in run.log

    c = run.csv("fibreShear")
    t = c["t"]
    assert t[-1] == pytest.approx(10.0, rel=1e-12)
    cotPhi = 1.0 + shearRate*t          # phi0 = 45 deg
    cos2 = cotPhi**2/(1 + cotPhi**2)
    sincos = cotPhi/(1 + cotPhi**2)

    errXX = np.max(np.abs(c["Axx"] - cos2))
    errXY = np.max(np.abs(c["Axy"] - sincos))
    print("%s: max |Axx - cos^2 phi| = %.3g, max |Axy - sc| = %.3g"
          % (closure, errXX, errXY))
    # 1e-3: the brief's bound; IBOF's own fit error near alignment (it
    # gives A1111 = 1.0003 for e1e1, REFERENCE.md "Checks") leaks
    # orientation out of the shear plane (Azz ~ 4e-4 here).  Axy is not
    # bounded for IBOF: its closure error is about 2e-3 at t = 10 (the
    # integration itself is checked in test_integration_matches_reference).
    assert errXX < 1e-3
    if closure == "quadratic":
        # The quadratic closure is exact for one fibre: only the RK4
        # truncation error remains, O((gammaDot dt)^4) = 1.6e-7 per unit
        # strain with gammaDot dt = 0.01, far below 1e-6.
        assert errXX < 1e-6
        assert errXY < 1e-6
        assert np.max(np.abs(c["Azz"])) < 1e-12


def test_single_fibre_general_flow(material_curves):
    """lambda = 1, any homogeneous flow: p = F p0/|F p0|, F = exp(L t).

    A non-symmetric L checks the convention L_ij = du_i/dx_j (its
    transpose gives a different orbit).
    """
    L = np.array([[0.2, 0.7, -0.3], [0.1, -0.5, 0.4], [0.25, -0.2, 0.3]])
    p0 = np.array([1.0, 2.0, 2.0])/3
    A0 = np.outer(p0, p0)
    run = material_curves(
        jeffery_card("quadratic"),
        curves(velocityGradient=foam_list(L),
               A0=foam_list(symm_components(A0)),
               duration=4.0, steps=4000))
    c = run.csv("fibreShear")
    A = tensor_of(c)
    err = 0.0
    errTransposed = 0.0
    for i in range(0, len(c["t"]), 100):
        p = scipy.linalg.expm(L*c["t"][i]) @ p0
        p /= np.linalg.norm(p)
        err = max(err, np.max(np.abs(A[i] - np.outer(p, p))))
        q = scipy.linalg.expm(L.T*c["t"][i]) @ p0
        q /= np.linalg.norm(q)
        errTransposed = max(errTransposed,
                            np.max(np.abs(A[i] - np.outer(q, q))))
    print("general flow: max |A - pp| = %.3g (transposed L: %.3g)"
          % (err, errTransposed))
    # Quadratic closure exact for one fibre; RK4 with |L| dt ~ 1e-3 leaves
    # ~1e-12 per step; 1e-8 allows for the growth over 4 time units.
    assert err < 1e-8
    # ... and the transposed convention is measurably wrong
    assert errTransposed > 1e-2


@pytest.mark.parametrize("r", [5.0, 10.0])
def test_jeffery_orbit_period(material_curves, r):
    """Aspect ratio r: orbit period 2 pi (r + 1/r)/gammaDot.

    A = p p does not change under p -> -p, so Axx repeats every half
    orbit: successive maxima of Axx (fibre along the flow) are T/2 apart.
    """
    shearRate = 1.5
    T = 2*np.pi*(r + 1/r)/shearRate
    run = material_curves(
        jeffery_card("quadratic", shape="aspectRatio %r;" % r),
        curves(shearRate=shearRate, duration=2.2*T, steps=20000))
    lam = (r**2 - 1)/(r**2 + 1)
    assert "lambda         %.6g (from aspectRatio)" % lam in run.log

    c = run.csv("fibreShear")
    t, a = c["t"], c["Axx"]
    dt = t[1] - t[0]
    peaks = [i for i in range(1, len(a) - 1)
             if a[i] >= a[i - 1] and a[i] > a[i + 1]]
    assert len(peaks) >= 3, peaks
    # Parabolic interpolation of each discrete maximum
    tPeak = []
    for i in peaks:
        denom = a[i - 1] - 2*a[i] + a[i + 1]
        tPeak.append(t[i] + 0.5*dt*(a[i - 1] - a[i + 1])/denom)
    period = 2*np.mean(np.diff(tPeak))
    relErr = abs(period/T - 1)
    print("r = %g: period %.6g, closed form %.6g, rel. error %.3g"
          % (r, period, T, relErr))
    # 0.5 %: the brief's bound (peak interpolation on dt = T/9000)
    assert relErr < 5e-3
    # Axx reaches 1 at each maximum (fibre along the flow)
    assert np.max(a) == pytest.approx(1.0, abs=1e-4)


def reference_integration(L, A0, t, lam, CI, closure):
    """A(t) of the reference DA/Dt, integrated with scipy's DOP853."""
    def f(_, y):
        A = y.reshape(3, 3)
        return reference_DADt(0.5*(A + A.T), L, lam, CI, closure).ravel()

    sol = scipy.integrate.solve_ivp(
        f, [0, t[-1]], A0.ravel(), method="DOP853", rtol=1e-11,
        atol=1e-13, t_eval=t)
    assert sol.success
    return sol.y.T.reshape(-1, 3, 3)


@pytest.mark.parametrize("closure", CLOSURES)
def test_integration_matches_reference(material_curves, closure):
    """advance() (RK4 + realise) against an independent integration.

    General flow, lambda = 0.8, CI = 0.01, from a general state: checks
    DADt, the closure contraction and the time integration together.
    """
    L = np.array([[0.3, 1.0, 0.2], [-0.1, -0.5, 0.4], [0.3, 0.0, 0.2]])
    A0 = STATES[3]
    # The linear closure leaves the realisable set after about one time
    # unit in this flow (then realise() clips, by design): stop before
    duration = 0.8 if closure == "linear" else 3.0
    run = material_curves(
        jeffery_card(closure, CI=0.01, shape="lambda 0.8;"),
        curves(velocityGradient=foam_list(L),
               A0="(0.5 0.15 0.05 0.3 -0.04 0.2)", duration=duration,
               steps=int(1000*duration)))
    c = run.csv("fibreShear")
    A = tensor_of(c)
    ref = reference_integration(L, A0, c["t"], 0.8, 0.01, closure)
    err = np.max(np.abs(A - ref))
    print("%s: max |A - A_ref| = %.3g, min eigenvalue %.3g"
          % (closure, err, np.min(c["minEigen"])))
    # The state stays well inside the realisable set (no clipping), so
    # only the RK4 truncation, O((|L| dt)^4) ~ 1e-12 per unit time, and
    # the reference's rtol 1e-11 remain: 1e-8 is a wide margin.
    assert np.min(c["minEigen"]) > 1e-3
    assert err < 1e-8


# ------------------------------------------------------------- Closures

@pytest.mark.parametrize("closure", CLOSURES)
def test_closure_states(material_curves, closure):
    """Each closure on the four states of closureStates.csv."""
    run = material_curves(jeffery_card(closure))
    assert "Selecting orientation closure %s" % closure in run.log
    c = run.csv("closureStates")
    assert list(c["state"]) == [0, 1, 2, 3]

    def comp(state, name):
        return c[name][state]

    # Exact states, to round-off (1e-12: the closures are a few dozen
    # floating-point operations on numbers of order 1, except IBOF)
    iso = {"A1111": 1/5, "A1122": 1/15, "A1212": 1/15, "A1112": 0.0}
    uni = {"A1111": 1.0, "A1122": 0.0, "A2222": 0.0, "A1212": 0.0}
    if closure in ("linear", "hybrid"):
        for k, v in iso.items():
            assert comp(0, k) == pytest.approx(v, abs=1e-12), k
    if closure in ("quadratic", "hybrid"):
        for k, v in uni.items():
            assert comp(2, k) == pytest.approx(v, abs=1e-12), k
    if closure == "IBOF":
        # 1e-3: IBOF is a fit (A1111 = 1.0003 for e1e1, REFERENCE.md);
        # isotropic and planar isotropic are reproduced much closer
        for k, v in iso.items():
            assert comp(0, k) == pytest.approx(v, abs=1e-3), k
        for k, v in uni.items():
            assert comp(2, k) == pytest.approx(v, abs=1e-3), k
        assert comp(1, "A1111") == pytest.approx(3/8, abs=1e-3)
        assert comp(1, "A1122") == pytest.approx(1/8, abs=1e-3)
        print("IBOF: iso %.3g %.3g, planar %.3g %.3g, uni %.6g"
              % (comp(0, "A1111") - 1/5, comp(0, "A1122") - 1/15,
                 comp(1, "A1111") - 3/8, comp(1, "A1122") - 1/8,
                 comp(2, "A1111")))

    # Every state against the independent full fourth-order evaluation.
    # 1e-9: IBOF's polynomial has coefficients up to 1.3e10 and cancels to
    # O(1) values, so round-off reaches ~1e-12; CSV has 15 digits.
    worst = 0.0
    for s, A in enumerate(STATES):
        A4 = reference_A4(closure, A)
        for name, idx in A4_COLUMNS.items():
            worst = max(worst, abs(comp(s, name) - A4[idx]))
    print("%s: max deviation from reference A4 = %.3g" % (closure, worst))
    assert worst < 1e-9


def test_ibof_normalisation_reference():
    """The reference IBOF itself satisfies A4_ijkk = A_ij and the checks.

    (Guards the test's own transcription of the coefficient table.)
    """
    for A in STATES:
        A4 = reference_A4("IBOF", A)
        assert np.allclose(np.einsum("ijkk->ij", A4), A, atol=1e-12)
    A4 = reference_A4("IBOF", STATES[2])
    assert A4[0, 0, 0, 0] == pytest.approx(1.0003, abs=5e-5)


# --------------------------------------------- Realisability over 1e4 steps

@pytest.mark.parametrize("CI", [0.0, 0.01])
@pytest.mark.parametrize("closure", CLOSURES)
def test_trace_and_realisability(material_curves, closure, CI):
    """tr A = 1 and no negative eigenvalue over 1e4 steps, also with CI.

    A general (non-planar) homogeneous flow from a general state.
    """
    L = "(0.3 1 0.2 -0.1 -0.5 0.4 0.3 0 0.2)"
    run = material_curves(
        jeffery_card(closure, CI=CI),
        curves(velocityGradient=L, A0="(0.5 0.15 0.05 0.3 -0.04 0.2)",
               duration=100.0, steps=10000))
    c = run.csv("fibreShear")
    assert len(c["t"]) == 10001

    # 1e-10: realise() scales the trace to 1 every step; what remains is
    # round-off of the scaling (~1e-16) and of the 15-digit CSV (~1e-15)
    trErr = np.max(np.abs(c["trA"] - 1))
    trCsv = np.max(np.abs(c["Axx"] + c["Ayy"] + c["Azz"] - 1))
    assert trErr < 1e-10
    assert trCsv < 1e-10

    # -1e-12: eigenvalues are clipped at 0; the reconstruction and the
    # 15-digit CSV leave round-off of order 1e-15
    minEig = np.min(c["minEigen"])
    minEigNumpy = np.min(np.linalg.eigvalsh(tensor_of(c)))
    print("%s CI=%g: max |trA-1| %.3g, min eigenvalue %.3g (numpy %.3g)"
          % (closure, CI, trErr, minEig, minEigNumpy))
    assert minEig >= -1e-12
    assert minEigNumpy >= -1e-12


# ----------------------------------------------------------- Folgar-Tucker

@pytest.mark.parametrize("closure", ["hybrid", "IBOF"])
def test_folgar_tucker_steady_state(material_curves, closure):
    """CI > 0 in simple shear: A tends to the steady state DA/Dt = 0."""
    CI = 0.05
    run = material_curves(
        jeffery_card(closure, CI=CI),
        curves(shearRate=1.0, duration=300.0, steps=6000))
    c = run.csv("fibreShear")
    A = tensor_of(c)
    dt = c["t"][1] - c["t"][0]

    # dA/dt -> 0: last step's change over dt
    rate = np.max(np.abs(A[-1] - A[-2]))/dt
    # Independent steady state: root of the reference DA/Dt (numpy
    # closure) in the shear plane, with tr A = 1
    L = np.zeros((3, 3))
    L[0, 1] = 1.0

    def residual(x):
        a11, a12, a22, a33 = x
        S = np.array([[a11, a12, 0], [a12, a22, 0], [0, 0, a33]])
        R = reference_DADt(S, L, 1.0, CI, closure)
        return [R[0, 0], R[0, 1], R[1, 1], np.trace(S) - 1]

    x = scipy.optimize.fsolve(
        residual, [A[-1][0, 0], A[-1][0, 1], A[-1][1, 1], A[-1][2, 2]],
        xtol=1e-14)
    steady = np.array([[x[0], x[1], 0], [x[1], x[2], 0], [0, 0, x[3]]])
    err = np.max(np.abs(A[-1] - steady))
    print("%s CI=%g: |dA/dt| %.3g, |A - A_steady| %.3g, A_steady %s"
          % (closure, CI, rate, err, np.round(x, 6)))
    # 1e-6: the transient decays like exp(-k t) with k ~ 6 CI gammaDot
    # (rotary diffusion); after gammaDot t = 300 it is far below that
    assert rate < 1e-6
    assert err < 1e-6
    # A steady state away from isotropy and from alignment
    assert 0.5 < x[0] < 0.95


# -------------------------------------------------------------- none

def test_none_leaves_A_unchanged(material_curves):
    run = material_curves(
        "fibreOrientation\n{\n    model       none;\n}\n",
        curves(A0="(0.5 0.15 0.05 0.3 -0.04 0.2)", steps=100))
    assert "Selecting fibreOrientation model none" in run.log
    c = run.csv("fibreShear")
    A0 = dict(zip(COMPONENTS, [0.5, 0.15, 0.05, 0.3, -0.04, 0.2]))
    for k, v in A0.items():
        # exactly the input (15-digit CSV of exact decimal inputs)
        assert np.all(c[k] == v), k
    assert not (run.outputDir / "closureStates.csv").exists()


# ---------------------------------------------------------- Bad cards

def test_unknown_model(material_curves):
    run = material_curves(
        "fibreOrientation\n{\n    model       Folgar;\n}\n",
        expect_fail=True)
    assert_fatal_io(run, "Unknown fibreOrientation model type Folgar")
    assert "Jeffery" in run.log and "none" in run.log


def test_missing_model(material_curves):
    run = material_curves(
        "fibreOrientation\n{\n    JefferyCoeffs { lambda 1; }\n}\n",
        expect_fail=True)
    assert_fatal_io(run, "'model'")


def test_unknown_closure(material_curves):
    run = material_curves(jeffery_card("Bingham"), expect_fail=True)
    assert_fatal_io(run, "Unknown orientation closure type Bingham")
    assert "JefferyCoeffs" in run.log


@pytest.mark.parametrize("value", [1.5, -1.01])
def test_lambda_out_of_range(material_curves, value):
    run = material_curves(
        jeffery_card(shape="lambda %r;" % value), expect_fail=True)
    assert_fatal_io(run, "Entry 'lambda'")


def test_negative_aspect_ratio(material_curves):
    run = material_curves(
        jeffery_card(shape="aspectRatio -3;"), expect_fail=True)
    assert_fatal_io(run, "Entry 'aspectRatio'")


def test_negative_CI(material_curves):
    run = material_curves(jeffery_card(CI=-0.01), expect_fail=True)
    assert_fatal_io(run, "Entry 'CI'")


def test_lambda_and_aspect_ratio(material_curves):
    run = material_curves(
        jeffery_card(shape="lambda 0.9; aspectRatio 10;"), expect_fail=True)
    assert_fatal_io(run, "Entry 'aspectRatio'")
    assert "'lambda'" in run.log


def test_bad_curves_entry(material_curves):
    run = material_curves(
        jeffery_card(), curves(shearRate=-1.0), expect_fail=True)
    assert_fatal_io(run, "Entry 'shearRate'", file="materialCurvesDict")
