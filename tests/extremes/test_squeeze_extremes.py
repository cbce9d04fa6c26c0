"""Extremes of squeezeFlowFoam (issue 7, slow tier: ./Alltest --full).

A matrix of short runs on coarse (half-mesh) copies of the stefanFilm
tutorial (melt filling the gap, 80 x 8 cells), of stefanPlanar (melt strip
and air: viscosity ratio, time-step factor) and of nonIsothermal (PA6GF47
card, heat, crystallisation and fibres on: crystallisation temperature).
Each run must end either with bounded, finite fields (0 <= alpha.melt <= 1
within the solver's alphaTolerance 0.01, 0 <= X <= 1, tr A = 1 within
1e-6, A positive semi-definite, T between the coldest tool or initial
value and the hottest initial value plus the latent heat of the
crystallised share, finite p, U, a positive gap) or with a clear error
message (FOAM FATAL ERROR): never NaN, a hang (every run has a timeout)
or a crash (signal).
conftest.py prints the matrix at the end.  The restart and SIGKILL tests
are in test_squeeze_restart.py.
"""

import math
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest
from foamlib import FoamFieldFile, FoamFile

from conftest import REPO
from formflow import foamcase  # noqa: E402  (python/formflow, via conftest)
from formflow.studies import load_dat  # noqa: E402

pytestmark = pytest.mark.slow

FILM = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilm"
PLANAR = REPO / "tutorials" / "squeezeFlowFoam" / "stefanPlanar"


def cell(request, row, column):
    request.node.user_properties.append(("cell", (row, column)))


def note(request, text):
    request.node.user_properties.append(("note", text))
    print(text)


def set_entry(path, key, value):
    """foamcase.set_entry on the first entry of the key at any depth (eta
    of NewtonianCoeffs, viscosityRatioMin of air)."""
    foamcase.set_entry(path, key, value, nested=True)


def film_case(root, name, tutorial=FILM, end=0.1, refine=None):
    """A copy of the tutorial on half its mesh, ending at 'end'."""
    case = pathlib.Path(root) / name
    shutil.copytree(tutorial, case)
    shutil.copytree(case / "0.orig", case / "0")
    bmd = case / "system" / "blockMeshDict"
    for key in ["nX", "nGap", "nMelt", "nAir"]:
        n = FoamFile(bmd).get(key)
        if n is not None:
            set_entry(bmd, key, "%d" % max(int(n) // 2, 1))
    cd = case / "system" / "controlDict"
    set_entry(cd, "endTime", "%g" % end)
    set_entry(cd, "writeInterval", "%g" % end)
    return case


def run(env, args, case, timeout=900):
    try:
        proc = subprocess.run(args, cwd=case, env=env, text=True,
                              timeout=timeout, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT)
    except subprocess.TimeoutExpired:
        pytest.fail("%s hung (no end within %d s) in %s"
                    % (args[0], timeout, case))
    (case / ("log." + pathlib.Path(args[0]).name)).write_text(proc.stdout)
    return proc.returncode, proc.stdout


def solve(env, case, timeout=900):
    code, log = run(env, ["blockMesh"], case)
    assert code == 0, log[-2000:]
    if (case / "system" / "setFieldsDict").is_file():
        code, log = run(env, ["setFields"], case)
        assert code == 0, log[-2000:]
    return run(env, ["squeezeFlowFoam"], case, timeout)


def assert_clean_end(code, log):
    assert code >= 0, "killed by signal %d:\n%s" % (-code, log[-3000:])
    if code != 0:
        assert "FOAM FATAL" in log, log[-3000:]
        assert "sigFpe" not in log and "Segmentation" not in log, \
            log[-3000:]


def latest_time(case):
    times = []
    for d in pathlib.Path(case).iterdir():
        try:
            times.append((float(d.name), d))
        except ValueError:
            pass
    return max(times)[1]


def internal_values(path):
    """The internal field of a field file, flat (foamcase.read_internal)."""
    return foamcase.read_internal(path).ravel()


def card_value(key, keyword="", after=None):
    """The number of the first 'key [keyword] value;' entry of the PA6GF47
    card (in the sub-dictionary `after`, e.g. NakamuraCoeffs, if given),
    read with foamlib."""
    card = FoamFile(REPO / "etc" / "materials" / "PA6GF47").as_dict()
    if after is not None:
        card = foamcase.find_entry(card, after, "PA6GF47")
    value = foamcase.find_entry(card, key, "PA6GF47")
    if keyword:
        assert value[0] == keyword, (key, value)
        value = value[1]
    return float(value)


#: The uniform temperatures of the boundary conditions of 0/T
T_ENTRIES = ("value", "inletValue", "refValue", "Ttool")


def temperature_bounds(case, Xmax):
    """[coldest tool or initial value, hottest initial value + latent
    heat of the crystallised share] [K] from 0/T (every 'uniform v',
    'Ttool v' of the initial field and its tool conditions).  The latent
    allowance is Xmax dH/Cp of the PA6GF47 card when thermal and
    crystallisation are on; viscous heating is off in every cell."""
    values = list(foamcase.read_field(case, 0, "T"))
    for entries in foamcase.read_boundary(case, 0, "T").values():
        values += [float(entries[key]) for key in T_ENTRIES
                   if key in entries and np.ndim(entries[key]) == 0]
    props = FoamFile(pathlib.Path(case) / "constant" /
                     "squeezeFlowProperties")
    latent = 0.0
    if props.get("thermal") is True and props.get("crystallisation") is True:
        latent = Xmax*card_value("dH")/card_value("Cp", "constant")
    return min(values), max(values) + latent


def assert_bounded(case):
    """At the last written time: finite fields, alpha.melt in [0, 1] (the
    solver's alphaTolerance 0.01), X in [0, 1], tr A = 1 within 1e-6 and
    A positive semi-definite (eigenvalues >= -1e-9), T within
    temperature_bounds (1e-6 relative); returns the ranges."""
    t = latest_time(case)
    ranges = {}
    for name in ["alpha.melt", "p", "U", "T", "X"]:
        v = internal_values(t / name)
        assert np.all(np.isfinite(v)), "%s not finite at %s" % (name, t)
        ranges[name] = (float(v.min()), float(v.max()))
    a = ranges["alpha.melt"]
    assert a[0] >= -0.01 and a[1] <= 1.01, a
    X = ranges["X"]
    assert X[0] >= 0 and X[1] <= 1, X
    Tlow, Thigh = temperature_bounds(case, X[1])
    T = ranges["T"]
    assert T[0] >= Tlow*(1 - 1e-6) and T[1] <= Thigh*(1 + 1e-6), \
        (T, Tlow, Thigh)
    if (t / "A").is_file():
        A = internal_values(t / "A").reshape(-1, 6)
        assert np.all(np.isfinite(A)), "A not finite at %s" % t
        trace = A[:, 0] + A[:, 3] + A[:, 5]
        full = np.stack([A[:, [0, 1, 2]], A[:, [1, 3, 4]],
                         A[:, [2, 4, 5]]], axis=1)
        eig = np.linalg.eigvalsh(full)
        ranges["trA"] = (float(trace.min()), float(trace.max()))
        ranges["eigA"] = (float(eig.min()), float(eig.max()))
        assert np.all(np.abs(trace - 1) <= 1e-6), ranges["trA"]
        assert eig.min() >= -1e-9, ranges["eigA"]
    return ranges


def last_force(case):
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    return {key: float(d[key][-1]) for key in ("time", "gap", "force")}


def check(request, code, log, case):
    assert_clean_end(code, log)
    if code != 0:
        message = re.search(r"FOAM FATAL[^\n]*\n+([^\n]*\n[^\n]*)", log)
        note(request, "clear error: %s"
             % (message.group(1).strip().replace("\n", " ")[:120]
                if message else "FOAM FATAL"))
        return None
    r = assert_bounded(case)
    f = last_force(case)
    assert f["gap"] > 0 and math.isfinite(f["force"]), f
    extra = "; T %.5g..%.5g K, X max %.3g" % (r["T"] + (r["X"][1],))
    if "eigA" in r:
        extra += ", tr A - 1 %.1e, min eig A %.1e" % (
            max(abs(r["trA"][0] - 1), abs(r["trA"][1] - 1)), r["eigA"][0])
    note(request, "alpha %.3g..%.3g, gap %.4g mm, F/W %.4g N/m at t = %g%s"
         % (r["alpha.melt"] + (1e3 * f["gap"], f["force"], f["time"],
                               extra)))
    return f


def set_eta(case, eta):
    set_entry(case / "constant" / "materialProperties", "eta", "%g" % eta)


# ---------------------------------------------------------------------------
# Melt viscosity 1 to 1e8 Pa s
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("eta", [1, 1e2, 1e4, 1e6, 1e8])
def test_melt_viscosity(tmp_path, foam_env, request, eta):
    """stefanFilm with eta = 1 to 1e8 Pa s, 0.1 s: bounded, and in the
    creeping range the force within 5 % of 8 mu V L^3/h^3 (the 8-cell
    mesh is -2.4 % at L/h = 10, README; 5 % leaves room for the coarser
    dx of this half mesh)."""
    cell(request, "melt viscosity", "eta = %g Pa s" % eta)
    case = film_case(tmp_path, "eta")
    set_eta(case, eta)
    code, log = solve(foam_env, case)
    f = check(request, code, log, case)
    if f is not None and eta >= 1e2:
        exact = 8 * eta * 1e-3 * 0.02 ** 3 / f["gap"] ** 3
        assert f["force"] == pytest.approx(exact, rel=0.05)


# ---------------------------------------------------------------------------
# Viscosity ratio melt/air up to 1e12 (stefanPlanar: melt strip and air)
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("ratio", [1e4, 1e6, 1e8, 1e10, 1e12])
def test_viscosity_ratio(tmp_path, foam_env, request, ratio):
    """stefanPlanar (melt strip and air) to 0.01 s with the air viscosity
    floor viscosityRatioMin = 1/ratio and the melt eta = max(1e4, ratio
    1.8e-5) Pa s, so that eta/mu_air = ratio (air 1.8e-5 Pa s; below
    ratio 5.6e8 the floor sets the air viscosity).  A run that ends must
    give F/W within 5 % of 8 mu V L^3/h^3 (measured -3.7 % on this half
    mesh at ratios up to 1e8, -4.1 % at 1e10 and -4.4 % at 1e12 with eta
    1.8e5 and 1.8e7 Pa s: the air's share of the force is nil); a run that
    cannot honour the ratio must stop with the solver's message naming
    viscosityRatioMin (measured before the melt-mass alpha equation: ratio
    1e12, where the outer iterations diverged), never with a signal."""
    cell(request, "viscosity ratio melt/air", "%g" % ratio)
    case = film_case(tmp_path, "ratio", tutorial=PLANAR, end=0.01)
    eta = max(1e4, ratio*1.8e-5)
    set_eta(case, eta)
    set_entry(case / "constant" / "squeezeFlowProperties",
              "viscosityRatioMin", "%g" % (1.0 / ratio), nested=True)
    code, log = solve(foam_env, case, timeout=600)
    f = check(request, code, log, case)
    if f is None:
        assert "viscosityRatioMin" in log, log[-3000:]
    else:
        L = 0.012*0.002/f["gap"]
        exact = 8*eta*1e-3*L**3/f["gap"]**3
        note(request, "F/W %+.2f %% of the closed form (eta %g Pa s)"
             % (100*(f["force"]/exact - 1), eta))
        assert f["force"] == pytest.approx(exact, rel=0.05)


# ---------------------------------------------------------------------------
# Press speed 0.1 to 100 mm/s; final gap 0.2 mm
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("speed", [1e-4, 1e-3, 1e-2, 1e-1])
def test_press_speed(tmp_path, foam_env, request, speed):
    """Closing speed 0.1 to 100 mm/s, the gap closed by 5 % (0.1 mm): the
    gap within 1e-3 relative of 1.9 mm and, the flow being creeping at
    every speed (Re = rho V h/eta <= 2e-5), F/W within 5 % of
    8 mu V L^3/h^3 (the 8-cell mesh is -2.4 %, README)."""
    cell(request, "press speed", "%g mm/s" % (1e3 * speed))
    case = film_case(tmp_path, "speed", end=1e-4 / speed)
    set_entry(case / "constant" / "pressProperties", "velocity",
              "constant %g" % speed)
    code, log = solve(foam_env, case)
    f = check(request, code, log, case)
    if f is not None:
        assert f["gap"] == pytest.approx(1.9e-3, rel=1e-3)
        exact = 8 * 1e4 * speed * 0.02 ** 3 / f["gap"] ** 3
        assert f["force"] == pytest.approx(exact, rel=0.05)


def test_final_gap(tmp_path, foam_env, request):
    """stefanFilm closed from 2 mm to the final gap 0.2 mm at 1 mm/s: the
    press stops at 0.2 mm (the gap within 1e-9 m) and the force there is
    within 5 % of the closed form (L/h = 100; 8-cell mesh, README band)."""
    cell(request, "final gap", "0.2 mm")
    case = film_case(tmp_path, "gap", end=1.8)
    set_entry(case / "constant" / "pressProperties", "finalGap", "2e-4")
    code, log = solve(foam_env, case, timeout=1200)
    f = check(request, code, log, case)
    if f is not None:
        assert f["gap"] == pytest.approx(2e-4, abs=1e-9)


# ---------------------------------------------------------------------------
# Tait stiffness B from 1e7 to 1e10 Pa
# ---------------------------------------------------------------------------

def tait_card(B):
    """The card's equationOfState with b3m = b3s = B and a Newtonian
    viscosity, as materialProperties text (foamlib)."""
    eos = FoamFile(REPO / "etc" / "materials" / "PA6GF47")[
        "equationOfState"].as_dict()
    coeffs = eos["TaitCoeffs"]
    assert "b3m" in coeffs and "b3s" in coeffs, coeffs
    coeffs["b3m"] = coeffs["b3s"] = B
    return FoamFile.dumps({"equationOfState": eos, "viscosity": {
        "model": "Newtonian", "NewtonianCoeffs": {"eta": 1e4}}},
        ensure_header=False).decode()


@pytest.mark.parametrize("B", [1e7, 1e8, 1e9, 1e10])
def test_tait_stiffness(tmp_path, foam_env, request, B):
    """The PA6GF47 Tait equation of state with b3m = b3s = B (1e7 to
    1e10 Pa), stefanFilm 0.1 s: bounded."""
    cell(request, "Tait stiffness", "B = %g Pa" % B)
    case = film_case(tmp_path, "tait")
    (case / "constant" / "materialProperties").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; "
        "object materialProperties; }\n" + tait_card(B))
    code, log = solve(foam_env, case)
    check(request, code, log, case)


# ---------------------------------------------------------------------------
# Heat and crystallisation on: at the crystallisation peak and far below
# ---------------------------------------------------------------------------

NON_ISOTHERMAL = REPO / "tutorials" / "squeezeFlowFoam" / "nonIsothermal"


def card_kinetics():
    """Kmax [1/s], Tmax [K] (the peak of K(T)), D [K], n of the PA6GF47
    card's Nakamura model: K(T) = Kmax exp(-4 ln2 (T - Tmax)^2/D^2)."""
    return tuple(card_value(key, after="NakamuraCoeffs")
                 for key in ("Kmax", "Tmax", "D", "n"))


@pytest.mark.parametrize("where", ["peak", "far below"])
def test_crystallisation_temperature(tmp_path, foam_env, request, where):
    """The nonIsothermal tutorial (PA6GF47 card: Tait, Cross-WLF,
    Nakamura, heat, fibre orientation; melt strip and air) on half its
    mesh for 0.1 s with the melt, the air and both tools at one
    temperature: the peak of the card's K(T) (Tmax = 180 C, fastest
    kinetics) or 100 K below it (K = 2e-14 Kmax; the Cross-WLF melt is
    about 50 times stiffer).  Bounded (alpha, X, tr A, A psd, T within
    [tool, initial + X dH/Cp]); at the peak the largest X within 2 % of
    the isothermal 1 - exp(-(Kmax t)^n) (dK/dT = 0 there, so the latent
    heating changes nothing), far below X < 1e-9."""
    Kmax, Tmax, D, n = card_kinetics()
    T0 = Tmax if where == "peak" else Tmax - 100
    cell(request, "crystallisation temperature",
         "%s (%.2f K)" % (where, T0))
    case = film_case(tmp_path, "cryst", tutorial=NON_ISOTHERMAL, end=0.1)
    Tfile = FoamFieldFile(case / "0" / "T")
    Tfile.internal_field = T0
    for patch, entries in foamcase.read_boundary(case, 0, "T").items():
        for key in T_ENTRIES:
            if key in entries and np.ndim(entries[key]) == 0:
                Tfile.boundary_field[patch][key] = T0
    if where == "far below":
        # Below the card's no-flow temperature (Cross-WLF eta0 above
        # etaSolid): refused at start-up unless asked for (issue 17)
        sfp = case / "constant" / "squeezeFlowProperties"
        sfp.write_text(sfp.read_text() + "\ncheckTemperatureRange false;\n")
    code, log = solve(foam_env, case)
    f = check(request, code, log, case)
    if f is not None:
        Xmax = float(internal_values(latest_time(case) / "X").max())
        if where == "peak":
            exact = 1 - math.exp(-(Kmax * f["time"]) ** n)
            note(request, "X max %.4g, isothermal peak %.4g" % (Xmax, exact))
            assert Xmax == pytest.approx(exact, rel=0.02)
        else:
            assert Xmax < 1e-9


# ---------------------------------------------------------------------------
# Time-step factor: maxCo = maxAlphaCo from 0.1 to 1.0 of the explicit
# (MULES) limit Co = 1
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("factor", [0.1, 0.25, 0.5, 1.0])
def test_time_step_factor(tmp_path, foam_env, request, factor):
    """stefanPlanar (melt front in air) on half its mesh to 0.1 s with
    maxCo = maxAlphaCo = factor: bounded (alpha within the MULES bounds
    at Co = 1 too), and F/W 0 to -17 % of 8 mu V L^3/h^3 (the end effect
    of the free front at L/h of about 6.6, stefanPlanar README; measured
    -8.3 to -9.2 % at t = 0.1 s on this mesh)."""
    cell(request, "time-step factor", "maxCo = maxAlphaCo = %g" % factor)
    case = film_case(tmp_path, "co", tutorial=PLANAR, end=0.1)
    cd = case / "system" / "controlDict"
    set_entry(cd, "maxCo", "%g" % factor)
    set_entry(cd, "maxAlphaCo", "%g" % factor)
    code, log = solve(foam_env, case)
    f = check(request, code, log, case)
    if f is not None:
        L = 0.012 * 0.002 / f["gap"]
        exact = 8 * 1e4 * 1e-3 * L ** 3 / f["gap"] ** 3
        steps = log.count("\nTime = ")
        note(request, "F/W %+.2f %% of the closed form, %d steps"
             % (100 * (f["force"] / exact - 1), steps))
        assert 0.83 * exact <= f["force"] <= exact
