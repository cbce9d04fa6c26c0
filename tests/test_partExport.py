"""scripts/partExport: the part as an Abaqus INP and VTU shell (issue 19).

Round trips: a synthetic sheet with known thickness and fibre orientation
(a tilted plane of quadrilaterals and triangles, per element h and A = sum
lambda_k e_k e_k with known eigenvectors) is written by scripts/partExport,
read back by meshio (nodes, elements) and by formflow.shellExport.read_inp
(the *SHELL SECTION thickness and *ORIENTATION axes of each element set),
and compared with what went in.  Tolerances: the INP holds 9 significant
digits (%.9g), so values agree to 1e-8 relative; axes to 1e-8.  The hat's
synthetic formed sheet (hatGeometry.syntheticSheet, 45 deg walls) checks
that the volume sum(h area) is kept and the axes lie in the elements.
Default tier, about 5 s.
"""

import subprocess
import sys

import meshio
import numpy as np
import pytest

from conftest import REPO

from formflow import hatGeometry, sheetio, shellExport  # noqa: E402

PART_EXPORT = REPO / "scripts" / "partExport"


def run(args, cwd, check=True):
    p = subprocess.run([sys.executable, str(PART_EXPORT)] + [str(a) for a in
                                                             args],
                       cwd=cwd, text=True, capture_output=True)
    if check:
        assert p.returncode == 0, p.stdout + p.stderr
    return p


def tilted_sheet(nx=6, ny=4, seed=1):
    """Quads on the plane through 0 with normal n (tilted 30 deg about x,
    then 20 about z), the last column split into triangles; per element
    a random h in [2, 5] mm and A with eigenvalues (0.6, 0.3, 0.1) along
    (t, n x t, n), t at a random in-plane angle."""
    rng = np.random.default_rng(seed)
    a, b = np.radians(30), np.radians(20)
    Rx = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)],
                   [0, np.sin(a), np.cos(a)]])
    Rz = np.array([[np.cos(b), -np.sin(b), 0], [np.sin(b), np.cos(b), 0],
                   [0, 0, 1]])
    R = Rz @ Rx
    u, v, n = R[:, 0], R[:, 1], R[:, 2]
    pts = np.array([0.01*i*u + 0.01*j*v for j in range(ny + 1)
                    for i in range(nx + 1)])
    faces = []
    for j in range(ny):
        for i in range(nx):
            q = [j*(nx + 1) + i, j*(nx + 1) + i + 1,
                 (j + 1)*(nx + 1) + i + 1, (j + 1)*(nx + 1) + i]
            if i == nx - 1:
                faces += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
            else:
                faces.append(q)
    nf = len(faces)
    h = rng.uniform(2e-3, 5e-3, nf)
    phi = rng.uniform(0, np.pi, nf)
    t = np.outer(np.cos(phi), u) + np.outer(np.sin(phi), v)
    s = np.cross(n, t)
    lam = np.array([0.6, 0.3, 0.1])
    A = np.array([lam[0]*np.outer(t[i], t[i]) + lam[1]*np.outer(s[i], s[i])
                  + lam[2]*np.outer(n, n) for i in range(nf)])
    data = {"h": h, "T": rng.uniform(400, 560, nf),
            "X": rng.uniform(0, 1, nf), "A": sheetio.sym6(A.reshape(nf, 9))}
    return pts, faces, data, t, n, lam


def test_inp_round_trip_thickness_and_orientation(tmp_path):
    pts, faces, data, t, n, lam = tilted_sheet()
    sheet = sheetio.write_sheet(tmp_path / "sheet.vtk", pts, faces, data)
    out = run([sheet, "-o", tmp_path / "part.inp", "--card",
               REPO / "etc" / "materials" / "PA6GF47"], tmp_path)
    assert "%d elements" % len(faces) in out.stdout

    # meshio reads the nodes and the S3/S4 elements back
    m = meshio.read(tmp_path / "part.inp")
    np.testing.assert_allclose(m.points, pts, atol=1e-14)
    kinds = {c.type: c.data for c in m.cells}
    assert kinds["quad"].shape == (20, 4) and kinds["triangle"].shape == \
        (8, 3)
    assert sorted(map(tuple, np.vstack([kinds["quad"][:, :3],
                                        kinds["triangle"]])[:, :3])) == \
        sorted(tuple(f[:3]) for f in faces)

    # per element thickness and material axes from the sections
    r = shellExport.read_inp(tmp_path / "part.inp")
    assert r["faces"] == faces
    np.testing.assert_allclose(r["thickness"], data["h"], rtol=1e-8)
    dots = np.abs(np.sum(r["axis1"]*t, axis=1))
    assert dots.min() > 1 - 1e-8, dots.min()
    np.testing.assert_allclose(np.sum(r["axis1"]*n, axis=1), 0, atol=1e-8)
    np.testing.assert_allclose(r["axis2"], np.cross(n, r["axis1"]),
                               atol=1e-8)
    for k, lk in enumerate(lam):
        np.testing.assert_allclose(r["data"]["lambda%d" % (k + 1)], lk,
                                   atol=1e-8)
    for k in ("T", "X"):
        np.testing.assert_allclose(r["data"][k], data[k], rtol=1e-8)
    text = (tmp_path / "part.inp").read_text()
    assert text.count("*SHELL SECTION") == len(faces)
    assert text.count("*ORIENTATION") == len(faces)
    # the card's lamina constants E1 E2 nu12 G12 (PA6GF47)
    assert "1.2e+10, 1.2e+10, 0.3, 4.6e+09" in text

    # the VTU beside it: the same thickness per element (quads first)
    v = meshio.read(tmp_path / "part.vtu")
    order = [i for i, f in enumerate(faces) if len(f) == 4] + \
        [i for i, f in enumerate(faces) if len(f) == 3]
    # (the sheet file holds 12 digits: %.12g)
    np.testing.assert_allclose(np.concatenate(v.cell_data["h"]),
                               data["h"][order], rtol=1e-10)


def test_hat_formed_sheet_volume_and_axes(tmp_path):
    """The hat's formed-sheet shape (flanges, 45 deg walls, crown): the
    exported volume sum(h area) equals the sheet's, A random in the plane
    of each face gives axes in the element plane and eigenvalues 1/2,
    1/2, 0."""
    p, f, d = hatGeometry.syntheticSheet()
    sheet = sheetio.write_sheet(tmp_path / "sheet.vtk", p, f, d)
    run([sheet, "-o", tmp_path / "hat.inp"], tmp_path)
    r = shellExport.read_inp(tmp_path / "hat.inp")
    area = shellExport.face_areas(r["points"], r["faces"])
    V0 = np.sum(shellExport.face_areas(np.asarray(p), f)*d["h"])
    assert np.sum(area*r["thickness"]) == pytest.approx(V0, rel=1e-8)
    nrm = shellExport.face_normals(r["points"], r["faces"])
    np.testing.assert_allclose(np.sum(r["axis1"]*nrm, axis=1), 0,
                               atol=1e-8)
    np.testing.assert_allclose(r["data"]["lambda3"], 0, atol=1e-6)
    np.testing.assert_allclose(r["data"]["lambda1"], 0.5, atol=1e-6)


def test_bad_input(tmp_path):
    p = run([tmp_path / "none"], tmp_path, check=False)
    assert p.returncode != 0 and "no file or case" in p.stderr
    p = run([], tmp_path, check=False)
    assert p.returncode != 0 and "--flow" in p.stderr
    pts = np.array([[0, 0, 0], [1, 0, 0], [1.5, 1, 0], [0.5, 1.5, 0],
                    [-0.5, 1, 0]], float)
    sheet = sheetio.write_sheet(tmp_path / "penta.vtk", pts,
                                [[0, 1, 2, 3, 4]], {"h": np.array([1e-3])})
    p = run([sheet], tmp_path, check=False)
    assert p.returncode != 0 and "S3/S4" in p.stderr
