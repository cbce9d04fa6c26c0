"""Extremes of membraneFormingFoam (issue 7, slow tier: ./Alltest --full).

A matrix of short runs; each must end either with bounded, finite fields
(h > 0, finite positions and fields, T between the coldest boundary
temperature and the hottest initial value plus the latent heat,
0 <= X <= 1) or with a clear error message: never NaN, a hang (every run
has a timeout) or a crash.  conftest.py prints the matrix at the end.
"""

import re

import numpy as np
import pytest
from foamlib import FoamFile

from .membraneCases import (
    H0, assert_clean_end, cell, field_ranges, mesh, note, read_monitor,
    set_entry, solve, square_case, tutorial_case)
from formflow.membraneReference import reference_pole_height, \
    reference_pressure_curve

pytestmark = pytest.mark.slow

NEO_HOOKEAN = (lambda text: text.replace("C10         1e5;",
                                         "C10         1.2e5;")
               .replace("C01         2e4;", "C01         0;"))


def assert_bounded(case, h0=H0):
    r = field_ranges(case)
    assert r["h"][0] > 0, r["h"]
    assert r["h"][1] <= h0 * (1 + 1e-9), r["h"]
    return r


# ---------------------------------------------------------------------------
# Sheet stretch ratios up to 10
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("stretch", [2, 5, 10])
def test_stretch_ratio(tmp_path, foam_env, request, stretch):
    """Equibiaxial clamp stretch of a square patch to 'stretch': finite
    fields, h = h0/stretch^2 (incompressible, uniform state) within 1e-6
    relative (rounding of the converged static state)."""
    cell(request, "sheet stretch ratio (equibiaxial)", "lambda = %g"
         % stretch)
    case = square_case(
        tmp_path, "stretch",
        "clampedStretch table ((0 1) (0.2 %g) (0.4 %g));\n"
        "damping 300;\n" % (stretch, stretch), end=0.4, write=0.2)
    mesh(foam_env, case)
    code, log = solve(foam_env, case, timeout=600)
    assert_clean_end(code, log)
    assert code == 0, log[-3000:]
    r = assert_bounded(case)
    href = H0 / stretch**2
    note(request, "h %.6g..%.6g, closed form %.6g"
         % (r["h"][0], r["h"][1], href))
    assert r["h"][0] == pytest.approx(href, rel=1e-6)
    assert r["h"][1] == pytest.approx(href, rel=1e-6)


# ---------------------------------------------------------------------------
# Pressure ramp 10x faster than the tutorial
# ---------------------------------------------------------------------------

def test_fast_ramp(tmp_path, foam_env, request):
    """The tutorial's ramp to 7 kPa in 0.1 s instead of 1 s, held 0.2 s:
    finite, bounded, and after the hold the pole height within 2% of the
    static reference (the tutorial's own band; damping 300 1/s settles
    the overshoot in a few 10 ms)."""
    cell(request, "pressure ramp", "10x faster (7 kPa in 0.1 s)")
    case = tutorial_case(tmp_path, "fast",
                         "pressure table ((0 0) (0.1 7000) (0.3 7000));",
                         end=0.3)
    set_entry(case / "system" / "controlDict", "writeInterval", 0.1)
    mesh(foam_env, case)
    code, log = solve(foam_env, case, timeout=600)
    assert_clean_end(code, log)
    assert code == 0
    # monotone Mooney-Rivlin curve: no snap-through to report
    assert "Snap-through" not in log
    assert_bounded(case)
    mon = read_monitor(case)
    err = mon["maxDisplacement"][-1] / reference_pole_height(7000) - 1
    note(request, "pole height error after the hold %.3g%%" % (100 * err))
    assert abs(err) < 0.02


# ---------------------------------------------------------------------------
# Past the pressure maximum: pressure control snaps through, volume
# control traces the maximum
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def neo_hookean_maximum():
    """Pressure maximum of the clamped neo-Hookean disc (C10 = 0.12 MPa)
    and the reference p(H) curve past it."""
    H, P = reference_pressure_curve(1.2e5, 0.0, np.linspace(1.02, 3.2, 24))
    return H, P


def test_snap_through_pressure_control(tmp_path, foam_env, request,
                                       neo_hookean_maximum):
    """Neo-Hookean disc, pressure ramped to 1.22 x its maximum (9.0 kPa):
    the solver must warn 'Snap-through under pressure control at time ...'
    once the pressure has passed the maximum, and end cleanly (here the
    sheet bursts: a clear error naming the collapsed element)."""
    cell(request, "past the pressure maximum", "pressure control")
    H, P = neo_hookean_maximum
    pmax = P.max()
    case = tutorial_case(tmp_path, "snap",
                         "pressure table ((0 0) (1 11000));",
                         card=NEO_HOOKEAN, end=1.0)
    mesh(foam_env, case)
    code, log = solve(foam_env, case, timeout=600)
    assert_clean_end(code, log)
    m = re.search(r"Snap-through under pressure control at time (\S+) s:"
                  r".* at pressure (\S+) Pa", log)
    assert m, log[-3000:]
    tSnap, pSnap = float(m.group(1)), float(m.group(2))
    note(request, "snap-through reported at t = %g s, p = %.4g Pa "
         "(reference maximum %.4g Pa)%s"
         % (tSnap, pSnap, pmax, "; then: " + (
             "burst (clear error)" if code else "ran to the end")))
    # after the maximum (the coarse mesh's maximum is +2% above the
    # reference, test_volume_control_past_maximum; the dynamic lag of the
    # damped ramp adds a few %): between 1.0 and 1.1 x the reference
    assert pmax <= pSnap < 1.1 * pmax
    # every written time is finite and bounded
    for d in [t.name for t in sorted(case.iterdir())
              if re.fullmatch(r"[0-9.]+", t.name)]:
        assert field_ranges(case, d)["h"][0] > 0


def test_volume_control_traces_maximum(tmp_path, foam_env, request,
                                       neo_hookean_maximum):
    """Same disc under volume control to 4 litres, twice as fast as the
    issue-4 test: the pressure passes its maximum and falls, no
    snap-through warning, the maximum within 3% of the reference (the
    issue-4 band on this mesh)."""
    cell(request, "past the pressure maximum", "volume control")
    H, P = neo_hookean_maximum
    case = tutorial_case(
        tmp_path, "volume",
        "volume table ((0 0) (1 0.004) (1.1 0.004));", card=NEO_HOOKEAN,
        end=1.1)
    set_entry(case / "system" / "controlDict", "writeInterval", 0.1)
    mesh(foam_env, case)
    code, log = solve(foam_env, case, timeout=600)
    assert_clean_end(code, log)
    assert code == 0
    assert "Snap-through" not in log
    assert_bounded(case)
    mon = read_monitor(case)
    p = mon["pressure"]
    imax = int(np.argmax(p))
    note(request, "max pressure %.4g Pa (reference %.4g), final %.4g"
         % (p[imax], P.max(), p[-1]))
    assert imax < 0.9 * len(p) and p[-1] < 0.98 * p[imax]
    assert p[imax] == pytest.approx(P.max(), rel=0.03)


# ---------------------------------------------------------------------------
# Time-step factors 0.1 to 1.0 of the stable limit
# ---------------------------------------------------------------------------

FACTORS = [0.1, 0.25, 0.5, 1.0]
_RUNS = {}


@pytest.mark.parametrize("factor", FACTORS)
def test_time_step_factor(tmp_path, foam_env, request, factor):
    """The tutorial with the 10x faster ramp at deltaTFactor 0.1 to 1.0
    (the default 0.9 keeps a margin of about 2 to the divergence): stable,
    the steps scale as 1/factor (within 2%: the write-time adjustment),
    and the pole heights agree at the end of the ramp (t = 0.1 s, still
    moving: 0.2%, the central-difference step error is O(dt^2) and far
    below the mesh error of 0.6%) and after the hold (static: 1e-6)."""
    cell(request, "time-step factor (deltaTFactor)", "%g" % factor)
    case = tutorial_case(tmp_path, "dt",
                         "pressure table ((0 0) (0.1 7000) (0.3 7000));",
                         end=0.3)
    props = case / "constant" / "membraneProperties"
    set_entry(props, "deltaTFactor", factor)
    FoamFile(case / "system" / "controlDict")[
        "functions", "membrane", "writeInterval"] = 1
    set_entry(case / "system" / "controlDict", "writeInterval", 0.3)
    mesh(foam_env, case)
    code, log = solve(foam_env, case, timeout=900)
    assert_clean_end(code, log)
    assert code == 0
    assert_bounded(case)
    mon = read_monitor(case)
    steps = int(re.search(r"(?m)^(\d+) steps, ", log).group(1))
    Hramp = float(np.interp(0.1, mon["time"], mon["maxDisplacement"]))
    _RUNS[factor] = (steps, Hramp, mon["maxDisplacement"][-1])
    note(request, "%d steps, pole height %.8g m at 0.1 s, %.8g m at 0.3 s"
         % _RUNS[factor])
    if len(_RUNS) > 1:
        ramp = [r[1] for r in _RUNS.values()]
        hold = [r[2] for r in _RUNS.values()]
        spread = (max(ramp) / min(ramp) - 1, max(hold) / min(hold) - 1)
        note(request, "spread so far %.3g (ramp), %.3g (hold)" % spread)
        assert spread[0] < 2e-3 and spread[1] < 1e-6
        work = [r[0] * f for f, r in _RUNS.items()]
        assert max(work) / min(work) < 1.02


# ---------------------------------------------------------------------------
# Temperatures at the crystallisation peak and far below, heat and
# crystallisation on
# ---------------------------------------------------------------------------

KMAX, N_AVRAMI, TMAX, CP, DH = 0.5, 2.5, 453.15, 1200.0, 2.35e4
TAIR = 293.15
CRYST_CARD = (
    "thermal { Cp constant %g; kappa constant 0.4; "
    "kappaThickness constant 0.35; emissivity 0.9; }\n"
    "crystallisation { model Nakamura; NakamuraCoeffs { n %g; dH %g; "
    "Kmax %g; Tmax %g; D 30; } }\n" % (CP, N_AVRAMI, DH, KMAX, TMAX))


@pytest.mark.parametrize("T0", [TMAX, 300.0, 200.0])
def test_crystallisation_temperatures(tmp_path, foam_env, request, T0):
    """A pressurised square sheet at T0 (the peak of the Ziabicki rate,
    and far below it), cooling by convection and radiation to 20 C, with
    the latent heat on: 0 <= X <= 1, h > 0 and T between the coldest and
    the hottest of T0 and Tair, plus the latent heat dH/Cp (X <= 1)."""
    cell(request, "temperature, heat + crystallisation",
         "T0 = %g K" % T0)
    case = square_case(
        tmp_path, "cryst",
        "pressure constant 500;\ndamping 300;\n"
        "heat { nLayers 5; deltaT 1e-3; hConvection 20; Tair %g; "
        "radiation true; crystallisation true; }\n" % TAIR,
        card=CRYST_CARD, end=4, write=1,
        fields={"T": ("[0 0 0 1 0 0 0]", T0)})
    mesh(foam_env, case)
    code, log = solve(foam_env, case, timeout=600)
    assert_clean_end(code, log)
    assert code == 0
    assert "Selecting crystallisation model Nakamura" in log
    r = assert_bounded(case)
    X, T = r["X"], r["T"]
    note(request, "X %.3g..%.3g, T %.5g..%.5g K" % (X + T))
    assert 0 <= X[0] and X[1] <= 1
    for name in ["T", "Tplus", "Tminus"]:
        lo, hi = r[name]
        assert min(T0, TAIR) - 1e-9 <= lo, (name, r)
        assert hi <= max(T0, TAIR) + DH / CP + 1e-9, (name, r)
    if T0 == TMAX:
        # the fastest kinetics: well crystallised after 4 s (X(2 s) of the
        # isothermal sheet is 1 - exp(-1) = 0.63)
        assert X[0] > 0.5
    else:
        # far below the peak: K(300 K) = Kmax exp(-4 ln2 (153/30)^2)
        # ~ 1e-32 1/s, nothing crystallises
        assert X[1] < 1e-6
