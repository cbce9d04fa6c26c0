"""The acrylic thermoforming tutorials (issue 6): their pre-processing
(sheet mesh, faMesh, mould STL) and the free-bubble run, which needs no
tool.  The cup and container runs wait for the solver's tools, contact
and refinement (see the tutorials' README.md)."""

import math
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[1]
TUT = REPO/"tutorials"/"membraneFormingFoam"
BIN = REPO/"platforms"/"linux64GccDPInt32Opt"/"bin"

from conftest import assert_png  # noqa: E402
from formflow import mouldGeometry as mg  # noqa: E402
from formflow import sheetResults as sr  # noqa: E402
from formflow import thermoformingTheory as tt  # noqa: E402
from formflow.foamcase import get_entry, read_list, set_entry  # noqa: E402
from formflow.studies import load_dat  # noqa: E402


def copyCase(name, tmp_path):
    dst = tmp_path/name
    shutil.copytree(TUT/name, dst)
    return dst


def sh(env, cwd, *args, timeout=900):
    proc = subprocess.run(list(args), cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout


# name, Allrun.pre arguments, faces, sheet area [m^2], h0 [m], area band
# (the O-grid's 48 straight rim edges miss 1 - sin(x)/x = 0.29 % of the
# disc, x = 2 pi/48: band 0.5 %; the rectangles are exact to Float32)
CASES = [
    ("acrylicBubble", [], 624, math.pi*0.05**2, 0.00276, 5e-3),
    ("acrylicBubble", ["-grade", "opaque"], 624, math.pi*0.05**2, 0.003,
     5e-3),
    ("acrylicCup", [], 66*66, 0.1*0.1, 0.003, 1e-6),
    ("acrylicCup", ["-grade", "transparent"], 66*66, 0.1*0.1, 0.00276,
     1e-6),
    ("acrylicContainer", [], 1000, 0.25*0.11, 0.003, 1e-6),
    ("acrylicContainer", ["-uniform"], 16000, 0.25*0.11, 0.003, 1e-6),
]


@pytest.mark.parametrize("name,args,faces,area,h0,band", CASES)
def test_allrun_pre(foam_env, tmp_path, name, args, faces, area, h0, band):
    case = copyCase(name, tmp_path)
    sh(foam_env, case, "./Allrun.pre", *args)
    sheet = sr.readSeries(case)[0]
    assert len(sheet) == faces
    # The sheet's mid-surface is the plane z = 0 (the moulds' opening)
    assert np.allclose(sheet.points[:, 2], 0, atol=1e-12)
    assert sheet.areas().sum() == pytest.approx(area, rel=band)
    assert np.allclose(sheet.field("h"), h0, rtol=1e-6)   # Float32
    grade = "transparent" if h0 < 0.0029 else "opaque"
    card = (case/"constant"/"materialProperties").read_text()
    assert "etc/materials/PMMA-%s\"" % grade in card
    log = (case/"log.makeFaMesh").read_text()
    assert "End" in log

    stls = list((case/"constant"/"triSurface").glob("*.stl")) \
        if (case/"constant"/"triSurface").is_dir() else []
    if name == "acrylicBubble":
        assert not stls
        return
    assert len(stls) == 1
    tris = mg.readSTL(stls[0])
    lo, hi = tris.reshape(-1, 3).min(axis=0), tris.reshape(-1, 3).max(axis=0)
    assert lo[2] == 0.0
    # The clamped sheet covers the opening (cup: inside the 100 mm blank)
    xy = np.abs(sheet.points[:, :2]).max(axis=0)
    if name == "acrylicCup":
        assert xy.min() > 0.030
    else:
        assert xy == pytest.approx([0.125, 0.055], abs=1e-7)
    assert "Surface is closed" in (case/"log.surfaceCheck.mould").read_text()


@pytest.mark.skipif(not (BIN/"membraneFormingFoam").exists(),
                    reason="membraneFormingFoam not built")
def test_bubble_coarse(foam_env, tmp_path):
    """Coarse free bubble, 20 kPa: the pole lies between the two
    free-bubble estimates at its own eta, the sheet volume is kept."""
    case = copyCase("acrylicBubble", tmp_path)
    bmd = case/"system"/"blockMeshDict"
    for key, old, new in (("n", 12, 6), ("nr", 10, 5)):
        assert get_entry(bmd, key) == old, key
        set_entry(bmd, key, new)
    sh(foam_env, case, "./Allrun", "-pressure", "20000", timeout=1800)
    summ = sr_csv(case/"postProcessing"/"thermoforming"/"summary.csv")
    h0, hp, eta = 0.00276, summ["hPole"][-1], summ["eta"][-1]
    assert len(sr.readSeries(case)[-1]) == 156
    # Between normal growth (thinnest) and uniform thinning at its eta
    assert h0*tt.normalGrowthPole(eta) < hp < h0*tt.uniformThinning(eta)
    # Pole height: the 624-face run gives eta = 0.350 at 20 kPa; the
    # uniform-cap estimate 0.371.  Band 10 %: the coarse mesh and the
    # estimate's uniform-thickness assumption.
    assert eta == pytest.approx(0.350, rel=0.10)
    # Sheet volume: the solver conserves it to ~1e-5 (624 faces); issue 6
    # band 0.5 %
    assert abs(summ["volumeChange"]).max() < 5e-3
    # Equibiaxial pole: strain ratio near 1 in the middle (band 10 %, the
    # middle 20 % of the radius holds a few faces of a coarse mesh)
    assert summ["strainRatio"][-1] == pytest.approx(1.0, rel=0.10)
    for png in ("thickness_stages.png", "profile.png", "strainArrows.png",
                "bubbleThickness.png"):
        assert (case/"postProcessing"/"thermoforming"/png).stat().st_size
    assert_png(case/"postProcessing"/"plots"/"energy.png")     # issue 12


def sr_csv(path):
    lines = pathlib.Path(path).read_text().splitlines()
    names = lines[0].split(",")
    data = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


@pytest.mark.skipif(not (BIN/"membraneFormingFoam").exists(),
                    reason="membraneFormingFoam not built")
def test_cup_coarse(foam_env, tmp_path):
    """Coarse cup (22 x 22 faces, opaque, 1.4 MPa, perfect stick): the
    thinnest point is in the corner, below Williams' side-wall thickness,
    the flange keeps its thickness, the two symmetry lines agree, the sheet
    volume is kept."""
    case = copyCase("acrylicCup", tmp_path)
    bmd = case/"system"/"blockMeshDict"
    for key in ("nx", "ny"):
        assert get_entry(bmd, key) == 66, key
        set_entry(bmd, key, 22)
    sh(foam_env, case, "./Allrun", "-grade", "opaque", timeout=1800)
    out = case/"postProcessing"/"thermoforming"
    cup = tt.WilliamsCup(0.030, 0.040)
    profs = {p: sr_csv(out/("cupProfile_%s.csv" % p)) for p in ("XZ", "YZ")}
    S, t = profs["XZ"]["S"], profs["XZ"]["t_t0"]
    k = int(np.argmin(t))
    # The corner: within two faces (2 x 4.5 mm) of S = Hd
    assert abs(S[k] - 0.040) < 0.0091
    # Thinner than the end of Williams' side wall (0.358), not torn
    assert 0.05 < t[k] < cup.h2
    # Regression band: 14 Dec 2026, this mesh, t/t0 = 0.218 at S = 33 mm;
    # +-15 % leaves room for solver tuning, not for a change of behaviour
    assert t[k] == pytest.approx(0.218, rel=0.15)
    # Square symmetry: the two lines are the same (paper, Figs. 12-13)
    assert np.allclose(profs["XZ"]["t_t0"], profs["YZ"]["t_t0"], rtol=1e-3)
    # Flange (outside the rim, pressed on the mould): h0 within 2 % (the
    # paper's opaque flange: 2.94 mm of 3 mm)
    last = sr.readSeries(case)[-1]
    c = last.centroids()
    flange = np.hypot(c[:, 0], c[:, 1]) > 0.036
    assert np.allclose(last.field("h")[flange], 0.003, rtol=0.02)
    # Sheet volume with the solver's element areas: issue 6 band 0.5 %
    summ = sr_csv(out/"summary.csv")
    assert abs(summ["volumeChange"]).max() < 5e-3
    assert (out/"cupThickness.png").stat().st_size > 5000
    assert_png(case/"postProcessing"/"plots"/"energy.png")     # issue 12


@pytest.mark.skipif(not (BIN/"membraneFormingFoam").exists(),
                    reason="membraneFormingFoam not built")
def test_container_coarse_no_refinement(foam_env, tmp_path):
    """The 1000-face container without refinement (-noRefinement): the
    waist is touched before the ceiling, at the times the mould was
    designed for, and the sheet volume is kept."""
    case = copyCase("acrylicContainer", tmp_path)
    sh(foam_env, case, "./Allrun.pre")
    sh(foam_env, case, "membraneFormingFoam", "-noRefinement", timeout=1800)
    sh(foam_env, case, "foamToVTK", "-finiteAreaFields")
    sh(foam_env, case, sys.executable, str(REPO/"scripts"/"plotThermoforming"),
       ".", "--kind", "container", "--z1", "0.02", "--Hc", "0.045",
       "--mould", "constant/triSurface/containerMould.stl")
    out = case/"postProcessing"/"thermoforming"
    tw, tc = sr_csv(out/"contact.csv")["firstContact"]
    # The paper's order: waist (zone A) first, then the ceiling (zone B)
    assert 0 < tw < tc
    # The ramp reaches the estimated ceiling pressure at 100 ms
    # (membraneProperties): the estimate's uniform-arc assumption, 10 %
    assert tc == pytest.approx(0.100, rel=0.10)
    # The mould's design ratio 0.875 (containerContactRatio); measured
    # 0.905 on 14 Dec 2026: band 0.05 for the cylindrical-bubble estimate
    assert tw/tc == pytest.approx(0.875, abs=0.05)
    # Regression: 96.6 ms and 106.7 ms measured (14 Dec 2026), +-5 %
    assert tw == pytest.approx(0.0966, rel=0.05)
    assert tc == pytest.approx(0.1067, rel=0.05)
    summ = sr_csv(out/"summary.csv")
    assert set(summ["nFaces"]) == {1000}
    assert abs(summ["volumeChange"]).max() < 5e-3      # issue 6: 0.5 %
    for png in ("contours_XZ.png", "contours_YZ.png", "faceCount.png"):
        assert (out/png).stat().st_size > 5000


def readRefinementEvents(case):
    """postProcessing/refinement/faces.dat of refineSheet, one dict per
    event"""
    d = load_dat(case/"postProcessing"/"refinement"/"faces.dat")
    return [dict(zip(d, row)) for row in zip(*d.values())]


def checkRefinedContainer(case, maxLevel):
    """What every refined container run must hold: volume across every
    event, levels, the plots"""
    events = readRefinementEvents(case)
    assert events
    for e in events:
        # The sheet material sum(h0 A0) is unchanged by an event (plane
        # reference: round-off); sum(h A) with the children's inherited h
        # within the 0.5 % (measured below 3e-5)
        assert e["V0After"] == pytest.approx(e["V0Before"], rel=1e-9)
        assert e["VAfter"] == pytest.approx(e["VBefore"], rel=5e-3)
        assert e["facesAfter"] == e["facesBefore"] + 3*e["split"]
    for a, b in zip(events, events[1:]):
        assert b["facesBefore"] == a["facesAfter"]
    # Levels up to maxLevel in the last refined time
    last = case/("%g" % events[-1]["time"])
    levels = read_list(last/"faMesh"/"faceLevel")
    assert len(levels) == events[-1]["facesAfter"]
    assert max(levels) == maxLevel
    out = case/"postProcessing"/"thermoforming"
    summ = sr_csv(out/"summary.csv")
    assert abs(summ["volumeChange"]).max() < 5e-3      # issue 6: 0.5 %
    assert summ["nFaces"][-1] == events[-1]["facesAfter"]
    for png in ("thickness_stages.png", "contours_XZ.png",
                "contours_YZ.png", "thickness_XZ.png", "thickness_YZ.png",
                "faceCount.png", "profile.png"):
        assert (out/png).stat().st_size > 5000
    assert_png(case/"postProcessing"/"plots"/"energy.png")     # issue 12
    cost = (case/"postProcessing"/"cost.dat").read_text()
    assert "events %d" % len(events) in cost
    return events, sr_csv(out/"contact.csv")["firstContact"]


@pytest.mark.skipif(not (BIN/"refineSheet").exists(),
                    reason="refineSheet not built")
def test_container_coarse_refined(foam_env, tmp_path):
    """The container's Allrun with refinement, coarse: LEVMAX 1, to 0.12 s
    (past the ceiling contact).  Regression bands on the face counts and
    the contact times (measured 15 Dec 2026: 1000 -> 1552 faces at the
    first event, 184 marked; 3544 faces after 11 events; waist 96.5 ms,
    ceiling 106.6 ms, as the unrefined 1000-face run)."""
    case = copyCase("acrylicContainer", tmp_path)
    sh(foam_env, case, "foamDictionary", "constant/membraneProperties",
       "-entry", "refinement/maxLevel", "-set", "1")
    sh(foam_env, case, "foamDictionary", "system/controlDict",
       "-entry", "endTime", "-set", "0.12")
    sh(foam_env, case, "./Allrun", timeout=1800)
    events, (tw, tc) = checkRefinedContainer(case, 1)
    assert events[0]["time"] == pytest.approx(0.01)
    assert events[0]["facesBefore"] == 1000
    assert events[0]["marked"] == pytest.approx(184, rel=0.05)
    assert events[-1]["facesAfter"] == pytest.approx(3544, rel=0.05)
    assert 0 < tw < tc
    assert tw == pytest.approx(0.0965, rel=0.05)
    assert tc == pytest.approx(0.1066, rel=0.05)


@pytest.mark.slow
@pytest.mark.skipif(not (BIN/"refineSheet").exists(),
                    reason="refineSheet not built")
def test_container_full_refined(foam_env, tmp_path):
    """The container's full Allrun (LEVMAX 2, 0.4 s; about 15 CPU min).
    Regression bands around the run of 15 Dec 2026 (30 events, 1000 ->
    14692 faces, waist 96.54 ms, ceiling 106.62 ms, thinnest 1.335 mm);
    the paper: 1000 -> 13656 elements, waist 88 ms, ceiling 100 ms."""
    case = copyCase("acrylicContainer", tmp_path)
    sh(foam_env, case, "./Allrun", timeout=7200)
    events, (tw, tc) = checkRefinedContainer(case, 2)
    assert events[0]["facesBefore"] == 1000
    assert events[-1]["facesAfter"] == pytest.approx(14692, rel=0.05)
    assert 0 < tw < tc
    assert tw == pytest.approx(0.09654, rel=0.05)
    assert tc == pytest.approx(0.10662, rel=0.05)
    out = case/"postProcessing"/"thermoforming"
    summ = sr_csv(out/"summary.csv")
    assert summ["hMin"][-1] == pytest.approx(0.001335, rel=0.05)
