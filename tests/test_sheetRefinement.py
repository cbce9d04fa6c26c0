"""Adaptive sheet refinement (issue 6, Dong et al. section 2.6): refineSheet on
an analytic folded sheet, a roof of two planes meeting at the ridge x = 0
at 10 degrees (each half tilted by 5 degrees), 10 x 4 quads.  Only the
faces on either side of the ridge turn by more than 7 degrees to a
neighbour; the mid-edge nodes of a plane face lie on the plane, so that
every refined node must be on the roof to round-off; the sheet volume
sum(h0 A0) is unchanged.  The membrane starts at rest on the roof (no
load), so that its state is the reference one."""

import math
import pathlib
import re
import shutil
import subprocess

import numpy as np
import pytest

from formflow.foamcase import read_list  # noqa: E402
from formflow.studies import load_dat  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]
CASE = REPO/"tutorials"/"membraneFormingFoam"/"acrylicContainer"
BIN = REPO/"platforms"/"linux64GccDPInt32Opt"/"bin"

HX = 0.125              # half-length of the sheet [m]
HY = 0.055              # half-width [m]
HALF = math.radians(5)  # tilt of each half: 10 degrees across the ridge
NX, NY = 5, 4           # faces per half along x, along y

pytestmark = pytest.mark.skipif(
    not (BIN/"refineSheet").exists(), reason="refineSheet not built")


def roofZ(x):
    return math.tan(HALF)*(HX - np.abs(x))


BLOCKMESH = """FoamFile {{ version 2.0; format ascii; class dictionary;
    object blockMeshDict; }}
convertToMeters 1;
vertices
(
    (-{hx} -{hy} -0.003) (0 -{hy} {zt}) (0 {hy} {zt}) (-{hx} {hy} -0.003)
    (-{hx} -{hy} 0) (0 -{hy} {z}) (0 {hy} {z}) (-{hx} {hy} 0)
    ({hx} -{hy} -0.003) ({hx} {hy} -0.003) ({hx} -{hy} 0) ({hx} {hy} 0)
);
blocks
(
    hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1)
    hex (1 8 9 2 5 10 11 6) ({nx} {ny} 1) simpleGrading (1 1 1)
);
boundary
(
    sheet {{ type patch; faces ((4 5 6 7) (5 10 11 6)); }}
    back {{ type patch; faces ((0 3 2 1) (1 2 9 8)); }}
    clamp
    {{
        type patch;
        faces ((0 1 5 4) (1 8 10 5) (8 9 11 10) (9 2 6 11) (2 3 7 6)
               (3 0 4 7));
    }}
);
"""


def sh(env, cwd, *args, check=True):
    proc = subprocess.run(list(args), cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=300)
    if check:
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


def setEntry(env, case, entry, value, file="constant/membraneProperties"):
    sh(env, case, "foamDictionary", file, "-entry", entry, "-set", value)


def readEvents(case):
    """postProcessing/refinement/faces.dat of refineSheet, one dict per
    event (studies.load_dat)."""
    d = load_dat(case/"postProcessing"/"refinement"/"faces.dat")
    return [dict(zip(d, row)) for row in zip(*d.values())]


@pytest.fixture
def roofCase(foam_env, tmp_path):
    """The container case on the 10 x 4 roof, no tools, no load; one step
    of membraneFormingFoam written (the state at rest)."""
    case = tmp_path/"roof"
    shutil.copytree(CASE, case, ignore=lambda d, names: [
        n for n in names if re.fullmatch(r"[0-9.e-]+", n)
        or n in ("VTK", "postProcessing") or n.startswith("log.")])
    H = HX*math.tan(HALF)
    (case/"system"/"blockMeshDict").write_text(BLOCKMESH.format(
        hx=HX, hy=HY, z=H, zt=H - 0.003, nx=NX, ny=NY))
    shutil.copytree(case/"0.orig", case/"0")
    sh(foam_env, case, "blockMesh")
    sh(foam_env, case, "makeFaMesh")
    sh(foam_env, case, "foamDictionary", "constant/membraneProperties",
       "-entry", "tools", "-remove")
    setEntry(foam_env, case, "pressure", "constant 0")
    runTo(foam_env, case, 1e-5)
    return case


def runTo(env, case, endTime, *args):
    """membraneFormingFoam from the latest time to endTime, written there
    (the write interval counts from the start time)"""
    start = float(latestTime(case).name) if any(
        re.fullmatch(r"[0-9.e-]+", d.name) and d.name != "0"
        for d in case.iterdir()) else 0.0
    for entry, value in (("startFrom", "latestTime"),
                         ("endTime", repr(endTime)),
                         ("writeInterval", repr(endTime - start))):
        setEntry(env, case, entry, value, "system/controlDict")
    return sh(env, case, "membraneFormingFoam", "-noRefinement",
              *args).stdout


def latestTime(case):
    return max((d for d in case.iterdir()
                if re.fullmatch(r"[0-9.e-]+", d.name) and d.name != "0"),
               key=lambda d: float(d.name))


def test_fold_refinement(foam_env, roofCase):
    case = roofCase
    t1 = latestTime(case)
    top0 = read_list(case/"constant"/"polyMesh"/"points")
    d = top0[:, 2] - roofZ(top0[:, 0])
    assert np.minimum(abs(d), abs(d + 0.003)).max() < 1e-12
    assert (abs(d) < 1e-12).sum() == (2*NX + 1)*(NY + 1)

    # Event 1: the 2 x 4 faces along the ridge (10 > 7 degrees), 40 -> 64
    # faces; nodes 55 + 8 centres + 22 mid-edge nodes
    log = sh(foam_env, case, "refineSheet", "-latestTime").stdout
    ev = readEvents(case)[-1]
    assert ev["facesBefore"] == 2*NX*NY
    assert ev["marked"] == 2*NY
    assert ev["facesAfter"] == 2*NX*NY + 3*2*NY
    assert ev["nodesAfter"] == (2*NX + 1)*(NY + 1) + 2*NY + 22
    # Volume sum(h0 A0) and sum(h A): unchanged (plane faces: exact)
    assert ev["V0After"] == pytest.approx(ev["V0Before"], rel=1e-12)
    assert ev["VAfter"] == pytest.approx(ev["VBefore"], rel=1e-9)
    assert ev["V0Before"] == pytest.approx(
        2*HY*2*HX/math.cos(HALF)*0.003, rel=1e-9)
    assert "mapped areaScalarField h" in log

    # The refined mid-surface: every node on the roof; the neighbours of
    # the split faces are pentagons (one mid-edge node), the rest quads
    mesh = t1/"polyMesh"
    pts = read_list(mesh/"points")
    nNodes = int(ev["nodesAfter"])
    top = pts[:nNodes]
    # (points written with writePrecision 10: 1e-11 m on 0.1 m)
    assert np.abs(top[:, 2] - roofZ(top[:, 0])).max() < 1e-10
    faces = read_list(mesh/"faces")
    start = int(read_list(mesh/"boundary")["sheet"]["startFace"])
    sheet = faces[start:start + int(ev["facesAfter"])]
    sizes = np.bincount([len(f) for f in sheet])
    assert sizes[5] == 2*NY and sizes[4] == len(sheet) - 2*NY
    assert (t1/"faMesh"/"faceLevel").is_file()
    assert (t1/"polyMesh"/"points0").is_file()

    # Restart on the refined sheet: the solver builds its 64 faces, the
    # pentagons fanned from their mid-edge node (no degenerate triangle)
    out = runTo(foam_env, case, 2e-5)
    assert "Membrane elements: %d faces" % ev["facesAfter"] in out
    assert "Refined sheet: forces recomputed" in out
    vol = [float(v) for v in re.findall(r"sheet volume (\S+) m3", out)]
    assert vol[-1] == pytest.approx(ev["V0Before"], rel=1e-6)

    # Event 2: the level-1 children along the ridge, 16 of them; event 3:
    # none (maxLevel 2 reached)
    sh(foam_env, case, "refineSheet", "-latestTime")
    ev2 = readEvents(case)[-1]
    assert ev2["marked"] == 4*NY
    assert ev2["facesAfter"] == ev["facesAfter"] + 3*4*NY
    assert ev2["V0After"] == pytest.approx(ev["V0Before"], rel=1e-12)
    t2 = latestTime(case)
    top = read_list(t2/"polyMesh"/"points")[:int(ev2["nodesAfter"])]
    assert np.abs(top[:, 2] - roofZ(top[:, 0])).max() < 1e-10
    out = runTo(foam_env, case, 3e-5)
    assert "Membrane elements: %d faces" % ev2["facesAfter"] in out
    log = sh(foam_env, case, "refineSheet", "-latestTime").stdout
    assert "Nothing to refine" in log
    assert len(readEvents(case)) == 2


@pytest.mark.parametrize("entry,value,marked", [
    ("maxAngle", "12", 0),      # 10 degrees < 12: nothing to split
    ("maxAngle", "9", 2*NY),
    ("maxLevel", "0", 0),
])
def test_fold_criterion(foam_env, roofCase, entry, value, marked):
    setEntry(foam_env, roofCase, "refinement/" + entry, value)
    log = sh(foam_env, roofCase, "refineSheet", "-latestTime").stdout
    assert re.search(r"marked above .*: %d\n" % marked, log), log[-800:]


@pytest.mark.parametrize("entry,value", [
    ("maxAngle", "-1"), ("maxAngle", "120"), ("maxLevel", "-1"),
    ("checkInterval", "-0.1")])
def test_bad_refinement_entries(foam_env, roofCase, entry, value):
    setEntry(foam_env, roofCase, "refinement/" + entry, value)
    for app in (["refineSheet", "-latestTime"], ["membraneFormingFoam"]):
        proc = sh(foam_env, roofCase, *app, check=False)
        assert proc.returncode != 0
        err = proc.stdout + proc.stderr
        assert "FOAM FATAL IO ERROR" in err and entry in err
        assert "membraneProperties" in err


def test_solver_event(foam_env, roofCase):
    """With refinement on, the solver finds the ridge at its first check
    (at the first write time) and stops there, the time written for
    refineSheet; the Allrun loop's restart keeps the write grid."""
    case = roofCase
    setEntry(foam_env, case, "endTime", "0.4", "system/controlDict")
    setEntry(foam_env, case, "writeInterval", "1e-5", "system/controlDict")
    setEntry(foam_env, case, "refinement/checkInterval", "0")
    t1 = latestTime(case)
    out = sh(foam_env, case, "membraneFormingFoam").stdout
    t2 = latestTime(case)
    assert float(t2.name) > float(t1.name)
    assert "Time = %s: written" % t2.name in out
    assert "Refinement event at time %s: %d of %d faces" % (
        t2.name, 2*NY, 2*NX*NY) in out
    assert (t2/"uniform"/"membraneState").is_file()
    sh(foam_env, case, "refineSheet", "-latestTime")
    assert readEvents(case)[-1]["facesAfter"] == 2*NX*NY + 3*2*NY
    # The restart on the refined sheet: its first write (the criterion
    # still holds across the ridge at level 1 < maxLevel: the next event)
    out = sh(foam_env, case, "membraneFormingFoam").stdout
    assert "Membrane elements: %d faces" % (2*NX*NY + 3*2*NY) in out
    t3 = latestTime(case)
    assert float(t3.name) > float(t2.name)
    assert "Refinement event at time %s: %d of %d faces" % (
        t3.name, 4*NY, 2*NX*NY + 3*2*NY) in out
