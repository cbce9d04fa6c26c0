"""Verification of membraneFormingFoam (issue 4).

- Free inflation of a clamped circular Mooney-Rivlin membrane (tutorial
  membraneFormingFoam/inflationVerification): pole height vs pressure against an
  axisymmetric reference computed here, independently of the solver, by
  shooting on the axisymmetric membrane equilibrium equations (scipy).
- Volume of sheet material (sum of deformed face area x thickness, computed
  here from the written points and h) conserved.
- Energy balance W_ext = U + K + D from membrane.dat.
- Uniform equibiaxial stretch of a square patch (edge stretched by
  clampedStretch) against the closed-form equibiaxial stress of each
  hyperelastic law.
- Contact with a flat rigid plate (perfectStick, Coulomb, frictionless).
- Bad input stops with a message naming the entry.
"""

import pathlib
import re
import shutil
import sys

import numpy as np
import pytest
from foamlib import FoamFieldFile, FoamFile
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq

from conftest import REPO, run_app, write_foam_dict
from formflow.foamcase import get_entry, set_entry  # noqa: E402  (python/formflow, via conftest)
from formflow.studies import load_dat  # noqa: E402
# Mesh lists and area fields through foamlib (foamcase): read_points(path)
# (n, 3), read_faces(path) label lists, read_labels(path) labels,
# read_area_scalar(path, n) the internal field (a uniform one repeated n
# times)
from formflow.foamcase import read_internal  # noqa: E402
from formflow.foamcase import (  # noqa: E402
    read_internal as read_area_scalar, read_list as read_faces,
    read_list as read_labels, read_list as read_points)

from formflow.membraneReference import (  # noqa: E402
    C01, C10, H0, RADIUS, axisymmetric_shot, mr_tension,
    reference_pole_height, reference_pressure_curve)

TUTORIAL = REPO / "tutorials" / "membraneFormingFoam" / "inflationVerification"

# Tutorial data (constant/materialProperties, system/blockMeshDict):
# C10, C01 [Pa], H0, RADIUS [m] from membraneReference


# ---------------------------------------------------------------------------
# Helpers: cases and OpenFOAM ascii files
# ---------------------------------------------------------------------------

def copy_tutorial(tmp_path, name="case"):
    case = tmp_path / name
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    return case



def mesh_and_run(env, case, expect_fail=False):
    run_app(env, ["blockMesh"], case)
    run_app(env, ["makeFaMesh"], case)
    proc = run_app(env, ["membraneFormingFoam"], case,
                   check=not expect_fail, timeout=1200)
    if expect_fail:
        assert proc.returncode != 0, proc.stdout[-3000:]
    return proc.stdout


def read_monitor(case):
    return load_dat(case / "postProcessing" / "membrane" / "0"
                    / "membrane.dat")


def energy_balance_error(mon, final=False):
    """The largest |W_ext + W_contact - (U + K + D)| of a run's monitor,
    relative to the largest |W_ext + W_contact| (final: to its last value)."""
    W = mon["externalWork"] + mon["contactWork"]
    balance = (mon["internalEnergy"] + mon["kineticEnergy"]
               + mon["dissipatedEnergy"])
    scale = W[-1] if final else np.max(np.abs(W))
    return np.max(np.abs(W - balance)) / scale


def polygon_area(p):
    """Area of a (possibly non-planar) polygon: magnitude of the vector
    area about its centroid."""
    c = p.mean(axis=0)
    a = np.zeros(3)
    for i in range(len(p)):
        a += np.cross(p[i] - c, p[(i + 1) % len(p)] - c)
    return 0.5 * np.linalg.norm(a)


def sheet_volume(case, time):
    """Sum of face area x thickness on the faMesh at a written time."""
    faces = read_faces(case / "constant" / "polyMesh" / "faces")
    labels = read_labels(case / "constant" / "faMesh" / "faceLabels")
    pdir = case / time / "polyMesh" / "points"
    points = read_points(pdir if pdir.exists()
                         else case / "constant" / "polyMesh" / "points")
    h = read_area_scalar(case / time / "h", len(labels))
    areas = np.array([polygon_area(points[faces[f]]) for f in labels])
    return float(np.sum(areas * h))


def last_time(case):
    times = [d.name for d in case.iterdir()
             if d.is_dir() and re.fullmatch(r"[0-9.eE+-]+", d.name)
             and d.name != "0"]
    return max(times, key=float)


# ---------------------------------------------------------------------------
# Independent axisymmetric reference (shooting)
# ---------------------------------------------------------------------------

# mr_tension, axisymmetric_shot, reference_pole_height and
# reference_pressure_curve: python/formflow/membraneReference.py, shared with
# the speed-accuracy study and the extremes tests.


def test_reference_global_equilibrium():
    """The reference itself: the vertical resultant of the rim tension
    balances the pressure on the projected area, 2 pi a T1 sin(phi) =
    p pi a^2 (an exact integral of the equilibrium equations, which the
    shooting does not impose), to the integration tolerance (1e-6)."""
    for p in [500.0, 4000.0]:
        H = reference_pole_height(p)
        assert H > 0
        miss = lambda l0: axisymmetric_shot(l0, p)[0] / RADIUS - 1
        grid = np.linspace(1.0001, 2.5, 50)
        vals = [miss(l) for l in grid]
        i = next(k for k in range(49) if vals[k] * vals[k + 1] < 0)
        l0 = brentq(miss, grid[i], grid[i + 1], xtol=1e-13)
        r, l1, phi, z = axisymmetric_shot(l0, p)
        T1 = mr_tension(l1, r / RADIUS)
        assert 2 * np.pi * RADIUS * T1 * np.sin(phi) == pytest.approx(
            p * np.pi * RADIUS**2, rel=1e-6)


# ---------------------------------------------------------------------------
# Free inflation
# ---------------------------------------------------------------------------

def test_reference_dead_load_equilibrium():
    """The dead-load reference: the rim tension carries the whole weight,
    2 pi a T1 sin(phi) = w pi a^2 (1e-6)."""
    w = 700.0
    r, l1, phi, z = reference_pole_height(0.0, w=w, full=True)
    T1 = mr_tension(l1, r / RADIUS)
    assert 2 * np.pi * RADIUS * T1 * np.sin(phi) == pytest.approx(
        w * np.pi * RADIUS**2, rel=1e-6)


def test_gravity_sag(tmp_path, foam_env):
    """The clamped disc sagging under its own weight (g raised to 300 m/s2
    for a large deflection): sag against the dead-load axisymmetric
    reference within 2%."""
    g = 300.0
    case = copy_tutorial(tmp_path)
    props = case / "constant" / "membraneProperties"
    del FoamFile(props)["pressure"]
    set_entry(props, "gravity", "(0 0 %g)" % -g)
    set_entry(case / "system" / "controlDict", "endTime", 0.6)
    log = mesh_and_run(foam_env, case)
    mon = read_monitor(case)
    assert mon["kineticEnergy"][-1] < 1e-6 * mon["internalEnergy"][-1]
    # downwards: the enclosed volume (along the +z normal) is negative
    assert mon["enclosedVolume"][-1] < 0
    Hsim = mon["maxDisplacement"][-1]
    Href = reference_pole_height(0.0, w=1200 * H0 * g)
    print("sag", Hsim, Href, Hsim / Href - 1)
    # 2%, as for the pressure case (measured -0.21%)
    assert Hsim == pytest.approx(Href, rel=0.02)


@pytest.fixture(scope="module")
def inflation(tmp_path_factory, foam_env):
    """The tutorial, default mesh."""
    case = copy_tutorial(tmp_path_factory.mktemp("inflation"))
    log = mesh_and_run(foam_env, case)
    return case, log, read_monitor(case)


def pole_height_errors(mon, pressures):
    """Relative errors of the simulated pole height (max displacement)
    against the reference, at pressures on the ramp and at the hold."""
    p, H = mon["pressure"], mon["maxDisplacement"]
    ramp = np.diff(p, prepend=0) > 0
    errors = {}
    for pk in pressures:
        Hs = np.interp(pk, p[ramp], H[ramp])
        errors[pk] = Hs / reference_pole_height(pk) - 1
    # the hold: the last line, at equilibrium
    errors["hold"] = H[-1] / reference_pole_height(p[-1]) - 1
    return errors


def test_inflation_pole_height(inflation):
    case, log, mon = inflation
    assert "Selecting hyperelastic model MooneyRivlin" in log
    errors = pole_height_errors(mon, [1000, 3000, 5000])
    print("pole height errors:", errors)
    # issue 4: within 2% on the default mesh (measured -0.6% to -0.8%:
    # the polygonal rim and the constant-strain triangles)
    for pk, e in errors.items():
        assert abs(e) < 0.02, (pk, e)


def test_inflation_sheet_volume(inflation):
    case, log, mon = inflation
    V0 = sheet_volume(case, "0")
    V1 = sheet_volume(case, last_time(case))
    print("sheet volume", V0, V1, V1 / V0 - 1)
    # issue 4: volume of sheet material conserved within 0.5%
    assert V1 == pytest.approx(V0, rel=0.005)
    # the bubble has thinned: the check is not vacuous
    assert mon["minH"][-1] < 0.8 * H0


def test_inflation_pictures(inflation):
    """Issue 12: the Allrun's pictures on this run: the pole height against
    the shooting reference and the energy balance."""
    from conftest import plot_tutorial
    case, log, mon = inflation
    plot_tutorial(None, "inflation", case)
    plot_tutorial(None, "energy", case)


def test_inflation_energy_balance(inflation):
    case, log, mon = inflation
    err = energy_balance_error(mon, final=True)
    print("energy balance error", err)
    W = mon["externalWork"]
    # issue 4: W_ext = U + K + D within 2% (of the final work)
    assert err < 0.02
    # damping dissipated a share (measured 2.1%) far above the balance
    # error: the balance checks the dissipation term too
    assert mon["dissipatedEnergy"][-1] > 0.01 * W[-1]


def test_energy_balance_dynamic(tmp_path, foam_env):
    """Sudden pressure, no damping: the bubble oscillates, kinetic and
    strain energy exchange, and W_ext = U + K within 2% (issue 4)."""
    case = copy_tutorial(tmp_path)
    props = case / "constant" / "membraneProperties"
    set_entry(props, "damping", 0)
    set_entry(props, "quasiStatic", "false")
    set_entry(props, "pressure", "constant 3000")
    set_entry(case / "system" / "controlDict", "endTime", 0.05)
    set_entry(case / "system" / "controlDict", "writeInterval", 0.05)
    mesh_and_run(foam_env, case)
    mon = read_monitor(case)
    W = mon["externalWork"]
    balance = mon["internalEnergy"] + mon["kineticEnergy"]
    err = np.max(np.abs(W - balance)) / W.max()
    print("dynamic energy balance error", err,
          "max K/W", np.max(mon["kineticEnergy"] / np.maximum(W, 1e-30)))
    assert err < 0.02
    assert np.max(mon["kineticEnergy"]) > 0.2 * W.max()
    assert mon["dissipatedEnergy"][-1] == 0


def test_quasi_static_warning(tmp_path, foam_env, inflation):
    """The quasi-static check: silent on the damped tutorial ramp (the
    start-up from rest, where E_int = 0, is not an excursion), and it warns
    on a sudden undamped pressure declared quasiStatic (issue 4: warn when
    E_kin > 5% of E_int, with the time and the ratio)."""
    _, log, _ = inflation
    assert "Run declared quasiStatic" not in log
    case = copy_tutorial(tmp_path)
    props = case / "constant" / "membraneProperties"
    set_entry(props, "damping", 0)
    set_entry(props, "pressure", "constant 3000")
    set_entry(case / "system" / "controlDict", "endTime", 0.05)
    set_entry(case / "system" / "controlDict", "writeInterval", 0.05)
    dynamic = mesh_and_run(foam_env, case)
    m = re.search(r"Run declared quasiStatic, but at time (\S+) s the kinetic"
                  r" energy is (\S+) times", dynamic)
    assert m, dynamic[-3000:]
    assert float(m.group(2)) > 0.05


def test_inflation_quasi_static(inflation):
    case, log, mon = inflation
    # At the end of the hold the bubble is at rest
    assert mon["kineticEnergy"][-1] < 1e-6 * mon["internalEnergy"][-1]
    # the enclosed volume grows with the pressure along the ramp
    assert np.all(np.diff(mon["enclosedVolume"][mon["pressure"] < 6900])
                  > -1e-12)


def test_volume_control_past_maximum(tmp_path, foam_env):
    """Neo-Hookean disc inflated by volume control past its pressure
    maximum (where pressure control snaps through): the pressure rises,
    passes a maximum and falls, and follows the reference p(H) curve."""
    case = copy_tutorial(tmp_path)
    props = case / "constant" / "membraneProperties"
    del FoamFile(props)["pressure"]
    set_entry(props, "volume", "table ((0 0) (2 0.004) (2.2 0.004))",
              add=True)
    card = case / "constant" / "materialProperties"
    assert get_entry(card, "C10", nested=True) == 1e5
    assert get_entry(card, "C01", nested=True) == 2e4
    set_entry(card, "C10", "1.2e5", nested=True)
    set_entry(card, "C01", "0", nested=True)
    set_entry(case / "system" / "controlDict", "endTime", 2.2)
    log = mesh_and_run(foam_env, case)
    assert "Volume control" in log
    mon = read_monitor(case)
    p, H, V = mon["pressure"], mon["maxDisplacement"], mon["enclosedVolume"]
    # the volume follows its target (one-step control: to first order)
    t = mon["time"]
    target = np.interp(t, [0, 2, 2.2], [0, 0.004, 0.004])
    assert np.max(np.abs(V - target)) < 1e-3 * 0.004
    # a pressure maximum inside the run, then a fall of at least 2%
    imax = np.argmax(p)
    assert 0.3 * len(p) < imax < 0.9 * len(p)
    assert p[-1] < 0.98 * p[imax]
    Href, Pref = reference_pressure_curve(
        1.2e5, 0.0, np.linspace(1.02, 3.2, 24))
    pref = CubicSpline(Href, Pref)
    assert Href[-1] > H[-1]
    errs = {}
    for Hk in [0.05, 0.08, 0.11, H[-1]]:
        i = np.argmin(np.abs(H - Hk))
        errs[Hk] = p[i] / pref(H[i]) - 1
    print("volume control pressure errors", errs,
          "max p", p[imax], "reference max", Pref.max())
    # 3%: the coarse-mesh error grows with the pole stretch (measured
    # +1.3% to +2.1% up to H/a = 1.47, pole stretch about 2.6)
    for Hk, e in errs.items():
        assert abs(e) < 0.03, (Hk, e)
    assert p[imax] == pytest.approx(Pref.max(), rel=0.03)


def refined_errors(tmp_path, env, n, nr):
    case = copy_tutorial(tmp_path, "mesh%d" % n)
    set_entry(case / "system" / "blockMeshDict", "n", n)
    set_entry(case / "system" / "blockMeshDict", "nr", nr)
    mesh_and_run(env, case)
    return pole_height_errors(read_monitor(case), [3000, 5000])


def test_inflation_refinement(tmp_path, foam_env, inflation):
    """Error at the hold falls on one refinement (default tier)."""
    e1 = pole_height_errors(inflation[2], [3000, 5000])["hold"]
    e2 = refined_errors(tmp_path, foam_env, 16, 12)["hold"]
    print("hold errors", e1, e2)
    assert abs(e2) < abs(e1)
    assert abs(e2) < 0.01


@pytest.mark.slow
def test_inflation_refinement_study(tmp_path, foam_env, inflation):
    """Three meshes: the error falls on each refinement."""
    errs = [pole_height_errors(inflation[2], [3000, 5000])["hold"]]
    for n, nr in [(16, 12), (32, 24)]:
        errs.append(refined_errors(tmp_path, foam_env, n, nr)["hold"])
    print("hold errors on three meshes", errs)
    assert abs(errs[1]) < abs(errs[0])
    assert abs(errs[2]) < abs(errs[1])


# ---------------------------------------------------------------------------
# Square patch: equibiaxial stretch, contact, bad input
# ---------------------------------------------------------------------------

SQUARE_BLOCKMESH = """
convertToMeters 1;
L 0.1;
h0 0.002;
n 6;
vertices
(
    (0 0 0) ($L 0 0) ($L $L 0) (0 $L 0)
    (0 0 $h0) ($L 0 $h0) ($L $L $h0) (0 $L $h0)
);
blocks ( hex (0 1 2 3 4 5 6 7) ($n $n 1) simpleGrading (1 1 1) );
boundary
(
    sheet { type patch; faces ((4 5 6 7)); }
    back  { type patch; faces ((0 3 2 1)); }
    edges { type patch; faces ((0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7)); }
);
"""

FA_DEFINITION = """
polyMeshPatches 1(sheet);
boundary
{
    edges
    {
        type patch;
        ownerPolyPatch sheet;
        neighbourPolyPatch edges;
    }
}
"""

H_FIELD = """
dimensions [0 1 0 0 0 0 0];
internalField uniform %s;
boundaryField { edges { type zeroGradient; } }
"""

CONTROL = """
application membraneFormingFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime %s;
deltaT 1e-5; writeControl adjustableRunTime; writeInterval %s;
writeFormat ascii; writePrecision 12; timeFormat general; timePrecision 6;
runTimeModifiable false;
functions
{
    membrane
    {
        type membraneMonitor; libs ("libformFlowFunctionObjects.so");
        writeControl timeStep; writeInterval 1;
    }
}
"""

LAWS = {
    "MooneyRivlin": ("MooneyRivlinCoeffs { C10 1e5; C01 2e4; }",
                     lambda l: 2 * (l**2 - l**-4) * (1e5 + 2e4 * l**2)),
    "neoHookean": ("neoHookeanCoeffs { C10 1e5; }",
                   lambda l: 2 * (l**2 - l**-4) * 1e5),
    "Ogden": ("OgdenCoeffs { mu (3e5 -2e4 5e3); alpha (1.5 -2 4); }",
              lambda l: sum(m * (l**a - l**(-2 * a)) for m, a in
                            [(3e5, 1.5), (-2e4, -2), (5e3, 4)])),
}


def square_case(tmp_path, name, membrane, law="MooneyRivlin", h0=H0,
                end=0.3, write=0.1, tools=None, card="", rho=1200,
                fields=None):
    case = tmp_path / name
    for f in ["faSchemes", "faSolution", "fvSchemes", "fvSolution"]:
        (case / "system").mkdir(parents=True, exist_ok=True)
        shutil.copy(TUTORIAL / "system" / f, case / "system" / f)
    write_foam_dict(case / "system" / "controlDict", CONTROL % (end, write))
    write_foam_dict(case / "system" / "blockMeshDict",
                    SQUARE_BLOCKMESH.replace("h0 0.002;",
                                             "h0 %g;" % (h0 or H0)))
    write_foam_dict(case / "constant" / "faMesh" / "faMeshDefinition",
                    FA_DEFINITION)
    write_foam_dict(case / "0" / "h", H_FIELD % h0, name="h",
                    cls="areaScalarField")
    write_foam_dict(
        case / "constant" / "materialProperties",
        "equationOfState { model rhoConst; rhoConstCoeffs { rho %g; } }\n"
        "hyperelastic { model %s; %s }\n%s" % (rho, law, LAWS[law][0], card))
    for fname, text in (fields or {}).items():
        write_foam_dict(case / "0" / fname, text, name=fname,
                        cls="areaScalarField")
    write_foam_dict(case / "constant" / "membraneProperties",
                    "T 433.15;\n" + membrane)
    for fname, text in (tools or {}).items():
        p = case / "constant" / "triSurface" / fname
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return case


@pytest.mark.parametrize("law", sorted(LAWS))
def test_equibiaxial_square(tmp_path, foam_env, law):
    lam = 1.5
    case = square_case(
        tmp_path, law,
        "clampedPatches (edges);\n"
        "clampedStretch table ((0 1) (0.1 %g) (0.3 %g));\n"
        "damping 200;\n" % (lam, lam), law=law)
    log = mesh_and_run(foam_env, case)
    assert "Selecting hyperelastic model %s" % law in log
    t = last_time(case)
    n = 36
    s1 = read_area_scalar(case / t / "sigma1", n)
    s2 = read_area_scalar(case / t / "sigma2", n)
    h = read_area_scalar(case / t / "h", n)
    sigma = LAWS[law][1](lam)
    print(law, "sigma", s1.min(), s2.max(), sigma)
    # Uniform stretch of the edge and of the interior: the stresses equal
    # the closed form (REFERENCE.md) up to the residual motion of the
    # damped interior nodes; 0.1% covers it (measured below 1e-6)
    assert np.allclose(s1, sigma, rtol=1e-3)
    assert np.allclose(s2, sigma, rtol=1e-3)
    # incompressibility: h = h0/lam^2
    assert np.allclose(h, H0 / lam**2, rtol=1e-3)
    mon = read_monitor(case)
    # Energy: the work of the edge reactions equals the strain energy
    # V0 W(lam, lam) plus the damping loss, within 2% (issue 4)
    W = (mon["internalEnergy"] + mon["kineticEnergy"]
         + mon["dissipatedEnergy"])
    assert mon["externalWork"][-1] == pytest.approx(W[-1], rel=0.02)


def test_fibre_orientation_affine(tmp_path, foam_env):
    """Jeffery with lambda = 1 (and CI = 0, quadratic closure, exact for an
    aligned state): a fibre follows the sheet, p = F p0/|F p0| (REFERENCE
    .md).  Equibiaxial stretch l of a flat sheet, F = diag(l, l, l^-2),
    fibre at 45 degrees out of the plane: A = p p."""
    lam = 1.5
    card = ("fibreOrientation { model Jeffery; JefferyCoeffs { lambda 1; "
            "CI 0; closure quadratic; } }\n")
    case = square_case(
        tmp_path, "fibres",
        "clampedPatches (edges);\n"
        "clampedStretch table ((0 1) (0.1 %g) (0.3 %g));\n"
        "damping 200;\n"
        "fibreOrientation { deltaT 1e-4; A0 (0.5 0 0.5 0 0 0.5); }\n"
        % (lam, lam), card=card)
    log = mesh_and_run(foam_env, case)
    assert "Selecting fibreOrientation model Jeffery" in log
    assert "Selecting orientation closure quadratic" in log
    t = last_time(case)
    A = read_internal(case / t / "A", 36)         # xx xy xz yy yz zz
    p = np.array([lam, 0, lam**-2]) / np.sqrt(2)
    p /= np.linalg.norm(p)
    Aref = np.array([p[0]**2, 0, p[0] * p[2], 0, 0, p[2]**2])
    print("A", A.mean(axis=0), "reference", Aref)
    # the Cayley increments are exact for the face's F; RK4 and the
    # residual motion of the interior nodes leave 3e-7 (measured); 1e-5
    assert np.allclose(A, Aref, atol=1e-5)


CROSS_WLF = dict(n=0.3, tauStar=1.5e5, D1=3.7e13, D2=323.15, A1=26.0,
                 A2=51.6)


def cross_wlf(T, gammaDot, c=CROSS_WLF):
    """Cross-WLF viscosity (REFERENCE.md), D3 = 0, etaInf = 0."""
    eta0 = c["D1"] * np.exp(-c["A1"] * (T - c["D2"])
                            / (c["A2"] + T - c["D2"]))
    return eta0 / (1 + (eta0 * gammaDot / c["tauStar"])**(1 - c["n"]))


def viscous_stretch_case(tmp_path, name, model, extra="", card_extra="",
                         fields=None):
    """Square patch whose edge is stretched equibiaxially at the constant
    rate 1/s (lambda = exp(t), table of 101 points) for 0.2 s."""
    ts = np.linspace(0, 0.2, 101)
    table = " ".join("(%.10g %.12g)" % (t, np.exp(t)) for t in ts)
    card = ("viscosity { model CrossWLF; CrossWLFCoeffs { %s } }\n"
            % " ".join("%s %g;" % kv for kv in CROSS_WLF.items())
            + card_extra)
    case = square_case(
        tmp_path, name,
        "clampedPatches (edges);\n"
        "sheetModel %s;\n"
        "clampedStretch table (%s);\n%s" % (model, table, extra),
        end=0.2, write=0.2, card=card, rho=1800, fields=fields)
    props = case / "constant" / "membraneProperties"
    assert get_entry(props, "T") == 433.15
    set_entry(props, "T", 533.15)
    # the edge rate of the last table segment
    rate = (np.exp(ts[-1]) - np.exp(ts[-2])) / (ts[-1] - ts[-2]) \
        / np.exp(ts[-1])
    return case, rate, np.exp(ts[-1])


def test_viscous_equibiaxial(tmp_path, foam_env):
    """Cross-WLF melt sheet in equibiaxial extension at rate e: the plane-
    stress incompressible Newtonian form gives sigma = 6 eta e (biaxial
    Trouton ratio) with eta at the shear rate sqrt(2 D:D) = sqrt(12) e."""
    case, rate, lam = viscous_stretch_case(tmp_path, "viscous", "viscous")
    log = mesh_and_run(foam_env, case)
    assert "Selecting viscosity model CrossWLF" in log
    assert "model viscous" in log
    s1 = read_area_scalar(case / "0.2" / "sigma1", 36)
    s2 = read_area_scalar(case / "0.2" / "sigma2", 36)
    h = read_area_scalar(case / "0.2" / "h", 36)
    sigma = 6 * cross_wlf(533.15, np.sqrt(12) * rate) * rate
    print("viscous sigma", s1.mean(), s2.mean(), sigma)
    # homogeneous flow (inertia rho L^2 e^2 = 18 Pa against 1e5 Pa):
    # 0.5% covers it and the half-step lag of the rate
    assert np.allclose(s1, sigma, rtol=5e-3)
    assert np.allclose(s2, sigma, rtol=5e-3)
    assert np.allclose(h, H0 / lam**2, rtol=1e-3)


def crystallising_blend_case(tmp_path, name, Kmax=5.0, n=2.0):
    """The equibiaxial stretch case with the blend sheet model,
    crystallising isothermally at the peak of its Ziabicki rate (T = Tmax
    = 533.15 K, X = 1 - exp(-(Kmax t)^n)).  Returns (case, rate, lam)."""
    card = ("hyperelastic { model MooneyRivlin; MooneyRivlinCoeffs "
            "{ C10 1e5; C01 2e4; } }\n"
            "thermal { Cp constant 1200; kappa constant 0.4; "
            "kappaThickness constant 0.35; emissivity 0.9; }\n"
            "crystallisation { model Nakamura; NakamuraCoeffs { n %g; "
            "dH 0; Kmax %g; Tmax 533.15; D 30; } }\n" % (n, Kmax))
    case, rate, lam = viscous_stretch_case(
        tmp_path, name, "blend",
        "heat { nLayers 1; hConvection 0; radiation false; "
        "crystallisation true; }\n", card_extra=card,
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform 533.15;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"})
    # the square case's card already has a hyperelastic block: drop ours
    mp = case / "constant" / "materialProperties"
    text = mp.read_text()
    first = text.index("hyperelastic {")
    second = text.index("hyperelastic {", first + 1)
    end = text.index("}\n", text.index("}", second) + 1) + 2
    mp.write_text(text[:second] + text[end:])
    return case, rate, lam


def test_blend_equibiaxial(tmp_path, foam_env):
    """GMT blend sigma = X sigma_solid + (1 - X) sigma_melt (Doerr et al.): the
    same stretch with the sheet crystallising isothermally at the peak of
    its Ziabicki rate; X from the written field."""
    Kmax, n = 5.0, 2.0
    case, rate, lam = crystallising_blend_case(tmp_path, "blend", Kmax, n)
    log = mesh_and_run(foam_env, case)
    assert "model blend" in log
    X = read_area_scalar(case / "0.2" / "X", 36)
    s1 = read_area_scalar(case / "0.2" / "sigma1", 36)
    Xref = 1 - np.exp(-(Kmax * 0.2)**n)
    sMelt = 6 * cross_wlf(533.15, np.sqrt(12) * rate) * rate
    sSolid = 2 * (lam**2 - lam**-4) * (1e5 + 2e4 * lam**2)
    print("blend X", X.mean(), Xref, "sigma", s1.mean(),
          Xref * sSolid + (1 - Xref) * sMelt)
    assert np.allclose(X, Xref, rtol=1e-6)
    assert 0.3 < Xref < 0.9
    assert np.allclose(s1, X * sSolid + (1 - X) * sMelt, rtol=5e-3)


TOPOSET = """
actions
(
    {
        name    edgeFaces;
        type    faceSet;
        action  new;
        source  patchToFace;
        patch   edges;
    }
    {
        name    clampPoints;
        type    pointSet;
        action  new;
        source  faceToPoint;
        set     edgeFaces;
        option  all;
    }
);
"""


def test_clamp_by_point_zone(tmp_path, foam_env):
    """The edge clamped by a point zone (topoSet, setsToZones) instead of
    the patch: the same equibiaxial state (closed form, as above)."""
    lam = 1.3
    case = square_case(
        tmp_path, "zone",
        "clampedPointZones (clampPoints);\n"
        "clampedStretch table ((0 1) (0.1 %g) (0.3 %g));\n"
        "damping 200;\n" % (lam, lam))
    write_foam_dict(case / "system" / "topoSetDict", TOPOSET)
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["topoSet"], case)
    run_app(foam_env, ["setsToZones", "-noFlipMap"], case)
    run_app(foam_env, ["makeFaMesh"], case)
    proc = run_app(foam_env, ["membraneFormingFoam"], case)
    assert "Clamped nodes: 24 of 49" in proc.stdout
    s1 = read_area_scalar(case / last_time(case) / "sigma1", 36)
    assert np.allclose(s1, LAWS["MooneyRivlin"][1](lam), rtol=1e-3)


def plate_stl(z, normal_z, half=0.2, centre=0.05):
    """ASCII STL of a square plate at height z, normal (0 0 normal_z)."""
    a, b = centre - half, centre + half
    pts = [(a, a), (b, a), (b, b), (a, b)]
    tris = [(0, 1, 2), (0, 2, 3)] if normal_z > 0 else [(0, 2, 1), (0, 3, 2)]
    lines = ["solid plate"]
    for t in tris:
        lines.append(" facet normal 0 0 %g" % normal_z)
        lines.append("  outer loop")
        for k in t:
            lines.append("   vertex %g %g %g" % (pts[k][0], pts[k][1], z))
        lines.append("  endloop")
        lines.append(" endfacet")
    lines.append("endsolid plate")
    return "\n".join(lines) + "\n"


hPlate = {}


@pytest.mark.parametrize("law", ["perfectStick", "Coulomb", "frictionless"])
def test_contact_plate(tmp_path, foam_env, law):
    """Inflate the square patch onto a flat plate 10 mm above it: no node
    ends above the plate, part of the sheet is in contact."""
    zPlate = H0 + 0.01
    mu = "mu 0.3;" if law == "Coulomb" else ""
    case = square_case(
        tmp_path, law,
        "clampedPatches (edges);\n"
        "pressure table ((0 0) (0.2 20000) (0.3 20000));\n"
        "damping 200;\n"
        "tools { plate { file plate.stl; contactLaw %s; %s "
        "searchDistance 0.05; } }\n" % (law, mu),
        tools={"plate.stl": plate_stl(zPlate, -1)})
    log = mesh_and_run(foam_env, case)
    assert "contact law %s" % law in log
    t = last_time(case)
    pts = read_points(case / t / "polyMesh" / "points")
    labels = read_labels(case / "constant" / "faMesh" / "faceLabels")
    # mid-surface points: z >= h0 - 1e-9 at the start (top patch)
    assert pts[:, 2].max() <= zPlate + 1e-9
    mon = read_monitor(case)
    assert mon["contactFraction"][-1] > 0.2
    err = energy_balance_error(mon)
    print(law, "energy balance error", err)
    # nodes arriving on the plate at speed: 5% (measured 2.4-2.7%)
    assert err < 0.05
    c = read_area_scalar(case / t / "contact", len(labels))
    assert c.max() == pytest.approx(1.0)
    h = read_area_scalar(case / t / "h", len(labels))
    hPlate[law] = h[c == 1].mean()
    print(law, "mean h on the plate / h0", hPlate[law] / H0)


def test_cup_forming_tutorial(tmp_path, foam_env):
    """Tutorial contactVerification: pressure forming into a cylindrical female
    mould with perfect stick.  No node outside the cavity, most of the
    sheet on the mould, the energy balance with the contact work closes,
    and the thinnest face is among the last to touch (the corner, as in
    Williams' volume-balance analysis)."""
    src = REPO / "tutorials" / "membraneFormingFoam" / "contactVerification"
    case = tmp_path / "cup"
    shutil.copytree(src, case)
    shutil.copytree(case / "0.orig", case / "0")
    log = mesh_and_run(foam_env, case)
    assert "contact law perfectStick" in log
    t = last_time(case)
    labels = read_labels(case / "constant" / "faMesh" / "faceLabels")
    faces = read_faces(case / "constant" / "polyMesh" / "faces")
    pts = read_points(case / t / "polyMesh" / "points")
    sheetPts = np.unique(np.concatenate([faces[f] for f in labels]))
    x = pts[sheetPts]
    R, top = 0.105, 0.102
    # the mould is a 72-gon of radius R (its flats lie inside R); 1e-8 m
    # covers the 9 digits of the STL vertices and the 10 of the points
    assert np.max(np.hypot(x[:, 0], x[:, 1])) <= R + 1e-8
    assert np.max(x[:, 2]) <= top + 1e-8
    mon = read_monitor(case)
    assert mon["contactFraction"][-1] > 0.5
    err = energy_balance_error(mon, final=True)
    print("cup energy balance error", err)
    from conftest import plot_tutorial
    plot_tutorial(foam_env, "energy", case)     # issue 12: the picture
    assert err < 0.02
    h = read_area_scalar(case / t / "h", len(labels))
    tc = read_area_scalar(case / t / "contactTime", len(labels))
    touched = tc >= 0
    thinnest = np.argmin(np.where(touched, h, np.inf))
    print("thinnest h", h[thinnest], "touched at", tc[thinnest],
          "median contact time", np.median(tc[touched]))
    assert tc[thinnest] >= np.median(tc[touched])


def box_stl(ztop, height, half, centre=0.05):
    """ASCII STL of a closed box (a solid plug), top at ztop, outward
    normals."""
    a, b = centre - half, centre + half
    z0, z1 = ztop - height, ztop
    v = [(a, a, z0), (b, a, z0), (b, b, z0), (a, b, z0),
         (a, a, z1), (b, a, z1), (b, b, z1), (a, b, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5),
             (2, 3, 7, 6), (3, 0, 4, 7)]
    lines = ["solid box"]
    for q in quads:
        for t in [(q[0], q[1], q[2]), (q[0], q[2], q[3])]:
            p0, p1, p2 = (np.array(v[k]) for k in t)
            n = np.cross(p1 - p0, p2 - p0)
            n /= np.linalg.norm(n)
            lines.append(" facet normal %g %g %g" % tuple(n))
            lines.append("  outer loop")
            for k in t:
                lines.append("   vertex %.12g %.12g %.12g" % v[k])
            lines.append("  endloop")
            lines.append(" endfacet")
    lines.append("endsolid box")
    return "\n".join(lines) + "\n"


def test_moving_plug_contact_laws(tmp_path, foam_env):
    """A 4 cm square plug below the sheet rises 2 cm (plug assist), with
    1 kPa pressing the sheet down onto it.  perfectStick: the sheet over
    the plug, flat and unstretched when touched, keeps h0; frictionless: it
    thins; Coulomb (mu 0.3) lies between.  No node ends inside the plug;
    the energy balance with the contact work closes within 5% (impacts of
    the nodes arriving on the plug, measured below 2%)."""
    h0 = H0
    travel = 0.02
    zPlug0 = h0 - 0.001
    hOver = {}
    for law in ["perfectStick", "Coulomb", "frictionless"]:
        mu = "mu 0.3;" if law == "Coulomb" else ""
        case = square_case(
            tmp_path, law,
            "clampedPatches (edges);\n"
            "damping 100;\n"
            "pressure constant -1000;\n"
            "tools { plug { file plug.stl; contactLaw %s; %s "
            "searchDistance 0.01; displacement table ((0 (0 0 0)) "
            "(0.2 (0 0 %g)) (0.3 (0 0 %g))); } }\n"
            % (law, mu, travel + 0.001, travel + 0.001),
            tools={"plug.stl": box_stl(zPlug0, 0.03, 0.02)})
        bmd = case / "system" / "blockMeshDict"
        assert get_entry(bmd, "n") == 6
        set_entry(bmd, "n", 10)
        log = mesh_and_run(foam_env, case)
        assert "contact law %s" % law in log
        t = last_time(case)
        labels = read_labels(case / "constant" / "faMesh" / "faceLabels")
        faces = read_faces(case / "constant" / "polyMesh" / "faces")
        pts = read_points(case / t / "polyMesh" / "points")
        sheetPts = np.unique(np.concatenate([faces[f] for f in labels]))
        x = pts[sheetPts]
        over = (np.abs(x[:, 0] - 0.05) < 0.02 - 1e-6) \
            & (np.abs(x[:, 1] - 0.05) < 0.02 - 1e-6)
        zTop = zPlug0 + travel + 0.001
        assert np.all(x[over, 2] >= zTop - 1e-9), law
        mon = read_monitor(case)
        err = energy_balance_error(mon)
        print(law, "energy balance error", err)
        assert err < 0.05
        # faces wholly over the plug (centres within 1.5 cm of the axis)
        h = read_area_scalar(case / t / "h", len(labels))
        centres = np.array([pts[faces[f]].mean(axis=0) for f in labels])
        inner = (np.abs(centres[:, 0] - 0.05) < 0.015) \
            & (np.abs(centres[:, 1] - 0.05) < 0.015)
        assert inner.sum() >= 4
        hOver[law] = h[inner].mean()
    print("mean h over the plug / h0:",
          {k: v / h0 for k, v in hOver.items()})
    # stuck when first touched (the 1 kPa sag before the plug arrives
    # stretches the sheet by about 1e-4)
    assert hOver["perfectStick"] == pytest.approx(h0, rel=1e-3)
    assert hOver["frictionless"] < 0.99 * h0
    assert hOver["frictionless"] < hOver["Coulomb"] < hOver["perfectStick"]


def test_mass_scaling_report(tmp_path, foam_env):
    """Mass scaling to a step 4 times the natural one: the log reports the
    added mass, (target/dt_e)^2 - 1 of the sheet's on a uniform mesh, and
    the step is raised accordingly."""
    base = square_case(tmp_path, "base", "clampedPatches (edges);\n"
                       "pressure constant 1000;\n", end=0.1, write=0.1)
    mesh_and_run(foam_env, base)
    dt0 = read_monitor(base)["deltaT"][1]
    case = square_case(tmp_path, "scaled", "clampedPatches (edges);\n"
                       "pressure constant 1000;\n"
                       "massScaling { deltaT %g; }\n" % (4 * dt0),
                       end=0.1, write=0.1)
    log = mesh_and_run(foam_env, case)
    m = re.search(r"Mass scaling to deltaT (\S+) s \(smallest element "
                  r"step (\S+) s\): (\d+) of (\d+) triangles scaled, "
                  r"added mass (\S+) kg \((\S+)% of (\S+) kg\)", log)
    assert m, log[-2000:]
    target, dte = float(m.group(1)), float(m.group(2))
    # uniform mesh: every triangle scaled by the same factor
    assert int(m.group(3)) == int(m.group(4))
    assert float(m.group(6)) == pytest.approx(
        100 * ((target / dte)**2 - 1), rel=1e-6)
    # the run's step: the target, less the write-time adjustment of
    # adjustableRunTime (below 2% here)
    dt1 = read_monitor(case)["deltaT"][1]
    assert 0.98 * target < dt1 <= target * (1 + 1e-9)
    assert dt1 > 3.5 * dt0


def test_contact_plate_friction_order():
    """After the three plate runs: the sheet on the plate is thickest with
    perfect stick (frozen when touched), thinnest frictionless (it slides
    on), Coulomb between (measured 0.910, 0.903, 0.874 h0)."""
    if len(hPlate) < 3:
        pytest.skip("needs the three test_contact_plate runs")
    assert hPlate["frictionless"] < hPlate["Coulomb"] \
        < hPlate["perfectStick"]
    assert hPlate["frictionless"] < 0.99 * hPlate["perfectStick"]


# Heat ---------------------------------------------------------------------

def test_contact_cooling_semi_infinite(tmp_path, foam_env):
    """A 4 mm sheet with 60 layers on a flat tool, 287 C onto 150 C:
    while the heat has not reached the free side, the contact-side
    temperature follows the semi-infinite solid with contact conductance
    h_c, Ts = Ti - (Ti - Ttool)[1 - exp(b^2) erfc(b)], b = h_c
    sqrt(alpha t)/k, within 2% of (Ti - Ttool) (issue 4)."""
    from scipy.special import erfcx
    Ti, Ttool, hc = 287 + 273.15, 150 + 273.15, 1000.0
    rho, Cp, k, h0 = 1800.0, 1200.0, 0.35, 0.004
    alpha = k / (rho * Cp)
    tEnd = 2.0
    # penetration depth 4 sqrt(alpha t) = 2.3 mm < h0 at tEnd
    assert 4 * np.sqrt(alpha * tEnd) < 0.6 * h0
    card = ("thermal { Cp constant %g; kappa constant %g; "
            "kappaThickness constant %g; emissivity 0.9; }\n"
            % (Cp, k, k))
    # the tool's surface at the sheet's mid-surface (z = h0), facing up
    case = square_case(
        tmp_path, "cooling",
        "clampedPatches (edges);\n"
        "tools { mould { file plate.stl; contactLaw perfectStick; "
        "heatTransferCoeff %g; T %g; } }\n"
        "heat { nLayers 60; deltaT 1e-3; hConvection 0; "
        "radiation false; }\n" % (hc, Ttool),
        h0=h0, end=tEnd, write=0.25, card=card, rho=rho,
        tools={"plate.stl": plate_stl(h0, 1)},
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform %g;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"
                     % Ti})
    # the square patch is 6 x 6 faces: every face has all its nodes on
    # the tool (the clamped edge nodes touch it too)
    log = mesh_and_run(foam_env, case)
    assert "Heat on the sheet: nLayers 60" in log
    errs = []
    for t in ["0.25", "0.5", "1", "1.5", "2"]:
        Ts = read_area_scalar(case / t / "Tminus", 36)
        Tfree = read_area_scalar(case / t / "Tplus", 36)
        b = hc * np.sqrt(alpha * float(t)) / k
        Tref = Ti - (Ti - Ttool) * (1 - erfcx(b))
        errs.append(np.max(np.abs(Ts - Tref)) / (Ti - Ttool))
        # the free side is still at the initial temperature
        assert np.all(np.abs(Tfree - Ti) < 0.01 * (Ti - Ttool))
    print("contact-side temperature errors / (Ti - Ttool):", errs)
    assert max(errs) < 0.02


def test_in_plane_conduction_mode_decay(tmp_path, foam_env):
    """In-plane conduction on the flat sheet, insulated edges and faces:
    T = T0 + dT cos(pi x/L) decays at the rate alpha pi^2/L^2 and the
    mean is conserved.  The 10-face second-order discretisation of the
    mode decays at (2/dx^2)(1 - cos(pi dx/L)) = 0.992 of that rate: band
    2% on the amplitude after 1.5 s (measured +0.6%)."""
    k, rho, Cp, L = 1000.0, 1200.0, 1200.0, 0.1
    alpha = k / (rho * Cp)
    T0, dT, tEnd = 500.0, 20.0, 1.5
    card = ("thermal { Cp constant %g; kappa constant %g; "
            "kappaThickness constant 0.35; emissivity 0.9; }\n" % (Cp, k))
    case = square_case(
        tmp_path, "inplane",
        "clampedPatches (edges);\n"
        "heat { nLayers 1; deltaT 1e-2; hConvection 0; radiation false; "
        "inPlaneConduction true; }\n",
        end=tEnd, write=tEnd, card=card,
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform %g;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"
                     % T0})
    bmd = case / "system" / "blockMeshDict"
    assert get_entry(bmd, "n") == 6
    set_entry(bmd, "n", 10)
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["makeFaMesh"], case)
    labels = read_labels(case / "constant" / "faMesh" / "faceLabels")
    faces = read_faces(case / "constant" / "polyMesh" / "faces")
    pts = read_points(case / "constant" / "polyMesh" / "points")
    xc = np.array([pts[faces[f]].mean(axis=0)[0] for f in labels])
    mode = np.cos(np.pi * xc / L)
    Tinit = T0 + dT * mode
    Tfile = FoamFieldFile(case / "0" / "T")
    assert Tfile.internal_field == T0
    Tfile.internal_field = Tinit
    proc = run_app(foam_env, ["membraneFormingFoam"], case)
    assert "inPlaneConduction 1" in proc.stdout
    T = read_area_scalar(case / last_time(case) / "T", len(labels))
    amp = np.sum((T - T0) * mode) / np.sum(mode * mode)
    ref = dT * np.exp(-alpha * (np.pi / L)**2 * tEnd)
    print("mode amplitude", amp, "reference", ref, amp / ref - 1,
          "mean", T.mean() - T0)
    assert amp == pytest.approx(ref, rel=0.02)
    assert amp < 0.9 * dT
    # insulated: the mean (equal face areas and thickness) is conserved
    assert T.mean() == pytest.approx(T0, abs=1e-9 * T0)


@pytest.mark.parametrize("dH", [0.0, 2.35e4])
def test_crystallisation_on_sheet(tmp_path, foam_env, dH):
    """Adiabatic sheet at the peak temperature of the Ziabicki rate.
    dH = 0: isothermal, X = 1 - exp(-(Kmax t)^n) (Nakamura, REFERENCE.md).
    dH > 0: the latent heat warms the sheet, T - T0 = dH X/Cp exactly
    (energy balance of the adiabatic layers)."""
    Kmax, n, Tmax, Cp = 0.5, 2.5, 453.15, 1200.0
    card = ("thermal { Cp constant %g; kappa constant 0.4; "
            "kappaThickness constant 0.35; emissivity 0.9; }\n"
            "crystallisation { model Nakamura; NakamuraCoeffs { n %g; "
            "dH %g; Kmax %g; Tmax %g; D 30; } }\n" % (Cp, n, dH, Kmax, Tmax))
    case = square_case(
        tmp_path, "cryst",
        "clampedPatches (edges);\n"
        "heat { nLayers 3; deltaT 1e-3; hConvection 0; radiation false; "
        "crystallisation true; }\n",
        end=3, write=1, card=card,
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform %g;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"
                     % Tmax})
    log = mesh_and_run(foam_env, case)
    assert "Selecting crystallisation model Nakamura" in log
    for t in ["1", "2", "3"]:
        X = read_area_scalar(case / t / "X", 36)
        T = read_area_scalar(case / t / "T", 36)
        if dH == 0:
            Xref = 1 - np.exp(-(Kmax * float(t))**n)
            print(t, X.mean(), Xref)
            # constant T: the Gauss quadrature of theta is exact; 1e-6
            # covers the heat steps' rounding
            assert np.allclose(X, Xref, atol=1e-6)
            assert np.allclose(T, Tmax, atol=1e-9)
        else:
            print(t, X.mean(), T.mean() - Tmax, dH * X.mean() / Cp)
            assert X.mean() > 0.05
            # energy balance of the adiabatic sheet (rounding only)
            assert np.allclose(T - Tmax, dH * X / Cp, rtol=1e-6,
                               atol=1e-9)


# Bad input ----------------------------------------------------------------

def test_bad_no_clamp(tmp_path, foam_env):
    # an unclamped sheet is allowed (issue 5: it rests on its tools), but
    # not volume control, whose enclosed volume needs the clamped edge
    case = square_case(tmp_path, "noClamp", "clampedPatches ();\n"
                       "volume table ((0 0) (1 1e-6));\n")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "FOAM FATAL IO ERROR" in log
    assert "membraneProperties" in log and "clampedPatches" in log


def test_bad_thickness(tmp_path, foam_env):
    case = square_case(tmp_path, "thickness", "clampedPatches (edges);\n",
                       h0=0)
    log = mesh_and_run(foam_env, case, expect_fail=True)
    # issue 17: FatalIOError naming the file, the field and the face
    assert "Field h: face 0 has h = 0, must be > 0" in log
    assert "thickness must be positive" in log and "0/h" in log


def test_bad_contact_law(tmp_path, foam_env):
    case = square_case(
        tmp_path, "contactLaw",
        "clampedPatches (edges);\n"
        "tools { plate { file plate.stl; contactLaw sticky; } }\n",
        tools={"plate.stl": plate_stl(0.02, -1)})
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "FOAM FATAL IO ERROR" in log
    assert "contactLaw" in log and "sticky" in log
    assert "membraneProperties" in log


def test_bad_tool_inside(tmp_path, foam_env):
    # plate 1 mm above the sheet, facing up: the sheet is inside the tool
    case = square_case(
        tmp_path, "toolInside",
        "clampedPatches (edges);\n"
        "tools { plate { file plate.stl; contactLaw frictionless; } }\n",
        tools={"plate.stl": plate_stl(H0 + 0.001, 1)})
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "FOAM FATAL IO ERROR" in log
    assert "starts inside the sheet" in log and "plate" in log
