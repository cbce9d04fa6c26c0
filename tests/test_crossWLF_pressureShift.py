"""Cross-WLF pressure shift (issue 15, deliverable 5): Moldflow's
seven-coefficient form T* = D2 + D3 p, A2 = A2~ + D3 p (pressureShift
TstarAndA2) against the form of the older cards, A2 constant
(pressureShift Tstar, the default), through materialCurves.

The reference is python/formflow/viscosityLaws.py (numpy, the closed form
of REFERENCE.md).

Tolerances
- REL_EXACT = 1e-12, as in test_viscosity.py: C++ and numpy evaluate the
  same closed form in double precision (WLF exponent ~20: ~5e-15 relative
  through exp), the CSV holds 15 significant digits.
"""

import numpy as np
import pytest

from conftest import assert_fatal_io
from formflow.viscosityLaws import cross, crossWLF_eta0

REL_EXACT = 1e-12

# Representative PA6-like card with the issue's D3 = 1.5e-7 K/Pa
CWLF = dict(n=0.3, tauStar=1.5e5, D1=1.5e11, D2=323.15, D3=1.5e-7,
            A1=26.0, A2=51.6)
T_TEST = 503.0
PRESSURES = [0.0, 50e6, 100e6]
# 493, 503, 513 K: the zero-shear table holds 503 K exactly
CURVES = ("viscosity { pressure %r; temperatures (503); Tmin 493; "
          "Tmax 513; TPoints 3; shearRateMin 1; shearRateMax 1e5; "
          "points 6; }")


def card(shift=None, **over):
    c = dict(CWLF, **over)
    body = "\n".join("        %s %r;" % kv for kv in c.items())
    if shift is not None:
        body += "\n        pressureShift %s;" % shift
    return ("viscosity\n{\n    model CrossWLF;\n    CrossWLFCoeffs\n    {\n"
            + body + "\n    }\n}\n")


def rel(a, b):
    return np.abs(np.asarray(a) / np.asarray(b) - 1)


def eta0_at(run, T):
    z = run.csv("zeroShearViscosity")
    i = np.flatnonzero(np.abs(z["T"] - T) < 1e-9)
    assert len(i) == 1, z["T"]
    return z["eta0"][i[0]]


@pytest.mark.parametrize("shift", ["Tstar", "TstarAndA2"])
def test_pressure_shift_closed_form(material_curves, shift):
    """eta0(503 K, p) and the flow curve at 0, 50, 100 MPa against the
    closed form of the selected form."""
    c = {k: CWLF[k] for k in ("D1", "D2", "D3", "A1", "A2")}
    for p in PRESSURES:
        run = material_curves(card(shift), CURVES % p,
                              name="%s_%g" % (shift, p))
        assert "pressureShift  %s\n" % shift in run.log
        z = run.csv("zeroShearViscosity")
        assert np.all(z["p"] == p)
        ref0 = crossWLF_eta0(z["T"], p, pressureShift=shift, **c)
        assert rel(z["eta0"], ref0).max() < REL_EXACT, (p, z["eta0"], ref0)
        v = run.csv("viscosity")
        assert np.all(v["T"] == T_TEST)
        ref = cross(crossWLF_eta0(T_TEST, p, pressureShift=shift, **c),
                    v["shearRate"], CWLF["tauStar"], CWLF["n"])
        assert rel(v["eta"], ref).max() < REL_EXACT


def test_two_forms_differ_as_the_issue_says(material_curves):
    """The issue: with A2 constant eta0 is about 50 % low at 50 MPa and
    503 K.  Hand evaluation: T* = 330.65 K, T - T* = 172.35 K;
    exponent -26 x 172.35/223.95 = -20.0094 (Tstar) against
    -26 x 172.35/231.45 = -19.3610 (TstarAndA2): ratio
    exp(-0.6484) = 0.5229.  Equal at p = 0 (to the CSV digits)."""
    e = {}
    for shift in ("Tstar", "TstarAndA2"):
        for p in (0.0, 50e6):
            run = material_curves(card(shift), CURVES % p,
                                  name="%s_%g" % (shift, p))
            e[shift, p] = eta0_at(run, T_TEST)
    assert rel(e["Tstar", 0.0], e["TstarAndA2", 0.0]) < REL_EXACT
    ratio = e["Tstar", 50e6] / e["TstarAndA2", 50e6]
    assert abs(ratio - 0.5229) < 1e-4, ratio
    # Hand value of the seven-coefficient eta0 at 50 MPa, 503 K
    hand = 1.5e11 * np.exp(-26 * 172.35 / (51.6 + 7.5 + 172.35))
    assert rel(e["TstarAndA2", 50e6], hand) < REL_EXACT


def test_seven_coefficient_pole_does_not_move(material_curves):
    """TstarAndA2: A2 + T - T* = A2~ + T - D2, so the WLF pole stays at
    T = D2 - A2~ at any pressure, while in the Tstar form it moves with
    T* (at 100 MPa: 15 K higher).  D2 = 460 K, A2~ = 51.6 K: pole at
    408.4 K (TstarAndA2) and 423.4 K (Tstar, 100 MPa).  At 415 and 420 K,
    between the two poles, with etaMax 1e300 (no cap: the exponent
    26 x 60/6.6 = 236 at most): finite WLF values in the seven-coefficient
    form, etaMax (past the pole) in the Tstar form."""
    c = dict(D1=1e6, D2=460.0, etaMax=1e300)
    curves = ("viscosity { pressure 100e6; temperatures (500); Tmin 415; "
              "Tmax 420; TPoints 2; }")
    z = material_curves(card("TstarAndA2", **c), curves,
                        name="A2").csv("zeroShearViscosity")
    assert np.all(z["eta0"] < 1e300) and np.all(z["eta0"] > 1e6)
    ref = crossWLF_eta0(z["T"], 100e6, 1e6, 460.0, 1.5e-7, 26.0, 51.6,
                        "TstarAndA2", etaMax=1e300)
    assert rel(z["eta0"], ref).max() < REL_EXACT
    z = material_curves(card("Tstar", **c), curves,
                        name="Ts").csv("zeroShearViscosity")
    assert np.all(z["eta0"] == 1e300)


def test_default_is_the_old_form_with_a_warning(material_curves):
    """No pressureShift: the old form (A2 constant), echoed as a default,
    and a warning when D3 > 0 naming the entry to add."""
    run = material_curves(card(), CURVES % 50e6, name="default")
    assert "pressureShift  Tstar (default)" in run.log
    assert "without pressureShift" in run.log
    assert "pressureShift TstarAndA2" in run.log
    ref = crossWLF_eta0(T_TEST, 50e6, CWLF["D1"], CWLF["D2"], CWLF["D3"],
                        CWLF["A1"], CWLF["A2"], "Tstar")
    assert rel(eta0_at(run, T_TEST), ref) < REL_EXACT
    # D3 = 0: both forms agree, no warning
    run = material_curves(card(D3=0.0), CURVES % 50e6, name="D3zero")
    assert "pressureShift  Tstar (default)" in run.log
    assert "without pressureShift" not in run.log


def test_bad_pressure_shift(material_curves):
    run = material_curves(card("A2only"), expect_fail=True)
    assert_fatal_io(run, "pressureShift")
    assert "A2only" in run.log
    assert "TstarAndA2" in run.log
