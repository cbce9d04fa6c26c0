"""scripts/makeMouldSTL: closed, outward-oriented moulds of the acrylic
thermoforming tutorials (issue 6), checked from the written STL files."""

import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[1]
SCRIPT = REPO/"scripts"/"makeMouldSTL"

from formflow import mouldGeometry as mg  # noqa: E402
from formflow import thermoformingTheory as tt  # noqa: E402


def make(tmp_path, *args):
    out = tmp_path/"mould.stl"
    proc = subprocess.run([sys.executable, str(SCRIPT), *args, "-o",
                           str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return mg.readSTL(out)


def divergenceVolume(tris):
    """V = sum a.(b x c)/6 over the STL's triangles (outward normals)."""
    return np.einsum("ij,ij->i", tris[:, 0],
                     np.cross(tris[:, 1], tris[:, 2])).sum()/6


def closedAndConsistent(tris):
    """Every directed edge once, with its opposite once (vertices matched
    by their printed coordinates)."""
    keys = {}
    edges = []
    for t in tris:
        ids = [keys.setdefault(tuple(np.round(v, 12)), len(keys)) for v in t]
        edges += [(ids[0], ids[1]), (ids[1], ids[2]), (ids[2], ids[0])]
    s = set(edges)
    return len(s) == len(edges) and all((j, i) in s for i, j in edges)


def test_cup(tmp_path):
    tris = make(tmp_path, "cup")
    a, Hd, W, wall, n = 0.030, 0.040, 0.060, 0.010, 128
    # Analytic volume of the documented solid: block minus the inscribed
    # 128-gon prism; the STL's 10 printed digits give ~1e-10 relative,
    # far inside the 1e-6.
    V = (2*W)**2*(Hd + wall) - Hd*0.5*n*a**2*math.sin(2*math.pi/n)
    assert divergenceVolume(tris) == pytest.approx(V, rel=1e-6)
    # and the circle: the polygon differs by 1 - sin(x)/x, x = 2 pi/n
    # (4e-4 of the cavity), i.e. < 1e-4 of the solid
    Vc = (2*W)**2*(Hd + wall) - Hd*math.pi*a**2
    assert divergenceVolume(tris) == pytest.approx(Vc, rel=1e-4)
    assert closedAndConsistent(tris)
    # Cavity walls face the axis (into the cavity, towards the sheet)
    nrm = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    c = tris.mean(axis=1)
    wallTri = (np.abs(nrm[:, 2]) < 1e-12) & (np.hypot(c[:, 0], c[:, 1])
                                            < a*1.001)
    assert wallTri.sum() == 2*n
    assert np.all(np.einsum("ij,ij->i", nrm[wallTri, :2],
                            c[wallTri, :2]) < 0)
    # The faces the sheet meets first (z = 0 flange, base z = Hd) face -z
    flange = np.isclose(c[:, 2], 0.0)
    base = np.isclose(c[:, 2], Hd)
    assert np.all(nrm[flange | base, 2] < 0)


def test_container(tmp_path):
    tris = make(tmp_path, "container")
    d = mg.CONTAINER_DEFAULTS
    V = ((d["Lx1"] + 2*d["margin"])*(d["Ly1"] + 2*d["margin"])
         * (d["Hc"] + d["wall"])
         - d["Lx1"]*d["Ly1"]*d["z1"]
         - d["Lx2"]*d["Ly2"]*(d["Hc"] - d["z1"]))
    assert divergenceVolume(tris) == pytest.approx(V, rel=1e-6)
    assert closedAndConsistent(tris)
    # Waist and ceiling face the sheet (-z)
    nrm = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    c = tris.mean(axis=1)
    for z in (d["z1"], d["Hc"]):
        assert np.all(nrm[np.isclose(c[:, 2], z), 2] < 0)
    # The sheet (250 x 110 mm) is the opening
    assert (d["Lx1"], d["Ly1"]) == (0.250, 0.110)
    # Designed so that the cylindrical free bubble touches the waist
    # before the ceiling, at 0.875 of the ceiling pressure (paper: 88/100);
    # the band 0.85-0.90 is the rounding of the dimensions to 0.5 mm.
    r = tt.containerContactRatio(d["Ly1"], d["Ly2"], d["z1"], d["Hc"])
    assert 0.85 < r < 0.90


def test_contact_ratio_strip_limits():
    # Strip pressure: small crown H gives the membrane limit
    # P = 8 (C10 + C01) h0 H^3/b^4 ... checked against the plane-strain
    # expansion: l - 1 = (2/3)(H/b)^2, sigma = 8 (C10 + C01)(l - 1),
    # R = b^2/(2H): P = sigma h0/R; O((H/b)^2) relative error.
    b, H, h0, C = 0.055, 1e-4, 3e-3, 2.4e5
    P0 = 8*C*(2/3)*(H/b)**2*h0*2*H/b**2
    assert tt.stripPressure(H, b, h0, C, 0) == pytest.approx(P0, rel=1e-5)
    # Arc through the waist corner: passes through the given point
    Hw = tt.arcCrownThrough(b, 0.0445, 0.020)
    R = (b**2 + Hw**2)/(2*Hw)
    assert math.hypot(0.0445, 0.020 - (Hw - R)) == pytest.approx(R,
                                                                 rel=1e-12)


def test_none_and_bad_input(tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPT), "none"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0 and not list(tmp_path.rglob("*.stl"))
    proc = subprocess.run([sys.executable, str(SCRIPT), "cup", "--a",
                           "0.07", "-o", str(tmp_path/"x.stl")],
                          capture_output=True, text=True)
    assert proc.returncode != 0 and "halfWidth" in proc.stderr
