"""Regression tests of squeezeFlowFoam on tutorials/squeezeFlowFoam/stefanFilm
and stefanFilmAxisymmetric.

Planar Stefan squeeze film: a Newtonian melt (mu = 1e4 Pa s, rhoConst
1000 kg/m3) fills the whole gap between plates of fixed half-length
L = 20 mm (symmetry at x = 0, the plate edge x = L open to a vent at the
reference pressure); the upper plate closes at V = 1 mm/s from h0 = 2 mm
to 1 mm (L/h from 10 to 20).  The closed form of the shared REFERENCE.md,
F/W = 8 mu V L^3/h^3 with L constant, is exact for this problem: the
similarity flow u = x f'(y), v = -f(y) with the cubic f of lubrication
theory solves the Stokes equations exactly, the wall pressure is
6 mu V (L^2 - x^2)/h^3 and the normal viscous stress on the plates is zero.

stefanFilmAxisymmetric is the same film between discs of radius R = 20 mm
(5 degree wedge): F = 3 pi mu V R^4/(2 h^3) with R constant.

The tutorial is copied into tmp_path and run there; numbers are compared
with bands whose origin is written beside them.
"""

import math
import re
import shutil

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import REPO, run_app
from formflow.foamcase import set_entry  # noqa: E402
from formflow.studies import load_dat  # noqa: E402  (python/formflow, via conftest)

TUTORIAL = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilm"
TUTORIAL_AX = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilmAxisymmetric"

MU = 1e4        # [Pa s], constant/materialProperties
L = 20e-3       # [m], blockMeshDict
H0 = 2e-3       # [m], blockMeshDict
W = 1e-3        # [m], blockMeshDict (depth of the 2D mesh)
RHO = 1000      # [kg/m3], constant/materialProperties


def run_case(tmp_path, foam_env, name="case", nGap=None, tutorial=TUTORIAL):
    """Copy the tutorial, optionally with nGap cells across the gap (and
    10 nGap along it, the default aspect ratio), run it."""
    case = tmp_path / name
    shutil.copytree(tutorial, case)
    shutil.copytree(case / "0.orig", case / "0")
    if nGap is not None:
        path = case / "system" / "blockMeshDict"
        along = [key for key in ("nX", "nR") if key in FoamFile(path)]
        assert along, path
        for key in along:
            set_entry(path, key, 10*nGap)
        set_entry(path, "nGap", nGap)
    run_app(foam_env, ["blockMesh"], case)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case)
    return case, proc.stdout


def force_error(case):
    """Relative error of F/W against 8 mu V L^3/h^3 (L fixed), and L/h."""
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    h = d["gap"]
    F_exact = 8*MU*d["velocity"]*L**3/h**3
    return d, L/h, d["force"]/F_exact - 1


@pytest.fixture(scope="module")
def default_run(tmp_path_factory, foam_env):
    """The tutorial on its default mesh (160 x 16), serial: about 15 s."""
    return run_case(tmp_path_factory.mktemp("stefanFilm"), foam_env)


def test_models_selected(default_run):
    case, log = default_run
    assert "Selecting viscosity model Newtonian" in log
    assert "Selecting equationOfState model rhoConst" in log
    assert "End" in log


def test_force_against_closed_form(default_run):
    case, log = default_run
    d, LbyH, err = force_error(case)
    assert LbyH.min() >= 10 - 1e-6 and LbyH.max() > 20 - 1e-6
    assert len(err) > 100
    # Issue 3: within 3 % for L/h >= 10 on the default mesh.  Measured
    # (README): -0.07 % at the first step, -0.60 % at L/h = 20; the error
    # grows smoothly with L/h at a fixed number of cells across the gap.
    # The tighter band 1 % (measured maximum 0.60 % plus 0.4 % margin)
    # catches a regression of the pressure-velocity coupling or of the
    # force integral, which would show as several per cent.
    assert np.all(np.abs(err) < 0.01), (err.min(), err.max())
    # The press followed its velocity profile, no force control
    assert np.all(d["controlMode"] == 0)
    assert d["gap"][-1] == pytest.approx(1e-3, rel=1e-9)


def test_picture(default_run):
    """Issue 12: the Allrun's picture, the force against the closed form
    (plotTutorial stefan with the tutorial's Allrun arguments), on this
    run."""
    from conftest import plot_tutorial
    case, log = default_run
    plot_tutorial(None, "stefan", case, "--geometry", "planar", "--film",
                  "--mu", MU, "--length0", L, "--h0", H0)
    text = (case / "log.plotTutorial.stefan").read_text()
    # The picture's error is the test's: within 1 % (measured -0.60 %)
    m = re.search(r"8 mu V L\^3/h\^3: (\S+) % to (\S+) %", text)
    assert m and max(abs(float(v)) for v in m.groups()) < 1.0, text


def test_melt_mass_balance(default_run):
    case, log = default_run
    m = load_dat(case / "postProcessing" / "meltMass" / "0" / "meltMass.dat")
    initial = RHO*L*H0*W
    total = m["meltMass"] + m["meltMassOut"]
    # Issue 3: mass in the domain + mass out through the vent = initial
    # within 0.5 % (measured 1e-9: rhoConst, MULES flux exact to round-off)
    assert np.all(np.abs(total/initial - 1) < 5e-3), \
        np.abs(total/initial - 1).max()
    # Half the melt has left through the vent when the gap has halved
    assert m["meltMassOut"][-1] == pytest.approx(0.5*initial, rel=5e-3)
    # The gap stays full of melt: melt volume = cavity volume
    f = load_dat(case / "postProcessing" / "fillFraction" / "0"
                 / "fillFraction.dat")
    assert np.all(np.abs(f["fillFraction"] - 1) < 1e-6)


@pytest.mark.slow
def test_error_falls_with_refinement(tmp_path, foam_env):
    """8, 16 and 32 cells across the gap (80 x 8 to 320 x 32 cells,
    about 5 min in all)."""
    final = []
    for nGap in (8, 16, 32):
        case, log = run_case(tmp_path, foam_env, "n%d" % nGap, nGap)
        d, LbyH, err = force_error(case)
        # Issue 3: within 3 % for L/h >= 10 on every mesh of the study
        # (measured maximum 2.85 % on the coarsest, README)
        assert np.all(np.abs(err) < 0.03), (nGap, err.min(), err.max())
        final.append(abs(err[-1]))
    # The error at L/h = 20 falls monotonically with refinement (measured
    # 2.85 %, 0.60 %, see README)
    assert final[0] > final[1] > final[2], final


# Axisymmetric film (5 degree wedge about the y axis)

# The wedge's side planes are z = +-x tan(2.5 deg) and its rim (the vent)
# is at x = R cos(2.5 deg): the exact lubrication force on this geometry,
# times forceScale 72, is 72 tan(a) cos(a)^4/pi = 0.99683 of the disc's
# 3 pi mu V R^4/(2 h^3) with R = 20 mm, and the melt volume is
# R^2 sin(a) cos(a) h0 (0.99873 of pi R^2 h0/72).
WEDGE = math.radians(2.5)
AX_FORCE = 72*math.tan(WEDGE)*math.cos(WEDGE)**4/math.pi


def force_error_ax(case):
    """Relative error of F against the wedge's exact lubrication force,
    and R/h."""
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    h = d["gap"]
    F_exact = AX_FORCE*3*math.pi*MU*d["velocity"]*L**4/(2*h**3)
    return d, L/h, d["force"]/F_exact - 1


@pytest.fixture(scope="module")
def default_run_ax(tmp_path_factory, foam_env):
    """stefanFilmAxisymmetric on its default mesh (160 x 16): about 25 s."""
    return run_case(tmp_path_factory.mktemp("stefanFilmAx"), foam_env,
                    tutorial=TUTORIAL_AX)


def test_ax_force_against_closed_form(default_run_ax):
    case, log = default_run_ax
    assert "Selecting viscosity model Newtonian" in log
    d, RbyH, err = force_error_ax(case)
    assert RbyH.min() >= 10 - 1e-6 and RbyH.max() > 20 - 1e-6
    # Issue 3: within 3 % for R/h >= 10 on the default mesh.  Measured
    # (README): +0.53 % at the first step, -0.43 % at R/h = 20 against the
    # wedge's exact force; band 1 % (measured maximum plus 0.4 % margin).
    assert np.all(np.abs(err) < 0.01), (err.min(), err.max())
    assert np.all(d["controlMode"] == 0)


def test_ax_picture(default_run_ax):
    """Issue 12: the Allrun's picture of stefanFilmAxisymmetric (the force
    against the wedge's exact force) on this run."""
    from conftest import plot_tutorial
    case, log = default_run_ax
    plot_tutorial(None, "stefan", case, "--geometry", "disc", "--film",
                  "--mu", MU, "--length0", L, "--h0", H0, "--wedge-angle",
                  2.5, "--force-scale", 72)


def test_ax_melt_mass_balance(default_run_ax):
    case, log = default_run_ax
    m = load_dat(case / "postProcessing" / "meltMass" / "0" / "meltMass.dat")
    initial = RHO*L**2*math.sin(WEDGE)*math.cos(WEDGE)*H0
    total = m["meltMass"] + m["meltMassOut"]
    # Issue 3: within 0.5 % (measured 1.6e-9, rhoConst)
    assert np.all(np.abs(total/initial - 1) < 5e-3), \
        np.abs(total/initial - 1).max()
    assert m["meltMassOut"][-1] == pytest.approx(0.5*initial, rel=5e-3)


@pytest.mark.slow
def test_ax_error_falls_with_refinement(tmp_path, foam_env):
    """8, 16 and 32 cells across the gap (about 10 min in all)."""
    final = []
    for nGap in (8, 16, 32):
        case, log = run_case(tmp_path, foam_env, "n%d" % nGap, nGap,
                             tutorial=TUTORIAL_AX)
        d, RbyH, err = force_error_ax(case)
        # Issue 3: within 3 % for R/h >= 10 on every mesh (README)
        assert np.all(np.abs(err) < 0.03), (nGap, err.min(), err.max())
        final.append(abs(err[-1]))
    # The error at R/h = 20 falls monotonically with refinement (README)
    assert final[0] > final[1] > final[2], final
