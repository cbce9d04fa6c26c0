"""Viscosity library (libformFlowViscosity) through materialCurves.

Every model of the viscosityLaw selection table (Newtonian, powerLaw, Cross,
CrossWLF) is run on a card and compared with closed forms evaluated here in
numpy.  The Cross-WLF form is that of the shared REFERENCE.md (with the
minus sign Doerr et al. lost).

Tolerances
- REL_EXACT = 1e-12: the C++ and numpy evaluate the same closed form in
  double precision (a few ulp through exp/pow; the WLF exponent is at most
  ~30, so its rounding ~30 eps = 7e-15 relative in exp), and the CSV holds
  15 significant digits (5e-16 relative); 1e-12 leaves a factor of >100.
"""

import numpy as np
import pytest

from conftest import assert_fatal_io

REL_EXACT = 1e-12

# Representative PA6-like Cross-WLF card (not a measured data set)
CWLF = dict(n=0.3, tauStar=1.5e5, D1=1.5e11, D2=323.15, D3=1e-7,
            A1=26.0, A2=51.6)


def cwlf_card(coeffs=None, drop=()):
    coeffs = dict(CWLF if coeffs is None else coeffs)
    for key in drop:
        coeffs.pop(key)
    body = "\n".join("        %s %r;" % kv for kv in coeffs.items())
    return ("viscosity\n{\n    model CrossWLF;\n    CrossWLFCoeffs\n    {\n"
            + body + "\n    }\n}\n")


def cwlf_eta0(T, p, c=CWLF, etaMax=1e12):
    """Capped WLF zero-shear viscosity, evaluated without overflow."""
    T = np.asarray(T, float)
    dT = T - (c["D2"] + c["D3"] * p)
    den = c["A2"] + dT
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        x = np.where(den > 0, -c["A1"] * dT / np.where(den > 0, den, 1),
                     np.inf)
        wlf = c["D1"] * np.exp(np.minimum(x, 700.0))
    return np.where((den <= 0) | (x >= np.log(etaMax / c["D1"])),
                    etaMax, wlf)


def cross(eta0, gd, tauStar, n, etaInf=0.0):
    return etaInf + (eta0 - etaInf) / (1 + (eta0 * gd / tauStar)**(1 - n))


def rel(a, b):
    return np.abs(np.asarray(a) / np.asarray(b) - 1)


def flow_curves(run):
    """viscosity.csv split by temperature: {T: (shearRate, eta)}."""
    v = run.csv("viscosity")
    return {T: (v["shearRate"][v["T"] == T], v["eta"][v["T"] == T])
            for T in np.unique(v["T"])}


# ---------------------------------------------------------------------------
# Cross-WLF

def test_crossWLF_closed_form(material_curves):
    run = material_curves(cwlf_card())
    assert "Selecting viscosity model CrossWLF" in run.log
    v = run.csv("viscosity")
    # Section defaults: 3 temperatures x 91 shear rates 1e-3..1e6, p = 1e5
    assert len(v["T"]) == 3 * 91
    np.testing.assert_allclose(np.unique(v["T"]), [523.15, 553.15, 583.15],
                               rtol=1e-15)
    assert np.all(v["p"] == 1e5)
    assert v["shearRate"].min() == 1e-3 and v["shearRate"].max() == 1e6
    # Log spacing: constant ratio between neighbours (to 1e-12: exp of a
    # log, 15 digits)
    gd = v["shearRate"][:91]
    r = gd[1:] / gd[:-1]
    assert rel(r, 10**(9 / 90)).max() < 1e-12

    eta0 = cwlf_eta0(v["T"], v["p"])
    ref = cross(eta0, v["shearRate"], CWLF["tauStar"], CWLF["n"])
    assert rel(v["eta"], ref).max() < REL_EXACT

    z = run.csv("zeroShearViscosity")
    assert len(z["T"]) == 221 and z["T"].min() == 400 and z["T"].max() == 620
    assert rel(z["eta0"], cwlf_eta0(z["T"], z["p"])).max() < REL_EXACT


def test_crossWLF_zero_shear_limit(material_curves):
    """eta -> eta0 as shearRate -> 0.

    With x = (eta0 gd/tauStar)^(1-n), 1 - eta/eta0 = x/(1 + x) < x.  At the
    lowest rate gd = 1e-9 1/s and eta0 <= 200 Pa s (523.15 K, the coldest
    curve): x = (200e-9/1.5e5)^0.7 = 7e-9 < 1e-6, so eta/eta0 must agree to
    rel 1e-6 (and, as a sharper check, to x(1 + 1e-9) + REL_EXACT).
    """
    run = material_curves(
        cwlf_card(),
        "viscosity { shearRateMin 1e-9; shearRateMax 1e6; points 16; "
        "Tmin 523.15; Tmax 583.15; TPoints 3; }")
    z = run.csv("zeroShearViscosity")
    for T, (gd, eta) in flow_curves(run).items():
        eta0 = z["eta0"][np.argmin(np.abs(z["T"] - T))]
        x = (eta0 * gd[0] / CWLF["tauStar"])**(1 - CWLF["n"])
        assert x < 1e-6
        dev = 1 - eta[0] / eta0
        assert 0 <= dev < 1e-6
        assert abs(dev - x / (1 + x)) < REL_EXACT
        # eta decreases monotonically with shear rate
        assert np.all(np.diff(eta) < 0)


def test_crossWLF_high_shear_slope(material_curves):
    """d ln(eta)/d ln(gd) -> n - 1 at high shear rate.

    d ln(eta)/d ln(gd) = -(1 - n) x/(1 + x), so its distance from n - 1 is
    (1 - n)/(1 + x), decreasing in gd; the chord slope between the last two
    points is a mean of the derivative over that interval, hence within
    (1 - n)/(1 + x(gd_lower)) of n - 1.  At gd = 1e9 1/s this bound is
    < 1e-3 on every curve; a wrong exponent (e.g. n instead of 1 - n) fails.
    """
    run = material_curves(
        cwlf_card(),
        "viscosity { shearRateMin 1e-3; shearRateMax 1e9; points 121; "
        "Tmin 523.15; Tmax 583.15; TPoints 3; }")
    z = run.csv("zeroShearViscosity")
    n = CWLF["n"]
    for T, (gd, eta) in flow_curves(run).items():
        eta0 = z["eta0"][np.argmin(np.abs(z["T"] - T))]
        slope = np.log(eta[-1] / eta[-2]) / np.log(gd[-1] / gd[-2])
        x = (eta0 * gd[-2] / CWLF["tauStar"])**(1 - n)
        bound = (1 - n) / (1 + x)
        assert bound < 1e-3
        assert abs(slope - (n - 1)) <= bound, (T, slope, bound)


def test_crossWLF_temperature_shift(material_curves):
    """WLF shift factor eta0(T1)/eta0(T2) =
    exp(-A1 (T1 - T*)/(A2 + T1 - T*) + A1 (T2 - T*)/(A2 + T2 - T*)).
    Ratios of two CSV values: 2 x 5e-16 from the digits plus the exp
    rounding, well inside REL_EXACT."""
    run = material_curves(
        cwlf_card(), "viscosity { pressure 0; Tmin 450; Tmax 620; "
        "TPoints 171; }")
    z = run.csv("zeroShearViscosity")
    T = z["T"]
    Ts = CWLF["D2"]
    A1, A2 = CWLF["A1"], CWLF["A2"]
    ref = 0  # index of T2 = 450 K
    ratio = z["eta0"] / z["eta0"][ref]
    shift = np.exp(-A1 * (T - Ts) / (A2 + T - Ts)
                   + A1 * (T[ref] - Ts) / (A2 + T[ref] - Ts))
    assert rel(ratio, shift).max() < REL_EXACT
    # A real shift: the viscosity falls by more than a decade over 170 K
    assert ratio[-1] < 0.1


def test_crossWLF_pressure_shift(material_curves):
    """T* = D2 + D3 p: at p = 100 MPa the zero-shear curve is the p = 0
    curve moved by D3 p = 10 K, i.e. eta0(T + 10 K, p) = eta0(T, 0), on a
    1 K grid (so the shift is 10 grid points).  The grid temperatures carry
    ~1e-13 K of rounding, d ln(eta0)/dT <= 0.1 1/K: 1e-14, inside
    REL_EXACT."""
    curves = "viscosity { pressure %r; Tmin 450; Tmax 620; TPoints 171; }"
    z0 = material_curves(cwlf_card(), curves % 0.0,
                         name="p0").csv("zeroShearViscosity")
    z1 = material_curves(cwlf_card(), curves % 100e6,
                         name="p100").csv("zeroShearViscosity")
    assert np.all(z1["p"] == 100e6)
    shift = int(round(CWLF["D3"] * 100e6))   # 10 grid points of 1 K
    assert shift == 10
    assert rel(z1["eta0"][shift:], z0["eta0"][:-shift]).max() < REL_EXACT
    assert rel(z1["eta0"], cwlf_eta0(z1["T"], 100e6)).max() < REL_EXACT
    # Pressure raises the viscosity
    assert np.all(z1["eta0"] > z0["eta0"])


def test_crossWLF_etaMax_below_Tstar(material_curves):
    """Below T* the WLF form grows without bound and diverges at
    T = T* - A2: eta0 = etaMax where A2 + T - T* <= 0 and where the WLF
    value exceeds etaMax; the exact WLF value elsewhere.  The run must not
    stop on a floating-point exception near T* - A2 (exp overflow)."""
    c = dict(CWLF, D1=1e6, D2=460.0, D3=0.0, etaMax=1e9)
    run = material_curves(
        cwlf_card(c), "viscosity { pressure 0; Tmin 400; Tmax 620; "
        "TPoints 221; }")
    z = run.csv("zeroShearViscosity")
    T, eta0 = z["T"], z["eta0"]
    den = c["A2"] + T - c["D2"]
    diverged = den <= 0
    x = -c["A1"] * (T - c["D2"]) / np.where(diverged, 1, den)
    capped = ~diverged & (x >= np.log(c["etaMax"] / c["D1"]))
    wlf = ~diverged & ~capped
    assert diverged.sum() > 5 and capped.sum() > 5 and wlf.sum() > 100
    assert np.all(eta0[diverged] == 1e9)
    assert np.all(eta0[capped] == 1e9)
    assert rel(eta0[wlf], c["D1"] * np.exp(x[wlf])).max() < REL_EXACT
    assert eta0.max() == 1e9
    # The flow curves use the capped eta0
    v = run.csv("viscosity")
    assert rel(v["eta"], cross(cwlf_eta0(v["T"], 0, c, 1e9), v["shearRate"],
                               c["tauStar"], c["n"])).max() < REL_EXACT


def test_crossWLF_etaInf(material_curves):
    c = dict(CWLF, etaInf=5.0)
    run = material_curves(cwlf_card(c))
    v = run.csv("viscosity")
    eta0 = cwlf_eta0(v["T"], v["p"])
    ref = cross(eta0, v["shearRate"], c["tauStar"], c["n"], 5.0)
    assert rel(v["eta"], ref).max() < REL_EXACT


# ---------------------------------------------------------------------------
# Cross, powerLaw, Newtonian

def test_cross(material_curves):
    run = material_curves(
        "viscosity { model Cross; CrossCoeffs { eta0 800; tauStar 2e5; "
        "n 0.35; etaInf 2; } }")
    assert "Selecting viscosity model Cross\n" in run.log
    v = run.csv("viscosity")
    ref = cross(800.0, v["shearRate"], 2e5, 0.35, 2.0)
    assert rel(v["eta"], ref).max() < REL_EXACT
    # Temperature independent
    z = run.csv("zeroShearViscosity")
    assert np.all(z["eta0"] == 800)


def test_powerLaw(material_curves):
    """eta = min(etaMax, max(etaMin, K gd^(n-1))); both clips are hit on
    1e-3..1e6 1/s with K = 1e4 Pa s^n, n = 0.4, etaMin 10, etaMax 1e5."""
    run = material_curves(
        "viscosity { model powerLaw; powerLawCoeffs { K 1e4; n 0.4; "
        "etaMin 10; etaMax 1e5; } }")
    assert "Selecting viscosity model powerLaw" in run.log
    v = run.csv("viscosity")
    gd = v["shearRate"]
    raw = 1e4 * gd**(0.4 - 1)
    ref = np.clip(raw, 10, 1e5)
    assert np.sum(raw > 1e5) > 5 and np.sum(raw < 10) > 5
    assert rel(v["eta"], ref).max() < REL_EXACT
    # Zero-shear limit of a shear-thinning power law: etaMax
    assert np.all(run.csv("zeroShearViscosity")["eta0"] == 1e5)


def test_powerLaw_defaults_and_zero_shear(material_curves):
    """Defaults etaMin 0, etaMax 1e12; n = 1 is Newtonian with eta0 = K."""
    run = material_curves(
        "viscosity { model powerLaw; K 300; n 1; }")
    assert "etaMax         1e+12 (default)" in run.log
    v = run.csv("viscosity")
    assert rel(v["eta"], 300.0).max() < REL_EXACT
    assert np.all(run.csv("zeroShearViscosity")["eta0"] == 300)


def test_newtonian(material_curves):
    run = material_curves("viscosity { model Newtonian; eta 1234.5; }")
    assert "Selecting viscosity model Newtonian" in run.log
    assert np.all(run.csv("viscosity")["eta"] == 1234.5)
    assert np.all(run.csv("zeroShearViscosity")["eta0"] == 1234.5)


# ---------------------------------------------------------------------------
# Bad cards: FatalIOError naming the file and the entry

def test_unknown_model(material_curves):
    run = material_curves("viscosity { model CrossWFL; }", expect_fail=True)
    assert_fatal_io(run, "CrossWFL")
    assert "Unknown viscosity model type CrossWFL" in run.log
    assert "CrossWLF" in run.log.split("Valid viscosity model types")[1]


@pytest.mark.parametrize("n", [-0.1, 1.5])
def test_crossWLF_n_out_of_range(material_curves, n):
    run = material_curves(cwlf_card(dict(CWLF, n=n)), expect_fail=True)
    assert_fatal_io(run, "Entry 'n'")
    assert "CrossWLFCoeffs" in run.log


def test_cross_n_above_one(material_curves):
    run = material_curves(
        "viscosity { model Cross; eta0 800; tauStar 2e5; n 1.2; }",
        expect_fail=True)
    assert_fatal_io(run, "Entry 'n'")


def test_powerLaw_n_not_positive(material_curves):
    run = material_curves(
        "viscosity { model powerLaw; K 1e4; n 0; }", expect_fail=True)
    assert_fatal_io(run, "Entry 'n'")


@pytest.mark.parametrize("tauStar", [0.0, -1e5])
def test_crossWLF_tauStar_not_positive(material_curves, tauStar):
    run = material_curves(cwlf_card(dict(CWLF, tauStar=tauStar)),
                          expect_fail=True)
    assert_fatal_io(run, "Entry 'tauStar'")


def test_crossWLF_missing_D1(material_curves):
    run = material_curves(cwlf_card(drop=("D1",)), expect_fail=True)
    assert_fatal_io(run, "D1")
    assert "Entry 'D1' not found" in run.log


def test_crossWLF_A2_not_positive(material_curves):
    run = material_curves(cwlf_card(dict(CWLF, A2=0.0)), expect_fail=True)
    assert_fatal_io(run, "Entry 'A2'")


def test_newtonian_eta_not_positive(material_curves):
    run = material_curves("viscosity { model Newtonian; eta -1; }",
                          expect_fail=True)
    assert_fatal_io(run, "Entry 'eta'")
