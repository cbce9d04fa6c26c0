"""scripts/plotThermoforming on synthetic deformed sheets (issue 6).

The sheets are built with numpy on known surfaces, written in the XML
PolyData layout of `foamToVTK -finiteAreaFields` (inline base64, UInt64
headers), and the script's extracted numbers are compared with the ones
the sheets were built from.
"""

import csv
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import quad

REPO = pathlib.Path(__file__).resolve().parents[1]

from formflow import sheetResults as sr  # noqa: E402
from formflow import thermoformingTheory as tt  # noqa: E402

SCRIPT = REPO/"scripts"/"plotThermoforming"


def grid(L, M, n, m):
    """Nodes (x, y) and quad faces of [-L, L] x [-M, M], n x m faces."""
    x = np.linspace(-L, L, n + 1)
    y = np.linspace(-M, M, m + 1)
    X, Y = np.meshgrid(x, y, indexing="ij")
    nodes = np.column_stack([X.ravel(), Y.ravel()])
    idx = np.arange((n + 1)*(m + 1)).reshape(n + 1, m + 1)
    faces = [[idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]]
             for i in range(n) for j in range(m)]
    return nodes, faces


def faceCentres(nodes, faces):
    return np.array([nodes[f].mean(axis=0) for f in faces])


def readCSV(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {k: np.array([float(r[i]) for r in rows[1:]])
            for i, k in enumerate(rows[0])}


def run(case, *args):
    proc = subprocess.run([sys.executable, str(SCRIPT), str(case), *args],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def assertPNGs(out, names):
    for n in names:
        p = out/n
        assert p.is_file() and p.stat().st_size > 5000, n
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# ---------------------------------------------------------------------------

L, H, h0 = 0.05, 0.02, 2.76e-3
N = 20


def bubbleSurface(x, y, s):
    return s*H*(1 - (x/L)**2)*(1 - (y/L)**2)


def bubbleSheets():
    nodes, faces = grid(L, L, N, N)
    c0 = faceCentres(nodes, faces)
    sheets = []
    for k, s in enumerate((0.0, 1/3, 2/3, 1.0)):
        pts = np.column_stack([nodes, bubbleSurface(*nodes.T, s)])
        bump = (1 - (c0[:, 0]/L)**2)*(1 - (c0[:, 1]/L)**2)
        h = h0*(1 - 0.3*s*bump)
        l1 = 1 + 0.2*s*np.ones(len(faces))
        l2 = 1 + 0.02*s*np.ones(len(faces))
        d1 = np.tile([0.0, 1.0, 0.0], (len(faces), 1))
        sheets.append(sr.Sheet(pts, faces, dict(
            h=h, lambda1=l1, lambda2=l2, direction1=d1), time=0.1*k))
    return sheets, c0


def test_reader_roundtrip(tmp_path):
    sheets, _ = bubbleSheets()
    sr.writeSeries(tmp_path/"VTK"/"finite-area", sheets)
    back = sr.readSeries(tmp_path)
    assert [s.time for s in back] == pytest.approx([0, 0.1, 0.2, 0.3])
    # Float32 storage: 1e-7 relative
    assert np.allclose(back[-1].points, sheets[-1].points, rtol=1e-6,
                       atol=1e-9)
    assert np.allclose(back[-1].field("h"), sheets[-1].field("h"),
                       rtol=1e-6)
    # (read with the vtk package) every cell array and the faces as written
    for name in ("lambda1", "lambda2", "direction1"):
        assert np.allclose(back[-1].field(name), sheets[-1].field(name),
                           rtol=1e-6, atol=1e-7), name
    assert [list(f) for f in back[-1].faces] == \
        [list(f) for f in sheets[-1].faces]


def test_bubble(tmp_path):
    sheets, c0 = bubbleSheets()
    sr.writeSeries(tmp_path/"VTK"/"finite-area", sheets)
    log = run(tmp_path, "--kind", "bubble", "--a", str(L))
    out = tmp_path/"postProcessing"/"thermoforming"
    assertPNGs(out, ["thickness_stages.png", "profile.png",
                     "strainArrows.png"])

    # Profile along XZ (y = 0): the cut runs through the row of faces
    # with centres at y = +dy/2, whose synthetic h it must return exactly
    # (Float32: 1e-6), at x of the face centres.
    prof = readCSV(out/"profile_XZ.csv")
    row = np.isclose(c0[:, 1], L/N)
    order = np.argsort(c0[row, 0])
    hRow = sheets[-1].field("h")[row][order]
    assert np.allclose(prof["h"], hRow, rtol=1e-6)
    assert np.allclose(prof["x"], c0[row, 0][order], atol=1e-7)
    assert np.allclose(prof["y"], 0, atol=1e-7)
    # Midpoints lie on the chords of z(x, 0): the chord of a parabola of
    # curvature 2H/L^2 over dx deviates by H (dx/L)^2/4 at most.
    dx = 2*L/N
    zExact = bubbleSurface(prof["x"], 0, 1.0)
    assert np.allclose(prof["z"], zExact, atol=H*(dx/L)**2/4 + 1e-9)
    # Arc length: chord sum vs the exact length of the curve; the chord
    # error of each element is ~ dx (kappa dx)^2/24, summed over N.
    lengthExact = quad(lambda x: math.hypot(1, -2*H*x/L**2), -L, L)[0]
    # (kappa dx)^2/24 = 2.7e-4 relative here: band 1e-3.
    cut = sr.cutPlane(sr.readSeries(tmp_path)[-1], 1)
    assert cut["length"] == pytest.approx(lengthExact, rel=1e-3)
    assert np.allclose(prof["S"], cut["S"], rtol=1e-9)
    assert np.all(np.diff(prof["S"]) > 0)

    summ = readCSV(out/"summary.csv")
    # Volume: sum h A computed independently on the quads, with the
    # solver's element area (half the four triangles of both diagonals)
    last = sheets[-1]
    q = last.points[np.array(last.faces)]

    def tri(a, b, c):
        return 0.5*np.linalg.norm(np.cross(q[:, b] - q[:, a],
                                           q[:, c] - q[:, a]), axis=1)
    area = 0.5*(tri(0, 1, 2) + tri(1, 2, 3) + tri(2, 3, 0) + tri(3, 0, 1))
    # a bent quad: larger than its area vector
    assert np.all(area >= np.linalg.norm(last.areaVectors(), axis=1)
                  * (1 - 1e-12))
    assert summ["volume"][-1] == pytest.approx(
        np.sum(last.field("h")*area), rel=1e-6)
    # Pole: the face nearest to the axis (one of the four around it)
    assert summ["hPole"][-1] == pytest.approx(
        h0*(1 - 0.3*(1 - (dx/2/L)**2)**2), rel=1e-6)
    eta = summ["eta"][-1]
    assert summ["uniformThinning"][-1] == pytest.approx(
        h0/(1 + eta**2), rel=1e-6)
    assert summ["normalGrowth"][-1] == pytest.approx(
        h0/(1 + eta**2)**2, rel=1e-6)
    # Uniform stretches 1.2 and 1.02: ratio ln 1.2/ln 1.02 (Float32)
    assert summ["strainRatio"][-1] == pytest.approx(
        math.log(1.2)/math.log(1.02), rel=1e-5)
    assert "uniform thinning" in log


# ---------------------------------------------------------------------------

A, HD, LC = 0.030, 0.040, 0.050
RHO1 = 0.035            # material radius mapped to the rim


def cupPosition(x, y):
    """Synthetic formed cup: the material radius rho0 maps to the
    generatrix coordinate s from the axis (base, wall, flange)."""
    rho0 = np.hypot(x, y)
    phi = np.arctan2(y, x)
    s = np.where(rho0 <= RHO1, rho0*(A + HD)/RHO1, A + HD + rho0 - RHO1)
    rho = np.where(s <= A, s, np.where(s <= A + HD, A, s - HD))
    z = np.where(s <= A, HD, np.where(s <= A + HD, HD - (s - A), 0.0))
    return np.column_stack([rho*np.cos(phi), rho*np.sin(phi), z]), s


def test_cup(tmp_path):
    n = 80
    nodes, faces = grid(LC, LC, n, n)
    cup = tt.WilliamsCup(A, HD)
    c0 = faceCentres(nodes, faces)
    _, sc = cupPosition(c0[:, 0], c0[:, 1])
    S = A + HD - sc                                 # arc length from rim
    t = np.where(S < 0, 1.0, cup.thickness(np.clip(S, 0, A + HD)))
    flat = np.column_stack([nodes, np.zeros(len(nodes))])
    pts, _ = cupPosition(nodes[:, 0], nodes[:, 1])
    sheets = [sr.Sheet(flat, faces, dict(h=np.full(len(faces), 3e-3)), 0.0),
              sr.Sheet(pts, faces, dict(h=3e-3*t), 1.0)]
    sr.writeSeries(tmp_path/"VTK"/"finite-area", sheets)
    log = run(tmp_path, "--kind", "cup", "--a", str(A), "--Hd", str(HD),
              "--h0", "3e-3")
    out = tmp_path/"postProcessing"/"thermoforming"
    assertPNGs(out, ["cupThickness.png", "thickness_stages.png"])

    for plane in ("XZ", "YZ"):
        prof = readCSV(out/("cupProfile_%s.csv" % plane))
        # The Williams column is the closed form at the extracted S (the
        # CSV's 12 digits of S; atol for the steep corner)
        assert np.allclose(prof["williams"], cup.thickness(prof["S"]),
                           rtol=1e-9, atol=1e-6)
        # Extracted t/t0 vs the synthetic one: they differ only by the
        # position of the cut chord's midpoint against the face centre it
        # was built at, at most one mapped face (ds = 2 (A + HD)/RHO1
        # LC/n) times the slope of Williams' curve, off the corner
        # (|S - Hd| > 2 ds, where the slope is unbounded).
        ds = 2*(A + HD)/RHO1*LC/n
        away = np.abs(prof["S"] - HD) > 2*ds
        Sg = np.linspace(0, A + HD, 20001)
        Wg = cup.thickness(Sg)
        slope = np.abs(np.gradient(Wg, Sg))[np.abs(Sg - HD) > ds].max()
        err = np.abs(prof["t_t0"] - prof["williams"])[away]
        assert err.max() < slope*ds, (err.max(), slope*ds)
        assert away.sum() > 40
        # S spans rim to centre
        assert prof["S"].min() < ds and prof["S"].max() > A + HD - 2*ds
    assert "thinnest" in log and "within 10%" in log
    # The cut is chained along the sheet, also up the vertical wall where
    # many midpoints share x = -a: consecutive midpoints are neighbours
    # (at most one mapped face diagonal apart)
    cut = sr.cutPlane(sr.readSeries(tmp_path)[-1], 1, along=0)
    gaps = np.linalg.norm(np.diff(cut["mid"], axis=0), axis=1)
    assert gaps.max() < math.sqrt(2)*2*(A + HD)/RHO1*LC/n
    assert np.all(np.diff(cut["S"]) > 0)


# ---------------------------------------------------------------------------

LX, LY, Z1, HC = 0.125, 0.055, 0.020, 0.045


def test_container(tmp_path):
    sheets = []
    counts = []
    for k, (n, m, s) in enumerate(((10, 4, 0.0), (20, 8, 0.6),
                                   (40, 16, 1.0))):
        nodes, faces = grid(LX, LY, n, m)
        z = 1.2*HC*s*(1 - (nodes[:, 0]/LX)**4)*(1 - (nodes[:, 1]/LY)**2)
        pts = np.column_stack([nodes, z])
        c = np.array([pts[f].mean(axis=0) for f in faces])
        tc = np.full(len(faces), -1.0)
        tc[np.abs(c[:, 2] - Z1) < 0.002] = 0.088
        tc[np.abs(c[:, 2] - HC) < 0.002] = 0.100
        h = np.full(len(faces), 3e-3/(1 + 0.5*s))
        sheets.append(sr.Sheet(pts, faces, dict(h=h, contactTime=tc),
                               0.1*k))
        counts.append(len(faces))
    sr.writeSeries(tmp_path/"VTK"/"finite-area", sheets)
    stl = tmp_path/"mould.stl"
    subprocess.run([sys.executable, str(REPO/"scripts"/"makeMouldSTL"),
                    "container", "-o", str(stl)], check=True,
                   capture_output=True)
    log = run(tmp_path, "--kind", "container", "--z1", str(Z1), "--Hc",
              str(HC), "--mould", str(stl))
    out = tmp_path/"postProcessing"/"thermoforming"
    assertPNGs(out, ["contours_XZ.png", "contours_YZ.png", "faceCount.png",
                     "thickness_stages.png"])
    contact = readCSV(out/"contact.csv")
    # The synthetic contact times, exactly (Float32 storage: 1e-7)
    assert contact["firstContact"] == pytest.approx([0.088, 0.100],
                                                    rel=1e-6)
    summ = readCSV(out/"summary.csv")
    assert list(summ["nFaces"]) == counts
    assert "1000 -> 13656" in log
