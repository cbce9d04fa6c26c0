"""Equation of state library libformFlowEquationOfState, via materialCurves.

Every model of the equationOfState selection table (Tait, rhoConst,
perfectGas) is run on a card and compared with closed forms evaluated here in
numpy, independently of the C++ code.  The Tait closed forms are those of
the shared REFERENCE.md (two-domain modified Tait).

Tolerances
- REL_EXACT = 1e-12: the C++ and numpy evaluate the same closed form in
  double precision (a few ulp, ~1e-15, through exp/log1p), and the CSV holds
  15 significant digits (5e-16 relative); 1e-12 leaves a factor of ~1000.
"""

import re

import numpy as np
import pytest

from conftest import assert_fatal_io

REL_EXACT = 1e-12

# Representative PA6-like two-domain Tait card (not a measured data set)
TAIT = dict(
    b1m=9.8e-4, b2m=6.0e-7, b3m=1.5e8, b4m=4.5e-3,
    b1s=9.3e-4, b2s=3.0e-7, b3s=2.5e8, b4s=3.5e-3,
    b5=488.0, b6=1.5e-7, b7=5.0e-5, b8=0.1, b9=2.0e-8,
)
C_TAIT = 0.0894


def tait_card(coeffs=None, extra="", drop=()):
    coeffs = dict(TAIT if coeffs is None else coeffs)
    for key in drop:
        coeffs.pop(key)
    body = "\n".join("        %s %r;" % kv for kv in coeffs.items())
    return (
        "equationOfState\n{\n    model Tait;\n    TaitCoeffs\n    {\n"
        + body + "\n" + extra + "\n    }\n}\n")


# ---------------------------------------------------------------------------
# Closed forms (REFERENCE.md)

def tait_Tt(p, c=TAIT):
    return c["b5"] + c["b6"] * p


def tait_branches(p, T, c=TAIT, C=C_TAIT):
    """(v, dv/dp) of the melt and of the solid branch at (p, T)."""
    dT = T - c["b5"]
    v0m = c["b1m"] + c["b2m"] * dT
    Bm = c["b3m"] * np.exp(-c["b4m"] * dT)
    v0s = c["b1s"] + c["b2s"] * dT
    Bs = c["b3s"] * np.exp(-c["b4s"] * dT)
    vt = c["b7"] * np.exp(c["b8"] * dT - c["b9"] * p)
    vm = v0m * (1 - C * np.log1p(p / Bm))
    dvm = -v0m * C / (Bm + p)
    vs = v0s * (1 - C * np.log1p(p / Bs)) + vt
    dvs = -v0s * C / (Bs + p) - c["b9"] * vt
    return (vm, dvm), (vs, dvs)


def tait_v(p, T, c=TAIT, C=C_TAIT):
    (vm, dvm), (vs, dvs) = tait_branches(p, T, c, C)
    melt = T > tait_Tt(p, c)
    return np.where(melt, vm, vs), np.where(melt, dvm, dvs)


def tait_melt_B(T, c=TAIT):
    return c["b3m"] * np.exp(-c["b4m"] * (T - c["b5"]))


def tait_melt_v0(T, c=TAIT):
    return c["b1m"] + c["b2m"] * (T - c["b5"])


def rel(a, b):
    return np.abs(np.asarray(a) / np.asarray(b) - 1)


# ---------------------------------------------------------------------------
# Tait

def test_tait_density_closed_form(material_curves):
    run = material_curves(tait_card())
    assert "Selecting equationOfState model Tait" in run.log
    # C not in the card: the default is used and echoed
    assert re.search(r"^\s+C\s+0\.0894 \(default\)$", run.log, re.M)

    d = run.csv("density")
    # Defaults of the section: 4 pressures x 121 temperatures, 300..600 K
    assert len(d["p"]) == 4 * 121
    np.testing.assert_array_equal(
        np.unique(d["p"]), [1e5, 50e6, 100e6, 150e6])
    assert d["T"].min() == 300 and d["T"].max() == 600

    v, dvdp = tait_v(d["p"], d["T"])
    assert rel(d["rho"], 1 / v).max() < REL_EXACT
    assert rel(d["psi"], -dvdp / v**2).max() < REL_EXACT
    assert rel(d["bulkModulus"], -v / dvdp).max() < REL_EXACT

    # Melt rows: REFERENCE.md's psi = rho C/((B+p)(1 - C ln(1+p/B))) and
    # K = (J/C)(B + p), J = v/v0(T)
    melt = d["T"] > tait_Tt(d["p"])
    assert melt.sum() > 0 and (~melt).sum() > 0
    p, T, rho = d["p"][melt], d["T"][melt], d["rho"][melt]
    B = tait_melt_B(T)
    psiRef = rho * C_TAIT / ((B + p) * (1 - C_TAIT * np.log1p(p / B)))
    assert rel(d["psi"][melt], psiRef).max() < REL_EXACT
    J = 1 / (rho * tait_melt_v0(T))
    assert rel(d["bulkModulus"][melt], J / C_TAIT * (B + p)).max() \
        < REL_EXACT


def test_tait_zero_pressure_is_one_over_v0(material_curves):
    """rho(p -> 0, T) = 1/v0(T) on the melt branch, 1/(v0 + vt) on the solid
    branch (the Tait term vanishes at p = 0)."""
    run = material_curves(
        tait_card(),
        "equationOfState { pressures (0); Tmin 300; Tmax 600; points 301; }")
    d = run.csv("density")
    assert np.all(d["p"] == 0)
    T = d["T"]
    melt = T > TAIT["b5"]
    assert melt.sum() > 50 and (~melt).sum() > 50
    dT = T - TAIT["b5"]
    v0m = TAIT["b1m"] + TAIT["b2m"] * dT
    v0s = TAIT["b1s"] + TAIT["b2s"] * dT
    vt0 = TAIT["b7"] * np.exp(TAIT["b8"] * dT)
    assert rel(d["rho"][melt], 1 / v0m[melt]).max() < REL_EXACT
    assert rel(d["rho"][~melt], 1 / (v0s + vt0)[~melt]).max() < REL_EXACT


def test_tait_psi_central_difference(material_curves):
    """psi = d(rho)/dp against a central difference of the written rho.

    Step h = 1e4 Pa.  Truncation error of the central difference, relative:
    (h^2/6)|rho'''|/|rho'|, with the p-scales of rho being B + p >= 7e7 Pa
    (log term) and 1/b9 = 5e7 Pa (vt term): <= (1e4/5e7)^2 = 4e-8.  Rounding:
    15 digits of rho in the CSV give 5e-16 rho/(h psi) = 5e-16 K/h with the
    bulk modulus K <= 1e10 Pa: 5e-10.  Bound 5e-8; tolerance 5e-7 (x10).
    A missing vt derivative in psi is an O(1) error near Tt.
    """
    h = 1e4
    centres = [1e6, 20e6, 80e6, 140e6]
    pressures = [x for pc in centres for x in (pc - h, pc, pc + h)]
    run = material_curves(
        tait_card(),
        "equationOfState { pressures (%s); Tmin 400; Tmax 560; points 161; }"
        % " ".join("%r" % x for x in pressures))
    d = run.csv("density")
    nT = 161
    rho = d["rho"].reshape(len(pressures), nT)
    psi = d["psi"].reshape(len(pressures), nT)
    T = d["T"][:nT]

    worst = 0.0
    nSolid = 0
    for k, pc in enumerate(centres):
        lo, mid, hi = 3 * k, 3 * k + 1, 3 * k + 2
        # Same branch at p - h and p + h (Tt moves by b6 h = 1.5e-3 K)
        same = (T > tait_Tt(pc - h)) == (T > tait_Tt(pc + h))
        fd = (rho[hi] - rho[lo]) / (2 * h)
        worst = max(worst, rel(psi[mid][same], fd[same]).max())
        nSolid += np.sum(same & (T <= tait_Tt(pc)))
    assert nSolid > 100  # the solid branch (with vt) is tested too
    assert worst < 5e-7, worst


def test_tait_transition_at_Tt(material_curves):
    """The branch switches exactly at Tt(p) = b5 + b6 p.

    On a 0.1 K grid offset by 0.05 K from Tt: every row at T <= Tt matches
    the solid branch and every row above it the melt branch (REL_EXACT),
    while at the two grid points enclosing Tt the two branches differ by far
    more than REL_EXACT (so the check discriminates).  The specific volume,
    continuous at Tt for this card (b1s + b7 = b1m), has a kink there: the
    largest second difference of v(T) is at one of the two enclosing points.
    """
    pressures = [0, 50e6, 100e6]
    nT = 401
    run = material_curves(
        tait_card(),
        "equationOfState { pressures (0 50e6 100e6); "
        "Tmin 480.05; Tmax 520.05; points %d; }" % nT)
    d = run.csv("density")
    for k, p in enumerate(pressures):
        T = d["T"][k * nT:(k + 1) * nT]
        rho = d["rho"][k * nT:(k + 1) * nT]
        Tt = tait_Tt(p)
        (vm, _), (vs, _) = tait_branches(p, T)
        below = T <= Tt
        assert rel(rho[below], 1 / vs[below]).max() < REL_EXACT
        assert rel(rho[~below], 1 / vm[~below]).max() < REL_EXACT

        i = np.flatnonzero(below)[-1]       # last solid point
        assert T[i] < Tt < T[i + 1]
        for j in (i, i + 1):
            assert rel(vm[j], vs[j]) > 1e6 * REL_EXACT, (p, T[j])

        # Kink of v(T) at Tt: second difference centred at i or i + 1
        d2 = np.abs(np.diff(1 / rho, 2))     # d2[m] is centred at T[m + 1]
        assert np.argmax(d2) + 1 in (i, i + 1), (p, T[np.argmax(d2) + 1])


def test_tait_molten_form_round_trip(material_curves):
    """moltenForm.csv: J = v(p,T)/v0(T) equals 1 - C ln(1 + p/B) (the melt
    branch), pMolten(1, T) = 0 exactly, and pMolten(J(p), T) = p.

    Round trip tolerance: J is the ratio rho(0)/rho(p), a few ulp (say
    4e-16) off; dp/dJ = -(B + p)/C, so |pMolten - p| <= 4e-16 (B + p)/C,
    i.e. < 3e-6 Pa here; we allow 100x: 4e-14 (B + p)/C.
    """
    run = material_curves(
        tait_card(),
        "equationOfState { pressures (1e5 50e6 100e6 150e6); "
        "Tmin 300; Tmax 600; points 121; }")
    m = run.csv("moltenForm")
    T, p, J, pM = m["T"], m["p"], m["J"], m["pMolten"]

    # Only melt states, and all of them (the p = 0 row added by the section)
    Tgrid = np.linspace(300, 600, 121)
    expected = sum(np.sum((Tgrid > tait_Tt(pp)) & (Tgrid > TAIT["b5"]))
                   for pp in [0, 1e5, 50e6, 100e6, 150e6])
    assert len(T) == expected
    assert np.all(T > tait_Tt(p))

    zero = p == 0
    assert zero.sum() > 0
    assert np.all(J[zero] == 1) and np.all(pM[zero] == 0)

    B = tait_melt_B(T)
    assert np.abs(J - (1 - C_TAIT * np.log1p(p / B))).max() < REL_EXACT
    assert np.all(np.abs(pM - p) <= 4e-14 * (B + p) / C_TAIT), \
        np.abs(pM - p).max()


def test_tait_C_from_card(material_curves):
    """A non-default C is used: J = 1 - C ln(1 + p/B) with C = 0.1."""
    run = material_curves(
        tait_card(extra="        C 0.1;"),
        "equationOfState { pressures (100e6); Tmin 500; Tmax 600; "
        "points 11; }")
    m = run.csv("moltenForm")
    B = tait_melt_B(m["T"])
    pos = m["p"] > 0
    assert np.abs(m["J"][pos] - (1 - 0.1 * np.log1p(m["p"][pos] / B[pos]))
                  ).max() < REL_EXACT
    d = run.csv("density")
    v, _ = tait_v(d["p"], d["T"], C=0.1)
    assert rel(d["rho"], 1 / v).max() < REL_EXACT


# ---------------------------------------------------------------------------
# rhoConst and perfectGas

def test_rhoConst(material_curves):
    run = material_curves(
        "equationOfState { model rhoConst; rhoConstCoeffs { rho 1150; } }")
    assert "Selecting equationOfState model rhoConst" in run.log
    d = run.csv("density")
    # Exact: the model returns its coefficient, psi = 0, K = GREAT = 1e15
    assert np.all(d["rho"] == 1150)
    assert np.all(d["psi"] == 0)
    assert np.all(d["bulkModulus"] == 1e15)
    # No molten form
    assert not (run.outputDir / "moltenForm.csv").exists()


def test_perfectGas(material_curves):
    run = material_curves(
        "equationOfState { model perfectGas; R 296.8; }",
        "equationOfState { pressures (0 1e5 2e6); Tmin 250; Tmax 700; "
        "points 10; }")
    assert "Selecting equationOfState model perfectGas" in run.log
    d = run.csv("density")
    p, T = d["p"], d["T"]
    R = 296.8
    pos = p > 0
    assert np.all(d["rho"][~pos] == 0)
    assert rel(d["rho"][pos], p[pos] / (R * T[pos])).max() < REL_EXACT
    assert rel(d["psi"], 1 / (R * T)).max() < REL_EXACT
    assert rel(d["bulkModulus"][pos], p[pos]).max() < REL_EXACT
    assert not (run.outputDir / "moltenForm.csv").exists()


def test_perfectGas_default_R(material_curves):
    run = material_curves(
        "equationOfState { model perfectGas; }",
        "equationOfState { pressures (1e5); Tmin 300; Tmax 400; points 3; }")
    assert "287 (default)" in run.log
    d = run.csv("density")
    assert rel(d["rho"], 1e5 / (287.0 * d["T"])).max() < REL_EXACT


# ---------------------------------------------------------------------------
# Bad cards: FatalIOError naming the file and the entry

def test_unknown_model(material_curves):
    run = material_curves(
        "equationOfState { model Tiat; }", expect_fail=True)
    assert_fatal_io(run, "Tiat")
    assert "Unknown equationOfState model type Tiat" in run.log
    assert "Tait" in run.log.split("Valid equationOfState model types")[1]


def test_missing_b3m(material_curves):
    run = material_curves(tait_card(drop=("b3m",)), expect_fail=True)
    assert_fatal_io(run, "b3m")
    assert "Entry 'b3m' not found" in run.log


@pytest.mark.parametrize("C", [1.2, 0.0, -0.1])
def test_C_out_of_range(material_curves, C):
    run = material_curves(
        tait_card(extra="        C %r;" % C), expect_fail=True)
    assert_fatal_io(run, "Entry 'C'")
    assert "TaitCoeffs" in run.log


def test_b1m_not_positive(material_curves):
    coeffs = dict(TAIT, b1m=-9.8e-4)
    run = material_curves(tait_card(coeffs), expect_fail=True)
    assert_fatal_io(run, "Entry 'b1m'")


def test_negative_R(material_curves):
    run = material_curves(
        "equationOfState { model perfectGas; R -287; }", expect_fail=True)
    assert_fatal_io(run, "Entry 'R'")


def test_rhoConst_zero_rho(material_curves):
    run = material_curves(
        "equationOfState { model rhoConst; rho 0; }", expect_fail=True)
    assert_fatal_io(run, "Entry 'rho'")
