"""Crystallisation kinetics (libformFlowCrystallisation) through materialCurves.

The curves of X(t) are integrated by the model's own thetaIncrement(), the
path a solver takes; they are checked here against closed forms (isothermal
Avrami, Ziabicki half width) and against an independent scipy quadrature of
the Nakamura integral (constant cooling rate).
"""

import numpy as np
import pytest
from scipy import integrate

from conftest import assert_fatal_io

FOUR_LN2 = 4.0 * np.log(2.0)

# Representative PA6-like kinetics (not fitted to a material)
N, DH, KMAX, TMAX, D = 2.5, 36000.0, 0.5, 460.0, 30.0

NAKAMURA = """
crystallisation
{
    model       Nakamura;
    NakamuraCoeffs
    {
        n       %(n)s;
        dH      %(dH)s;
        Kmax    %(Kmax)s;
        Tmax    %(Tmax)s;
        D       %(D)s;
    }
}
"""

DEFAULTS = dict(n=N, dH=DH, Kmax=KMAX, Tmax=TMAX, D=D)

# Two DSC rows: (coolingRate [K/s] Kmax [1/s] Tmax [K] D [K])
ROWS = [(1.0, 0.2, 470.0, 20.0), (10.0, 0.8, 450.0, 30.0)]

TABLE = """
crystallisation
{
    model       Nakamura;
    NakamuraCoeffs
    {
        n       2;
        dH      30000;
        coolingRateTable
        (
%s
        );
    }
}
"""


def nakamura_card(**changes):
    values = dict(DEFAULTS, **changes)
    return NAKAMURA % values


def table_card(rows):
    return TABLE % "\n".join(
        "            (%s)" % " ".join(repr(v) for v in row) for row in rows)


def ziabicki(T, Kmax=KMAX, Tmax=TMAX, D=D):
    return Kmax * np.exp(-FOUR_LN2 * (T - Tmax) ** 2 / D ** 2)


def table_parameters(rate, rows=ROWS):
    """Kmax, Tmax, D linear in log(rate), clamped: independent of the C++."""
    rows = np.asarray(rows)
    x = np.log(rows[:, 0])
    return [np.interp(np.log(rate), x, rows[:, j]) for j in (1, 2, 3)]


def groups(table, key):
    """The rows of a stacked CSV table, one dict per value of column key."""
    out = {}
    for value in np.unique(table[key]):
        mask = table[key] == value
        out[value] = {name: col[mask] for name, col in table.items()}
    return out


# ---------------------------------------------------------------------------
# Nakamura
# ---------------------------------------------------------------------------

def test_isothermal_matches_avrami(material_curves):
    temperatures = (445.0, 460.0, 475.0)
    run = material_curves(
        nakamura_card(),
        "crystallisation { isothermalTemperatures (445 460 475); }")
    assert "Selecting crystallisation model Nakamura" in run.log

    iso = groups(run.csv("crystallisationIsothermal"), "T")
    assert sorted(iso) == list(temperatures)

    for T, g in iso.items():
        K = ziabicki(T)
        # Default duration: X reaches 0.999 at the end of the hold
        t = g["t"]
        assert t[0] == 0 and len(t) == 2001
        assert t[-1] == pytest.approx(np.log(1000.0) ** (1 / N) / K,
                                      rel=1e-12)
        # Stepping with constant T is exact up to round-off (15 digits in
        # the CSV, ~1e-13 accumulated over 2000 steps); 1e-6 is the brief's
        # tolerance and still catches a wrong K, n or sum by orders.
        exact = 1.0 - np.exp(-(K * t) ** N)
        err = np.max(np.abs(g["X"] - exact))
        print("isothermal T=%g: max |X - closed form| = %.3e" % (T, err))
        assert err < 1e-6
        assert np.max(np.abs(g["theta"] - K * t)) < 1e-9 * K * t[-1]
        assert g["X"][-1] == pytest.approx(0.999, abs=1e-9)


def test_isothermal_default_temperature_is_Tmax(material_curves):
    run = material_curves(nakamura_card())
    iso = run.csv("crystallisationIsothermal")
    # Exactly Tmax (written with 15 significant digits)
    assert np.all(iso["T"] == TMAX)


def theta_quadrature(rate, t, Tstart):
    """theta(t) = int_0^t K(Tstart - rate s) ds, scipy adaptive quadrature."""
    tPeak = (Tstart - TMAX) / rate
    theta = np.empty_like(t)
    for i, ti in enumerate(t):
        pts = [tPeak] if 0 < tPeak < ti else None
        theta[i] = integrate.quad(
            lambda s: ziabicki(Tstart - rate * s), 0.0, ti, points=pts,
            epsabs=1e-14, epsrel=1e-12, limit=200)[0]
    return theta


def test_constant_cooling_matches_quadrature(material_curves):
    run = material_curves(nakamura_card())
    cooling = groups(run.csv("crystallisationCooling"), "coolingRate")
    assert sorted(cooling) == [1.0, 10.0, 50.0]

    for rate, g in cooling.items():
        t = g["t"]
        assert g["T"][0] == 560 and g["T"][-1] == pytest.approx(350)
        assert np.allclose(g["T"], 560 - rate * t, rtol=0, atol=1e-9)
        sample = slice(None, None, 20)
        theta = theta_quadrature(rate, t[sample], 560.0)
        X = 1.0 - np.exp(-theta ** N)
        # The Gauss-Legendre pieces are accurate to ~1e-10 relative; quad
        # to 1e-12: 1e-5 on X is the brief's tolerance with a wide margin.
        err = np.max(np.abs(g["X"][sample] - X))
        print("cooling %g K/s: max |X - quad| = %.3e" % (rate, err))
        assert err < 1e-5
        assert np.max(np.abs(g["theta"][sample] - theta)) < 1e-8 * theta[-1]
    # Faster cooling leaves less time at the peak: lower final X
    assert cooling[1.0]["X"][-1] > cooling[10.0]["X"][-1] \
        > cooling[50.0]["X"][-1]


def test_dXdt_matches_finite_difference(material_curves):
    run = material_curves(
        nakamura_card(),
        "crystallisation { coolingRates (2); steps 20000; }")
    g = run.csv("crystallisationCooling")
    t, X, dXdt = g["t"], g["X"], g["dXdt"]
    dt = t[1] - t[0]
    central = (X[2:] - X[:-2]) / (2 * dt)
    # Truncation error of the central difference is dt^2/6 |X'''|; bound
    # X''' from the third differences of the table itself, with a factor 2
    # margin, plus the round-off of differencing 15-digit values.
    third = np.abs(np.diff(X, 3)) / dt ** 3
    tol = 2 * dt ** 2 / 6 * np.max(third) + 1e-14 / dt
    err = np.max(np.abs(central - dXdt[1:-1]))
    print("dXdt: max |FD - dXdt| = %.3e (tol %.3e, max dXdt %.3e)"
          % (err, tol, np.max(dXdt)))
    assert np.max(dXdt) > 1e-3
    assert err < tol
    # Also the closed form n theta^(n-1) K exp(-theta^n) at the same state
    K = ziabicki(g["T"])
    th = g["theta"]
    ref = N * th ** (N - 1) * K * np.exp(-th ** N)
    assert np.allclose(dXdt, ref, rtol=1e-10, atol=1e-300)


def test_ziabicki_peak_and_half_width(material_curves):
    run = material_curves(
        nakamura_card(),
        "crystallisation { coolingRates (1); Tstart 500; Tend 400;"
        " points 101; }")
    rate = run.csv("crystallisationRate")
    T, K = rate["T"], rate["K"]
    assert np.allclose(T, np.linspace(400, 500, 101), rtol=0, atol=1e-12)

    def at(T0):
        return K[np.argmin(np.abs(T - T0))]

    # 15 significant digits in the CSV
    assert at(TMAX) == pytest.approx(KMAX, rel=1e-13)
    assert at(TMAX - D / 2) == pytest.approx(KMAX / 2, rel=1e-13)
    assert at(TMAX + D / 2) == pytest.approx(KMAX / 2, rel=1e-13)
    assert np.allclose(K, ziabicki(T), rtol=1e-13, atol=0)


def test_cooling_rate_table(material_curves):
    rates = (0.5, 1.0, 3.0, np.sqrt(10.0), 10.0, 20.0)
    run = material_curves(
        table_card(ROWS),
        "crystallisation { coolingRates (%s); Tstart 520; Tend 400;"
        " points 121; }" % " ".join("%.17g" % r for r in rates))
    assert "Selecting crystallisation model Nakamura" in run.log
    curves = groups(run.csv("crystallisationRate"), "coolingRate")
    assert len(curves) == len(rates)

    for rate in rates:
        g = curves[min(curves, key=lambda r: abs(r - rate))]
        Kmax, Tmax, D = table_parameters(rate)
        # Parameters are linear in log(rate), computed independently here
        assert np.allclose(g["K"], ziabicki(g["T"], Kmax, Tmax, D),
                           rtol=1e-12, atol=1e-300)

    # Half way in log(rate) between the rows: the mean of the rows
    g = curves[min(curves, key=lambda r: abs(r - np.sqrt(10.0)))]
    assert np.allclose(g["K"], ziabicki(g["T"], 0.5, 460.0, 25.0),
                       rtol=1e-12, atol=1e-300)
    # Clamped outside the table: first row below, last row above
    assert np.allclose(curves[0.5]["K"], ziabicki(curves[0.5]["T"],
                       0.2, 470.0, 20.0), rtol=1e-12, atol=1e-300)
    assert np.allclose(curves[20.0]["K"], ziabicki(curves[20.0]["T"],
                       0.8, 450.0, 30.0), rtol=1e-12, atol=1e-300)
    # Isothermal (coolingRate 0) uses the first row: default T = its Tmax
    iso = run.csv("crystallisationIsothermal")
    assert np.all(iso["T"] == 470.0)
    exact = 1.0 - np.exp(-(0.2 * iso["t"]) ** 2)
    assert np.max(np.abs(iso["X"] - exact)) < 1e-6


def test_table_cooling_matches_quadrature(material_curves):
    """Cooling at a rate between the rows integrates the interpolated K."""
    run = material_curves(
        table_card(ROWS), "crystallisation { coolingRates (3); }")
    g = run.csv("crystallisationCooling")
    Kmax, Tmax, D = table_parameters(3.0)
    t = g["t"][::100]
    theta = np.array([integrate.quad(
        lambda s: ziabicki(560 - 3.0 * s, Kmax, Tmax, D), 0, ti,
        epsabs=1e-14, epsrel=1e-12, limit=200)[0] for ti in t])
    # Same origin as test_constant_cooling_matches_quadrature
    assert np.max(np.abs(g["X"][::100] - (1 - np.exp(-theta ** 2)))) < 1e-5


def test_small_avrami_index_is_finite(material_curves):
    """n < 1: dX/dt is singular at theta = 0 but must stay finite."""
    run = material_curves(nakamura_card(n=0.8))
    g = run.csv("crystallisationCooling")
    assert np.all(np.isfinite(g["dXdt"]))
    assert np.all(np.isfinite(g["X"]))
    assert np.all((g["X"] >= 0) & (g["X"] <= 1))


# ---------------------------------------------------------------------------
# none
# ---------------------------------------------------------------------------

def test_none_gives_no_crystallinity(material_curves):
    run = material_curves("crystallisation { model none; }")
    assert "Selecting crystallisation model none" in run.log
    for name in ("crystallisationIsothermal", "crystallisationCooling"):
        table = run.csv(name)
        assert len(table["X"]) > 1
        assert np.all(table["X"] == 0) and np.all(table["theta"] == 0)
    assert np.all(run.csv("crystallisationCooling")["dXdt"] == 0)
    assert np.all(run.csv("crystallisationRate")["K"] == 0)


# ---------------------------------------------------------------------------
# Bad cards
# ---------------------------------------------------------------------------

def test_unknown_model(material_curves):
    run = material_curves(
        nakamura_card().replace("Nakamura;", "Nakamora;"), expect_fail=True)
    assert_fatal_io(run, "Nakamora")
    assert "crystallisation model" in run.log


@pytest.mark.parametrize("entry, value, reason", [
    ("n", -2, "must be > 0"),
    ("n", 0, "must be > 0"),
    ("D", 0, "must be > 0"),
    ("D", -5, "must be > 0"),
    ("Kmax", 0, "must be > 0"),
    ("dH", -1, "must be >= 0"),
])
def test_out_of_range(material_curves, entry, value, reason):
    run = material_curves(nakamura_card(**{entry: value}), expect_fail=True)
    assert_fatal_io(run, "'%s'" % entry)
    assert reason in run.log


def test_missing_Kmax(material_curves):
    card = "\n".join(line for line in nakamura_card().splitlines()
                     if "Kmax" not in line)
    run = material_curves(card, expect_fail=True)
    assert_fatal_io(run, "Kmax")
    assert "NakamuraCoeffs" in run.log


def test_unsorted_table(material_curves):
    run = material_curves(table_card(ROWS[::-1]), expect_fail=True)
    assert_fatal_io(run, "'coolingRateTable'")
    assert "increase" in run.log


@pytest.mark.parametrize("row", [
    (5.0, 0.3, 460.0),           # three values
    (5.0, 0.3, 460.0, 0.0),      # D = 0
    (-5.0, 0.3, 460.0, 20.0),    # negative rate
])
def test_bad_table_row(material_curves, row):
    run = material_curves(table_card([ROWS[0], row]), expect_fail=True)
    assert_fatal_io(run, "'coolingRateTable'")
    assert "row 1" in run.log
