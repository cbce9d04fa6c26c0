"""Regression tests of squeezeFlowFoam, tutorial stefanAxisymmetric.

Axisymmetric Stefan squeeze flow (5 degree wedge) of a Newtonian melt disc
(mu = 1e4 Pa s, rhoConst) closing at V = 1 mm/s from h0 = 2 mm to 1 mm; the
melt radius grows from R0 = 12 mm as R = R0 sqrt(h0/h).  Lubrication theory
(shared REFERENCE.md): F = 3 pi mu V R^4/(2 h^3); forceScale 72 turns the
wedge's force into the disc's.  The free front shortens the pressurised
radius to R - c h (python/formflow/stefanTheory.py, c = pi/8 for the
semicircular cap).

Default tier: the tutorial on a coarse mesh (8 cells across the gap, 448
cells, 51 CPU seconds) and ./Allrun -thinDisc (the lubrication regime,
R/h >= 125, about 3 CPU minutes); slow tier: the default mesh (16 cells,
7 CPU minutes).
"""

import shutil
import sys

import numpy as np
import pytest

from conftest import REPO, assert_png, run_app, run_tutorial_variant
from formflow.foamcase import set_entry  # noqa: E402  (python/formflow, via conftest)
from formflow.studies import load_dat  # noqa: E402

from formflow import stefanTheory  # noqa: E402

TUTORIAL = REPO / "tutorials" / "squeezeFlowFoam" / "stefanAxisymmetric"

MU = 1e4        # [Pa s], constant/materialProperties
R0 = 12e-3      # [m], setFieldsDict box
H0 = 2e-3       # [m], blockMeshDict
THIN_R0 = 150e-3    # [m], Allrun -thinDisc
THIN_H0 = 1.2e-3    # [m], Allrun -thinDisc


def run_case(tmp_path, foam_env, nGap=None):
    """Copy the tutorial, optionally re-size its mesh (nMelt = 6 nGap,
    nAir = 8 nGap), run it; return the force errors and the mass drift."""
    case = tmp_path / "case"
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    if nGap is not None:
        for key, value in [("nMelt", 6*nGap), ("nAir", 8*nGap),
                           ("nGap", nGap)]:
            set_entry(case / "system" / "blockMeshDict", key, value)
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case)
    assert "Selecting viscosity model Newtonian" in proc.stdout

    d = load_dat(case / "postProcessing/pressForce/0/pressForce.dat")
    h, V, F = d["gap"], d["velocity"], d["force"]
    R = stefanTheory.discRadius(R0, H0, h)
    flat = F/stefanTheory.discForce(MU, V, R, h) - 1
    cap = F/stefanTheory.discForceEndCorrected(MU, V, R, h) - 1
    m = load_dat(case / "postProcessing/meltMass/0/meltMass.dat")
    drift = m["meltMass"][-1]/m["meltMass"][0] - 1
    return d, R/h, flat, cap, drift


def test_axisymmetric_coarse(tmp_path, foam_env):
    d, RbyH, flat, cap, drift = run_case(tmp_path, foam_env, nGap=8)
    sel = RbyH >= 10
    assert sel.sum() > 20
    # Bands from measurement on 8 cells across the gap (README,
    # "Measured"): against the flat-front formula -17.9 % to -15.6 % for
    # R/h >= 10; against the cap-corrected form (R - pi h/8) -2.7 % at
    # R/h = 10 to -7.4 % at R/h = 17: the coarse mesh's contact-line zone
    # (3 tool-row cells, half the gap) adds to the end effect, as on 8
    # cells in stefanPlanar (-19.5 %).  About 2 % margin: a regression of
    # the pressure-velocity coupling moves the force by tens of per cent.
    assert -0.20 < flat[sel].min() and flat[sel].max() < -0.13, \
        (flat[sel].min(), flat[sel].max())
    assert -0.10 < cap[sel].min() and cap[sel].max() < 0.0, \
        (cap[sel].min(), cap[sel].max())
    # The flat initial front: -2.1 % at the first step on this mesh
    assert abs(flat[0]) < 0.04, flat[0]
    assert d["gap"][-1] == pytest.approx(1e-3, rel=1e-9)
    # Issue 3: melt mass within 0.5 % (measured -8e-12)
    assert abs(drift) < 5e-3, drift


def test_thin_disc_flat_front_formula(tmp_path, foam_env):
    """./Allrun -thinDisc: the lubrication regime (R/h >= 125), where the
    flat-front formula itself holds within 3 % for a free front."""
    thin = run_tutorial_variant(foam_env, TUTORIAL, tmp_path, "-thinDisc",
                                "thinDisc")
    # Issue 12: the Allrun ends with the force picture
    assert_png(thin / "postProcessing" / "plots" / "pressForce.png")
    d = load_dat(thin / "postProcessing/pressForce/0/pressForce.dat")
    h = d["gap"]
    R = stefanTheory.discRadius(THIN_R0, THIN_H0, h)
    flat = d["force"]/stefanTheory.discForce(MU, d["velocity"], R, h) - 1
    assert (R/h).min() >= 120 and h[-1] == pytest.approx(1.1e-3, rel=1e-9)
    # Issue 3: within 3 % of F = 3 pi mu V R^4/(2 h^3) (R/h >= 10) on the
    # tutorial's default mesh (16 cells across the gap, 0.125 mm along r
    # at the front).  Measured -0.96 % at the flat start, -2.45 % after
    # 1.3 gaps of travel while the fountain forms, -1.96 % at R/h = 142
    # (-1.82 % at R/h = 164 when run on to h = 1 mm)
    assert np.all(np.abs(flat) < 0.03), (flat.min(), flat.max())
    m = load_dat(thin / "postProcessing/meltMass/0/meltMass.dat")
    assert abs(m["meltMass"][-1]/m["meltMass"][0] - 1) < 5e-3


@pytest.mark.slow
def test_axisymmetric_force_and_mass(tmp_path, foam_env):
    d, RbyH, flat, cap, drift = run_case(tmp_path, foam_env)
    sel = RbyH >= 10
    assert sel.sum() > 50
    # Issue 3: within 3 % for R/h >= 10 on the default mesh against the
    # closed form of a free front (pressurised radius R - pi h/8):
    # measured +2.34 % at R/h = 10 to -0.63 % (c = 0.34 to 0.42)
    assert np.all(np.abs(cap[sel]) < 0.03), (cap[sel].min(), cap[sel].max())
    # Against the flat-front formula, the end effect: measured -12.9 % to
    # -9.5 % (-16.5 % to -15.1 % with the air trapped in the tool rows)
    assert flat[sel].max() < 0.0 and flat[sel].min() > -0.16, \
        (flat[sel].min(), flat[sel].max())
    # Issue 3: melt mass within 0.5 % (measured: no change in its 6 digits)
    assert abs(drift) < 5e-3, drift
