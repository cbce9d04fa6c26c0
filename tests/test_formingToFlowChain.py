"""The forming-to-flow hand-over: membraneFormingFoam writes the neutral
sheet file at each write time, and mapFormingToFlow maps it onto a flow
mesh with the sheet's volume.

Case: the circular inflation tutorial (Mooney-Rivlin disc, a = 0.1 m,
h0 = 2 mm), about 2 s to run.
"""

import pathlib
import re
import shutil
import sys

import numpy as np
import pytest

from conftest import REPO, run_app
from test_mapFormingToFlow import box_case, mapped_volume

from formflow import sheetio  # noqa: E402


def polygon_areas(points, faces):
    areas = []
    for f in faces:
        p = points[list(f)]
        c = p.mean(axis=0)
        a = 0.0
        for i in range(len(f)):
            a += 0.5 * np.linalg.norm(np.cross(p[i] - c, p[(i + 1) % len(f)]
                                               - c))
        areas.append(a)
    return np.array(areas)


@pytest.fixture(scope="module")
def inflated(tmp_path_factory, foam_env):
    case = tmp_path_factory.mktemp("chain") / "circularInflation"
    shutil.copytree(
        REPO / "tutorials" / "membraneFormingFoam" / "inflationVerification",
        case)
    run_app(foam_env, ["./Allrun"], case, log="log.Allrun")
    times = [sheetio.sheet_path(case, t) for t in sheetio.sheet_times(case)]
    return case, times


def sheet_volume(path):
    points, faces, data = sheetio.read_sheet(path)
    return float(np.sum(data["h"] * polygon_areas(points, faces))), points


def test_sheet_written_at_every_write_time(inflated):
    case, times = inflated
    log = (case / "log.membraneFormingFoam").read_text()
    written = re.findall(r"Time = (\S+): written", log)
    assert len(times) == len(written) and len(times) >= 2
    # The file's volume is the one the solver reports: 6 printed digits,
    # and areas of warped quads differ by about 4e-5 between the fan
    # triangulation used here and the finite-area face areas
    reported = [float(v) for v in re.findall(r"sheet volume (\S+) m3", log)]
    for path, vol in zip(times, reported):
        assert sheet_volume(path)[0] == pytest.approx(vol, rel=1e-4)


def test_sheet_outside_time_directories(inflated, foam_env):
    """The sheet file lives in postProcessing/sheet/<time>/ (not in the
    time directories, where foamToVTK took it for a field and warned at
    every time): foamToVTK converts every forming time without a warning."""
    case, times = inflated
    assert all(p.parent.parent == case / "postProcessing" / "sheet"
               for p in times)
    assert not list(case.glob("[0-9]*/sheet.vtk"))
    log = run_app(foam_env, ["foamToVTK"], case, log="log.foamToVTK").stdout
    # (the old place gave 'Reading ".../sheet.vtk" ... not the keyword
    # 'FoamFile'' at each time)
    assert "sheet.vtk" not in log and "FoamFile" not in log, log[-2000:]
    assert "Boundary  : " in log


def test_sheet_volume_conserved(inflated):
    """Incompressible law: the sheet file conserves the material volume
    within 0.5% (issue 4 band) from the first to the last write."""
    _, times = inflated
    v0, _ = sheet_volume(times[0])
    v1, points = sheet_volume(times[-1])
    assert abs(v1 / v0 - 1) < 5e-3
    # and the sheet did inflate: the pole rose by more than 10 thicknesses
    assert points[:, 2].max() - points[:, 2].min() > 0.02


def test_map_inflated_sheet(inflated, tmp_path, foam_env):
    """The inflated bubble mapped onto a box mesh: melt volume within 1%
    of the sheet volume (issue 5 band at the default sampling)."""
    _, times = inflated
    sheet = times[-1]
    v_sheet, points = sheet_volume(sheet)
    lo = points.min(axis=0) - 0.005
    hi = points.max(axis=0) + 0.005
    # 2.5 mm cells: coarser than a tenth of the bubble, with the sheet
    # (about 1.5 mm) thinner than a cell
    n = [max(int(round((hi[i] - lo[i]) / 0.0025)), 1) for i in range(3)]
    flow = box_case(tmp_path / "flow", foam_env, lo, hi, n)
    proc = run_app(foam_env, ["mapFormingToFlow", str(times[-1].parent),
                              "-sheet", str(sheet)], flow)
    mapped, reported = mapped_volume(proc.stdout)
    assert reported == pytest.approx(v_sheet, rel=1e-4)
    assert abs(mapped / v_sheet - 1) < 0.01
