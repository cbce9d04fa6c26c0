"""The GMT hat section (tutorials/processChains/hatSection, Doerr et al. section 3).

Fast: the geometry of python/formflow/hatGeometry.py (the committed flow mesh
is its output, the cavity area against the blockMesh cell volumes, the tool
solids' volumes, the 10 mm flow length of the design).

Default tier: the flow stage on a synthetic formed sheet (the blank laid on
the lower tool with cold skins, hatGeometry.syntheticSheet: the forming
result's shape without its 5 min run): blockMesh, mapFormingToFlow,
squeezeFlowFoam 8.0-8.9 s, plotHatSection; regression bands on the mapped
volume, fill fraction, max X, press force peak, melt mass and temperatures.
About 1 min.

Slow tier (--full): the whole coarse chain, hatSection/Allrun (forming,
mapping, flow, plots) in under 10 min, with bands on the same numbers; a
smoke test of the fine (3D) variant, hatSection/Allrun -fine with a few
steps of each stage (about 2 min).
"""

import json
import os
import pathlib
import re
import shutil
import sys
import time

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import REPO, run_app

from formflow import hatGeometry  # noqa: E402
from formflow import sheetio  # noqa: E402
from formflow.foamcase import get_entry, read_internal  # noqa: E402

TUTORIAL = REPO / "tutorials" / "processChains" / "hatSection"
PLOT = REPO / "scripts" / "plotHatSection"
DEPTH = 5e-3                  # flow mesh: one cell from y = -2.5 to 2.5 mm
T_TOOL, T_BLANK = 423.15, 560.45


def shoelace(poly):
    x, z = np.asarray(poly)[:, 0], np.asarray(poly)[:, 1]
    return 0.5*abs(float(np.dot(x, np.roll(z, -1))
                         - np.dot(z, np.roll(x, -1))))


# ---------------------------------------------------------------------------
# Geometry (fast)
# ---------------------------------------------------------------------------

def test_flow_length_is_the_papers():
    """The blank centred on the crown ends 10 mm short of each cavity end
    (the paper's flow length), and the blank overfills the closed cavity
    by less than 1 %."""
    assert hatGeometry.flowLength() == pytest.approx(0.0100, abs=5e-5)
    p = hatGeometry.DEFAULTS
    blank = p["blankWidth"]*p["blankThickness"]
    cavity = hatGeometry.cavityArea(0.0)
    assert 1.0 < blank/cavity < 1.01


def test_committed_mesh_is_the_generators():
    committed = (TUTORIAL / "flow" / "system" / "blockMeshDict").read_text()
    assert committed == hatGeometry.blockMeshDict()


def test_cavity_area_against_blockMesh(tmp_path, foam_env):
    """Sum of the cell volumes of the flow mesh = cavity area at d =
    0.25 mm (shoelace of the two profiles) times the depth; 8 cells
    across, about 1 mm along."""
    case = tmp_path / "flow"
    shutil.copytree(TUTORIAL / "flow", case)
    run_app(foam_env, ["blockMesh"], case)
    shutil.copytree(case / "0.orig", case / "8")
    run_app(foam_env, ["postProcess", "-func", "writeCellVolumes",
                       "-time", "8"], case, log="log.writeCellVolumes")
    V = read_internal(case / "8" / "V")
    area = hatGeometry.cavityArea(0.25e-3)
    assert V.sum()/DEPTH == pytest.approx(area, rel=1e-9)
    # The vertical gap on the flanges is the blank thickness at d
    assert area == pytest.approx(
        hatGeometry.cavityArea(0.0)
        + 0.25e-3*2*hatGeometry.lowerProfile()[-1, 0], rel=1e-9)
    n = sum(b[4] for b in hatGeometry.blockMeshBlocks())
    assert len(V) == 8*n
    assert 0.9e-3 < hatGeometry.developedLength(
        hatGeometry.lowerProfile())/n < 1.1e-3


@pytest.mark.parametrize("which", ["lower", "upper"])
def test_tool_solid_volumes(tmp_path, which):
    """The STL tool solids are closed with outward normals: their volume
    (divergence theorem, also after writing and reading the STL) is the
    cross-section area times the extrusion width."""
    width = 0.005
    d = 0.25e-3
    p = hatGeometry.DEFAULTS
    tris = hatGeometry.toolSolid(which, displacement=d, width=width)
    if which == "lower":
        prof = hatGeometry._extend(hatGeometry.lowerProfile(), p["margin"])
        cap = -p["wall"]
    else:
        prof = hatGeometry._extend(hatGeometry.upperProfile(d), p["margin"])
        cap = prof[:, 1].max() + p["wall"]
    poly = np.vstack([prof, [(prof[-1, 0], cap), (prof[0, 0], cap)]])
    expected = shoelace(poly)*(width + 2*p["margin"])
    assert hatGeometry.solidVolume(tris) == pytest.approx(expected,
                                                           rel=1e-12)
    stl = tmp_path / (which + ".stl")
    hatGeometry.writeSTL(stl, tris, which)
    verts = np.array([[float(v) for v in line.split()[1:]]
                      for line in stl.read_text().splitlines()
                      if line.strip().startswith("vertex")])
    back = verts.reshape(-1, 3, 3)
    assert hatGeometry.solidVolume(list(back)) == pytest.approx(
        expected, rel=1e-8)


def test_synthetic_sheet_fits_the_cavity():
    """The synthetic formed sheet lies in the cavity at d = 0.25 mm: on
    the lower tool, at most the normal gap thick, 335 mm long."""
    pts, faces, data = hatGeometry.syntheticSheet()
    sheetio.check_sheet(pts, faces, data)
    xz = pts[:len(pts)//2][:, [0, 2]]
    assert hatGeometry.developedLength(xz) == pytest.approx(
        hatGeometry.DEFAULTS["blankWidth"], rel=1e-9)
    assert np.all(data["h"] <= hatGeometry.DEFAULTS["blankThickness"])
    Tl = data["Tlayers"]
    assert np.all((Tl > T_TOOL) & (Tl < T_BLANK))
    # cold skins, hot core; the lower side (longer contact) colder
    assert Tl[0, 0] < Tl[0, -1] < Tl[0, Tl.shape[1]//2]


# ---------------------------------------------------------------------------
# Flow stage on the synthetic sheet (default tier)
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def synthetic_run(tmp_path_factory, foam_env):
    top = tmp_path_factory.mktemp("hatSection")
    pts, faces, data = hatGeometry.syntheticSheet()
    sheet = sheetio.sheet_path(top / "forming", 8, existing=False)
    sheet.parent.mkdir(parents=True)
    sheetio.write_sheet(sheet, pts, faces, data)
    shutil.copytree(TUTORIAL / "flow", top / "flow")
    start = time.perf_counter()
    run_app(foam_env, ["./Allrun"], top / "flow", log="log.Allrun")
    wall = time.perf_counter() - start
    run_app(foam_env, ["python3", str(PLOT), str(top)], top,
            log="log.plotHatSection")
    summary = json.loads((top / "results" / "summary.json").read_text())
    return top, summary, wall


def test_synthetic_mapping_volume(synthetic_run):
    _, r, _ = synthetic_run
    assert abs(r["mappedVolumeError"]) < 0.01
    assert r["sheetVolume_m3"] == pytest.approx(
        float(np.sum(hatGeometry.syntheticSheet()[2]["h"]
                     * 2.5e-3*DEPTH)), rel=0.02)


def test_synthetic_fill_and_flow_length(synthetic_run):
    """The squeeze fills the cavity but for the ends (the melt is
    compressed and cooled: measured 0.9887, 8.7 mm of flow at each end,
    1.3 mm short of the vents), symmetric."""
    _, r, _ = synthetic_run
    assert 0.98 < r["fillFraction"] < 0.995
    for side in ("Left", "Right"):
        assert 7.0 < r["flowLength%s_mm" % side] < 10.5
        assert r["front%s0_mm" % side] == pytest.approx(10.0, abs=0.6)
    assert r["flowLengthLeft_mm"] == pytest.approx(r["flowLengthRight_mm"],
                                                   abs=0.3)
    # The biggest unfilled regions are at the two cavity ends
    ends = [u["where"] for u in r["unfilled"][:2]]
    assert any("left cavity end" in w for w in ends)
    assert any("right cavity end" in w for w in ends)


def test_synthetic_crystallinity_force_mass(synthetic_run):
    """Measured: max X 0.0196 (paper X <= 0.15), press force peak
    3.82e6 N at the end of the squeeze (the 0.95 m part), melt mass
    +6.5e-5."""
    _, r, _ = synthetic_run
    assert 0.005 < r["maxX"] < 0.15
    assert r["peakForce_N"] == pytest.approx(3.82e6, rel=0.15)
    assert r["peakForceTime_s"] > 8.85
    assert r["finalGap_mm"] == pytest.approx(3.75, abs=1e-6)
    assert abs(r["meltMassChange"]) < 1e-3


def test_synthetic_temperatures(synthetic_run):
    """The melt cools towards the tools (150 C) at its surfaces, the core
    stays hot; nothing leaves [T_tool, T_blank]."""
    _, r, _ = synthetic_run
    for key in ("0", "End"):
        assert T_TOOL < r["meltTmin%s_K" % key] < r["meltTmax%s_K" % key] \
            < T_BLANK
        assert r["meltTsurface%s_K" % key] < r["meltTcore%s_K" % key] - 20
    assert r["meltTsurfaceEnd_K"] < r["meltTsurface0_K"]
    assert r["meltTmaxEnd_K"] < r["meltTmax0_K"]


def test_synthetic_outputs(synthetic_run):
    top, _, wall = synthetic_run
    for name in ("summary.csv", "summary.txt", "T_throughThickness.png",
                 "pressForce.png", "X_end.png", "alpha_end.png"):
        assert (top / "results" / name).stat().st_size > 0
    assert wall < 240


# ---------------------------------------------------------------------------
# The whole coarse chain (slow tier)
# ---------------------------------------------------------------------------

@pytest.mark.slow
def test_coarse_chain(tmp_path, foam_env):
    """hatSection/Allrun: forming, mapping (1 % band), flow, plots, under
    10 minutes; the paper's qualitative results: surfaces cooled towards
    150 C, hot core, X <= 0.15, about 10 mm of flow."""
    top = tmp_path / "hatSection"
    shutil.copytree(TUTORIAL, top, ignore=shutil.ignore_patterns(
        "[1-9]*", "log.*", "postProcessing", "results"))
    run_app(foam_env, ["./Allclean"], top, log="log.Allclean")
    start = time.perf_counter()
    run_app(foam_env, ["./Allrun"], top, log="log.Allrun", timeout=1200)
    wall = time.perf_counter() - start
    r = json.loads((top / "results" / "summary.json").read_text())
    # Budget: 10 min on 2 cores.  The solvers' CPU time is the part that
    # does not depend on the load of the machine (measured: 268 s forming
    # and 15 s flow, 746 s wall with other jobs running)
    cpu = 0.0
    for log in (top / "forming" / "log.membraneFormingFoam",
                top / "flow" / "log.squeezeFlowFoam"):
        cpu += float(re.findall(r"ExecutionTime = (\S+) s",
                                log.read_text())[-1])
    assert cpu < 480
    assert wall < 1200
    assert abs(r["mappedVolumeError"]) < 0.01
    # Bands around the run of 15 Dec 2026 with the melt-mass alpha
    # equation (fill 0.9840, max X 0.149, mean X 0.011, peak force
    # 4.45e6 N, flow 4.3 mm to 2.4 mm short of the cavity ends); with the
    # incompressible interface air, air stayed under the upper tool and
    # gave 0.9744, 5.68e6 N and 6.7 mm of flow to the vents.  The forming
    # with bending and no damping (issue 18, 17 Dec 2026): fill 0.9931,
    # max X 0.109, mean X 0.0018, peak force 3.22e6 N, flow 7.2 mm to
    # 0.75 mm short of the ends (the damped membrane of the same code:
    # 0.9849, 0.149, 0.0113, 4.32e6 N, 4.5 mm): the stiff sheet bridges
    # the lower tool's corners in the drop, 94 of 134 faces keep their
    # bottom above 470 K (none of the membrane's), the hotter melt flows
    # further at a lower force
    assert 0.975 < r["fillFraction"] < 0.995
    # the paper: X <= 0.15; measured 0.109 (membrane 0.149 at the
    # crown's lower surface)
    assert 0.08 < r["maxX"] < 0.2 and r["meanX"] < 0.05
    for side in ("Left", "Right"):
        assert 3.0 < r["flowLength%s_mm" % side] < 13.0
    # the unfilled regions are the two cavity ends (the paper's minor
    # unfilled areas at the part edges), no air under the upper tool
    ends = [u["where"] for u in r["unfilled"][:2]]
    assert any("left cavity end" in w for w in ends), r["unfilled"]
    assert any("right cavity end" in w for w in ends), r["unfilled"]
    assert r["sheetTlowerSurface_K"][1] < r["sheetTcore_K"][1] - 20
    assert r["meltTsurfaceEnd_K"] < r["meltTcoreEnd_K"] - 20
    assert T_TOOL < r["meltTminEnd_K"] and r["meltTmaxEnd_K"] < T_BLANK
    assert 2.5e6 < r["peakForce_N"] < 8.0e6
    assert abs(r["meltMassChange"]) < 1e-3


# ---------------------------------------------------------------------------
# The fine (3D) variant: a few steps of each stage (slow tier)
# ---------------------------------------------------------------------------

NONFINITE = re.compile(r"\b(nan|-?inf)\b", re.IGNORECASE)


def test_fine_flow_mesh_generator():
    """The fine flow mesh: the coarse cross-section extruded over the
    950 mm part in 95 cells, 6 across the gap, about 2 mm along; its y
    ends are vents (no empty patch)."""
    text = hatGeometry.blockMeshDict(dAlong=2e-3, nAcross=6, depth=0.95,
                                     nY=95)
    mesh = FoamFile.loads(text)
    blocks = [list(mesh["blocks"][i + 2])
              for i, word in enumerate(mesh["blocks"])
              if isinstance(word, str) and word == "hex"]
    assert len(blocks) == 5
    assert all(b[1:] == [6, 95] for b in blocks)
    assert sum(b[0] for b in blocks) == 176
    assert "empty" not in text
    patches = dict(mesh["boundary"])
    for name in ("ventLeft", "ventRight", "ventFront", "ventBack"):
        assert patches[name]["type"] == "patch", name
    # the 3D synthetic sheet: 67 x 190 faces of 5 mm, the blank's volume
    pts, faces, data = hatGeometry.syntheticSheet(width=0.95, dFace=5e-3,
                                                  nY=190)
    sheetio.check_sheet(pts, faces, data)
    assert len(faces) == 190*(len(pts)//191 - 1)
    assert np.ptp(pts[:, 1]) == pytest.approx(0.95, rel=1e-12)


@pytest.mark.slow
def test_fine_smoke(tmp_path, foam_env):
    """hatSection/Allrun -fine with a few steps of each stage: the whole
    335 x 950 mm blank (67 x 190 faces of 5 mm) formed for 0.002 s (the
    implicit fine case: 6 steps from 1e-4 s, growing 1.5x, each
    converged), the 3D synthetic sheet mapped onto the 100320-cell flow mesh
    (mapped volume within 1 % of the sheet's), the squeeze for 2 steps
    (to 8.002 s); every field finite and bounded, the plots of the 3D
    case written."""
    top = tmp_path / "hatSection"
    shutil.copytree(TUTORIAL, top, ignore=shutil.ignore_patterns(
        "[1-9]*", "0", "log.*", "postProcessing", "results", "triSurface",
        "polyMesh"))
    start = time.perf_counter()
    run_app(foam_env, ["./Allrun", "-fine", "-formingEnd", "0.002",
                       "-flowEnd", "8.002"], top, log="log.Allrun",
            timeout=600)
    wall = time.perf_counter() - start
    fine = top / "fine"

    # Forming: the whole blank, no plane strain, finite
    log = (fine / "forming" / "log.membraneFormingFoam").read_text()
    with pytest.raises(KeyError):
        get_entry(fine / "forming" / "constant" / "membraneProperties",
                  "planeStrainDirection")
    steps = int(re.findall(r"(\d+) steps, sheet volume", log)[-1])
    # (250 explicit steps before the fine case went implicit)
    assert steps >= 5
    assert "NOT CONVERGED" not in log
    pts, faces, data = sheetio.read_sheet(
        sheetio.sheet_path(fine / "forming", "0.002"))
    assert len(faces) == 67*190
    assert np.all(np.isfinite(pts))
    assert np.ptp(pts[:, 0]) == pytest.approx(0.335, rel=1e-3)
    assert np.ptp(pts[:, 1]) == pytest.approx(0.95, rel=1e-3)
    for name in ("h", "T"):
        v = np.asarray(data[name], dtype=float)
        assert np.all(np.isfinite(v)), name
    assert np.all(np.abs(np.asarray(data["h"]) - 0.004) < 1e-4)
    assert np.all((np.asarray(data["T"]) > T_TOOL)
                  & (np.asarray(data["T"]) <= T_BLANK + 1e-6))

    # Mapping: within 1 % of the sheet volume (the sheet: 335 mm x
    # 950 mm x h)
    mlog = (fine / "flow" / "log.mapFormingToFlow").read_text()
    err = float(re.search(r"relative difference\s+(\S+)", mlog).group(1))
    assert abs(err) < 0.01
    sheetV = float(re.search(r"sheet volume\s+(\S+) m3", mlog).group(1))
    _, _, sdata = hatGeometry.syntheticSheet(width=0.95, dFace=5e-3,
                                             nY=190)
    assert sheetV == pytest.approx(0.335*0.95*float(np.mean(sdata["h"])),
                                   rel=0.01)

    # Flow: the 3D mesh, a few steps, finite and bounded fields
    blog = (fine / "flow" / "log.blockMesh").read_text()
    assert int(re.search(r"nCells: (\d+)", blog).group(1)) == 100320
    flog = (fine / "flow" / "log.squeezeFlowFoam").read_text()
    assert len(re.findall(r"^Time = ", flog, re.M)) >= 2
    assert "FOAM FATAL" not in flog
    tEnd = fine / "flow" / "8.002"
    for name in ("U", "p", "T", "alpha.melt"):
        text = (tEnd / name).read_text()
        assert not NONFINITE.search(text), name
    alpha = read_internal(tEnd / "alpha.melt")
    T = read_internal(tEnd / "T")
    assert len(alpha) == 100320
    # bounded (MULES of the compressible melt: measured -8e-21, 1 + 3.4e-5)
    assert alpha.min() > -1e-6 and alpha.max() < 1 + 1e-3
    assert T.min() > T_TOOL - 1 and T.max() < T_BLANK + 1
    # the melt of the mapped sheet is still there
    V = read_internal(tEnd / "V")
    assert float(np.sum(alpha*V)) == pytest.approx(sheetV, rel=0.02)

    r = json.loads((fine / "results" / "summary.json").read_text())
    assert r["nY"] == 95 and r["nAcross"] == 6
    assert r["depth_m"] == pytest.approx(0.95, rel=1e-9)
    for name in ("X_end.png", "alpha_end.png", "T_throughThickness.png",
                 "pressForce.png", "formedBlank.png", "fillPattern.png",
                 "fibreOrientation_end.png"):
        assert (fine / "results" / name).stat().st_size > 0
    # The fronts at every written time (8 and 8.002), the fill growing as
    # the press closes; the fibres' largest eigenvalue an eigenvalue of an
    # orientation tensor (1/3 <= lambda <= 1)
    assert [f["time"] for f in r["fronts"]] == ["8", "8.002"]
    assert r["fronts"][1]["fill"] >= r["fronts"][0]["fill"] - 1e-9
    lo, mean, hi = r["lambdaMaxEnd"]
    assert 1/3 - 1e-9 <= lo <= mean <= hi <= 1 + 1e-9
    # 2 ranks (Allrun -fine's default: all cores) and the .vtu for ParaView
    assert "Running squeezeFlowFoam (2 processes)" in \
        (top / "log.Allrun").read_text() or os.cpu_count() == 1
    assert len(list((fine / "flow" / "VTK").glob("*/internal.vtu"))) == 2
    # Measured: 3.3 s forming and 63 s flow CPU (startup included), 258 s
    # wall with the 2 cores shared by other jobs
    cpu = sum(float(re.findall(r"ExecutionTime = (\S+) s", t)[-1])
              for t in (log, flog))
    assert cpu < 180
    assert wall < 600
