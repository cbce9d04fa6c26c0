"""Thermal properties (libformFlowThermal) through materialCurves.

Cp, kappa and kappaThickness are OpenFOAM Function1s of T; the checks
compare thermal.csv with the card's constants and with numpy's linear
interpolation of the card's tables (both clamp outside the table).
"""

import numpy as np
import pytest

from conftest import assert_fatal_io

# Values are written with 15 significant digits: 1e-12 relative leaves
# room for the rounding of T and of the interpolation weights.
RTOL = 1e-12


def test_constants_and_defaults(material_curves):
    run = material_curves("thermal { Cp constant 1200; kappa 0.25; }")
    table = run.csv("thermal")
    # Default sampling: 300 .. 600 K, 61 points
    assert np.allclose(table["T"], np.linspace(300, 600, 61), rtol=0,
                       atol=1e-12)
    assert np.all(table["Cp"] == 1200)
    assert np.all(table["kappa"] == 0.25)
    # kappaThickness defaults to kappa, emissivity to 0.9
    assert np.all(table["kappaThickness"] == 0.25)
    assert "kappaThickness = kappa (default)" in run.log
    assert "emissivity     0.9 (default)" in run.log
    assert "Cp constant 1200;" in run.log


CP_ROWS = [(300.0, 1000.0), (400.0, 1500.0), (600.0, 1600.0)]
KAPPA_ROWS = [(300.0, 0.30), (600.0, 0.40)]


def table(rows):
    return "table (%s)" % " ".join("(%r %r)" % row for row in rows)


def test_tables_interpolate_linearly(material_curves):
    card = """thermal
{
    Cp              %s;
    kappa           %s;
    kappaThickness  constant 0.35;
    emissivity      0.8;
}
""" % (table(CP_ROWS), table(KAPPA_ROWS))
    run = material_curves(
        card, "thermal { Tmin 250; Tmax 650; points 81; }")
    out = run.csv("thermal")
    T = out["T"]
    assert np.allclose(T, np.linspace(250, 650, 81), rtol=0, atol=1e-12)

    cp = np.array(CP_ROWS)
    kappa = np.array(KAPPA_ROWS)
    # np.interp: linear between rows, clamped outside, as Function1 table
    # with its default outOfBounds clamp
    assert np.allclose(out["Cp"], np.interp(T, cp[:, 0], cp[:, 1]),
                       rtol=RTOL, atol=0)
    assert np.allclose(out["kappa"], np.interp(T, kappa[:, 0], kappa[:, 1]),
                       rtol=RTOL, atol=0)
    assert np.all(out["kappaThickness"] == 0.35)
    # Spot values between rows: 350 K lies half way 1000 -> 1500
    i = np.argmin(np.abs(T - 350))
    assert out["Cp"][i] == pytest.approx(1250, rel=RTOL)
    assert out["kappa"][i] == pytest.approx(0.3 + 0.1 * 50 / 300, rel=RTOL)
    assert "emissivity     0.8" in run.log
    assert "(default)" not in run.log.split("Thermal properties")[1] \
        .split("Thermal curves")[0]


def test_missing_Cp(material_curves):
    run = material_curves("thermal { kappa 0.25; }", expect_fail=True)
    assert_fatal_io(run, "Cp")


@pytest.mark.parametrize("card, entry", [
    ("thermal { Cp 1200; kappa constant -0.25; }", "'kappa'"),
    ("thermal { Cp 1200; kappa 0; }", "'kappa'"),
    ("thermal { Cp -1200; kappa 0.25; }", "'Cp'"),
    # Positive at 300 K, <= 0 from 750 K on: inside the checked range
    ("thermal { Cp 1200; kappa table ((300 0.3) (900 -0.1)); }",
     "'kappa'"),
    ("thermal { Cp 1200; kappa 0.25; kappaThickness -1; }",
     "'kappaThickness'"),
    ("thermal { Cp 1200; kappa 0.25; emissivity 1.5; }", "'emissivity'"),
])
def test_bad_values(material_curves, card, entry):
    run = material_curves(card, expect_fail=True)
    assert_fatal_io(run, entry)
