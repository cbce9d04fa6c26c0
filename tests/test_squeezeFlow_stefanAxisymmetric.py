"""Regression tests of squeezeFlowFoam, tutorial stefanAxisymmetric.

Axisymmetric Stefan squeeze flow (5 degree wedge) of a Newtonian melt disc
(mu = 1e4 Pa s, rhoConst) closing at V = 1 mm/s from h0 = 2 mm to 1 mm; the
melt radius grows from R0 = 12 mm as R = R0 sqrt(h0/h).  Lubrication theory
(shared REFERENCE.md): F = 3 pi mu V R^4/(2 h^3); forceScale 72 turns the
wedge's force into the disc's.  The free front shortens the pressurised
radius to R - c h (scripts/pylib/stefanTheory.py, c = pi/8 for the
semicircular cap).

Default tier: the tutorial on a coarse mesh (8 cells across the gap, 448
cells, 34 CPU seconds); slow tier: the default mesh (16 cells).
"""

import re
import shutil
import sys

import numpy as np
import pytest

from conftest import REPO, run_app

sys.path.insert(0, str(REPO / "scripts" / "pylib"))
import stefanTheory  # noqa: E402

TUTORIAL = REPO / "tutorials" / "squeezeFlow" / "stefanAxisymmetric"

MU = 1e4        # [Pa s], constant/materialProperties
R0 = 12e-3      # [m], setFieldsDict box
H0 = 2e-3       # [m], blockMeshDict


def load_dat(path):
    with open(path) as f:
        names = f.readline().lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(names)}


def run_case(tmp_path, foam_env, nGap=None):
    """Copy the tutorial, optionally re-size its mesh (nMelt = 6 nGap,
    nAir = 8 nGap), run it; return the force errors and the mass drift."""
    case = tmp_path / "case"
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    if nGap is not None:
        bm = case / "system" / "blockMeshDict"
        text = bm.read_text()
        for key, value in [("nMelt", 6*nGap), ("nAir", 8*nGap),
                           ("nGap", nGap)]:
            text, n = re.subn(r"(?m)^%s\s+\d+;" % key,
                              "%s %d;" % (key, value), text)
            assert n == 1, key
        bm.write_text(text)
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
    # "Measured"): against the flat-front formula -18.1 % to -16.7 % for
    # R/h >= 10; against the cap-corrected form (R - pi h/8) -2.2 % at
    # R/h = 10 to -9.9 % at R/h = 17 (the end effect, plus the air trapped
    # in the tool cell row, which grows with the front's travel as in
    # stefanPlanar).  About 2 % margin: a regression of the
    # pressure-velocity coupling moves the force by tens of per cent.
    assert -0.20 < flat[sel].min() and flat[sel].max() < -0.15, \
        (flat[sel].min(), flat[sel].max())
    assert -0.12 < cap[sel].min() and cap[sel].max() < 0.0, \
        (cap[sel].min(), cap[sel].max())
    # The flat initial front: -2.1 % at the first step on this mesh
    assert abs(flat[0]) < 0.04, flat[0]
    assert d["gap"][-1] == pytest.approx(1e-3, rel=1e-9)
    # Issue 3: melt mass within 0.5 % (measured -4.1e-7)
    assert abs(drift) < 5e-3, drift


@pytest.mark.slow
def test_axisymmetric_force_and_mass(tmp_path, foam_env):
    d, RbyH, flat, cap, drift = run_case(tmp_path, foam_env)
    sel = RbyH >= 10
    assert sel.sum() > 50
    # Band: measured -16.5 % to -15.1 % for R/h >= 10 on the default mesh
    # (README, Measured): the end effect of the free front plus the air
    # trapped in the tool cell row, as in stefanPlanar; the band (+-2 %
    # around it) catches regressions.  Against the cap-corrected form:
    # -0.3 % at R/h = 10 to -8.3 % at R/h = 17
    assert flat[sel].max() < -0.13, flat[sel].max()
    assert flat[sel].min() > -0.19, flat[sel].min()
    assert cap[sel].max() < 0.02 and cap[sel].min() > -0.11, \
        (cap[sel].min(), cap[sel].max())
    # Issue 3: melt mass within 0.5 % (measured -2.9e-7)
    assert abs(drift) < 5e-3, drift
