"""mapFormingToFlow, the sheet exchange format and the sheet scripts.

Analytic sheets (a flat sheet with a linear through-thickness temperature,
a curved arc with T(x) and A rotating with the tangent) are written as
legacy VTK sheet files by this module's own writer (independent of the
C++ writer), mapped onto blockMesh flow cases, and the mapped fields are
compared with numpy computations of the same quantities.
"""

import math
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO, run_app, write_foam_dict

from formflow.foamcase import read_internal  # noqa: E402

SCRIPTS = REPO / "scripts"

# ---------------------------------------------------------------------------
# Flow cases

CONTROL = """application     squeezeFlowFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         1;
deltaT          1;
writeControl    timeStep;
writeInterval   1;
"""

FV_SCHEMES = """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""

FV_SOLUTION = "solvers {}\n"


def box_case(path, env, lo, hi, n, empty_y=False):
    """A blockMesh box lo..hi with n = (nx, ny, nz) cells."""
    path = pathlib.Path(path)
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    walls = "walls { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4)" \
        " (3 7 6 2) (0 3 2 1) (4 5 6 7) ); }"
    if empty_y:
        walls = ("walls { type wall; faces ( (0 4 7 3) (1 2 6 5)"
                 " (0 3 2 1) (4 5 6 7) ); }\n"
                 "    frontAndBack { type empty; faces ( (0 1 5 4)"
                 " (3 7 6 2) ); }")
    write_foam_dict(path / "system" / "blockMeshDict", """
vertices
(
    (%g %g %g) (%g %g %g) (%g %g %g) (%g %g %g)
    (%g %g %g) (%g %g %g) (%g %g %g) (%g %g %g)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading (1 1 1) );
boundary
(
    %s
);
""" % (x0, y0, z0, x1, y0, z0, x1, y1, z0, x0, y1, z0,
       x0, y0, z1, x1, y0, z1, x1, y1, z1, x0, y1, z1,
       n[0], n[1], n[2], walls))
    write_foam_dict(path / "system" / "controlDict", CONTROL)
    write_foam_dict(path / "system" / "fvSchemes", FV_SCHEMES)
    write_foam_dict(path / "system" / "fvSolution", FV_SOLUTION)
    run_app(env, ["blockMesh"], path)
    return path


def cell_grid(lo, hi, n):
    """Cell centres and sizes of a uniform blockMesh (x fastest, then y, z)."""
    lo, hi, n = np.asarray(lo, float), np.asarray(hi, float), np.asarray(n)
    d = (hi - lo)/n
    k, j, i = np.meshgrid(*(np.arange(m) for m in n[::-1]), indexing="ij")
    centres = np.stack([lo[0] + (i.ravel() + 0.5)*d[0],
                        lo[1] + (j.ravel() + 0.5)*d[1],
                        lo[2] + (k.ravel() + 0.5)*d[2]], axis=1)
    return centres, d


# ---------------------------------------------------------------------------
# Sheet files (this module's own legacy VTK 4.2 writer)

def write_sheet(path, points, faces, cell_data, version="4.2"):
    """Write a sheet file: POLYDATA, CELL_DATA as FIELD arrays.

    cell_data: name -> array (n,) or (n, k).  version 5.1 writes
    OFFSETS/CONNECTIVITY polygons.
    """
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    out = ["# vtk DataFile Version %s" % version, "test sheet", "ASCII",
           "DATASET POLYDATA", "POINTS %d double" % len(points)]
    out += ["%.17g %.17g %.17g" % tuple(p) for p in points]
    if version.startswith("5"):
        offsets = np.cumsum([0] + [len(f) for f in faces])
        out.append("POLYGONS %d %d" % (len(faces) + 1, offsets[-1]))
        out.append("OFFSETS vtktypeint64")
        out.append(" ".join(map(str, offsets)))
        out.append("CONNECTIVITY vtktypeint64")
        out.append(" ".join(str(i) for f in faces for i in f))
    else:
        out.append("POLYGONS %d %d" % (len(faces),
                                        sum(len(f) + 1 for f in faces)))
        out += ["%d %s" % (len(f), " ".join(map(str, f))) for f in faces]
    if cell_data:
        out.append("CELL_DATA %d" % len(faces))
        out.append("FIELD FieldData %d" % len(cell_data))
        for name, values in cell_data.items():
            values = np.asarray(values, float).reshape(len(faces), -1)
            out.append("%s %d %d double" % (name, values.shape[1],
                                            len(faces)))
            out += [" ".join("%.17g" % v for v in row) for row in values]
    path.write_text("\n".join(out) + "\n")
    return path


def quad_grid(xs, ys, fun):
    """A structured quad sheet: points fun(x, y) -> (x, y, z) on the grid
    xs x ys; faces counter-clockwise seen from +z (normal +z for a flat
    sheet)."""
    nx, ny = len(xs), len(ys)
    pts = np.array([fun(x, y) for y in ys for x in xs], float)
    faces = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            a = j*nx + i
            faces.append([a, a + 1, a + 1 + nx, a + nx])
    return pts, faces


def face_centres(points, faces):
    return np.array([points[f].mean(axis=0) for f in faces])


def sym6(a):
    """Symmetric 3x3 (..., 3, 3) to (..., 6): xx xy xz yy yz zz."""
    return np.stack([a[..., 0, 0], a[..., 0, 1], a[..., 0, 2],
                     a[..., 1, 1], a[..., 1, 2], a[..., 2, 2]], axis=-1)


def full33(v):
    """(..., 6) xx xy xz yy yz zz to (..., 3, 3)."""
    xx, xy, xz, yy, yz, zz = np.moveaxis(np.asarray(v), -1, 0)
    return np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1),
                     np.stack([xz, yz, zz], -1)], -2)


# ---------------------------------------------------------------------------
# OpenFOAM field files

def run_map(env, case, args, check=True):
    return run_app(env, ["mapFormingToFlow", *args], case, check=check)


def mapped_volume(log):
    m = re.search(r"mapped melt volume\s+(\S+)", log)
    s = re.search(r"sheet volume\s+(\S+)", log)
    return float(m.group(1)), float(s.group(1))


# ---------------------------------------------------------------------------
# (1) Flat sheet: known h, linear T across the thickness, uniform A

FLAT_LO, FLAT_HI, FLAT_N = (0, 0, 0), (0.1, 0.1, 0.01), (20, 20, 10)
FLAT_Z0, FLAT_H = 0.00437, 0.0031        # mid-plane [m], thickness [m]
FLAT_X = (0.02, 0.08)                    # on cell faces (dx = 5 mm)
FLAT_TMID, FLAT_G = 520.0, 2.0e4         # T = TMID + G zeta  [K], [K/m]
FLAT_A = np.array([[0.6, 0.05, 0.0], [0.05, 0.3, 0.0], [0.0, 0.0, 0.1]])
NLAYERS = 5


def flat_sheet(path, version="4.2", with_layers=True, extra=None):
    xs = np.linspace(FLAT_X[0], FLAT_X[1], 13)
    pts, faces = quad_grid(xs, xs, lambda x, y: (x, y, FLAT_Z0))
    nf = len(faces)
    data = {"h": np.full(nf, FLAT_H), "T": np.full(nf, FLAT_TMID),
            "A": np.tile(sym6(FLAT_A), (nf, 1)),
            "Emolten": np.tile([0.1, 0.0, 0.0, -0.05, 0.0, -0.05], (nf, 1))}
    if with_layers:
        zeta = np.linspace(-FLAT_H/2, FLAT_H/2, NLAYERS)
        data["Tlayers"] = np.tile(FLAT_TMID + FLAT_G*zeta, (nf, 1))
    if extra:
        data.update(extra)
    return write_sheet(path, pts, faces, data, version=version)


def flat_expected():
    """Exact cell coverage and coverage-averaged T of the flat sheet."""
    c, d = cell_grid(FLAT_LO, FLAT_HI, FLAT_N)
    inxy = ((c[:, 0] > FLAT_X[0]) & (c[:, 0] < FLAT_X[1])
            & (c[:, 1] > FLAT_X[0]) & (c[:, 1] < FLAT_X[1]))
    lo = np.maximum(c[:, 2] - d[2]/2, FLAT_Z0 - FLAT_H/2)
    hi = np.minimum(c[:, 2] + d[2]/2, FLAT_Z0 + FLAT_H/2)
    frac = np.clip((hi - lo)/d[2], 0, 1)*inxy
    Tavg = FLAT_TMID + FLAT_G*(0.5*(lo + hi) - FLAT_Z0)
    return c, d, frac, Tavg


@pytest.fixture
def flat_case(tmp_path, foam_env):
    case = box_case(tmp_path / "flow", foam_env, FLAT_LO, FLAT_HI, FLAT_N)
    write_foam_dict(case / "system" / "mapFormingToFlowDict",
                    "air { T 423.15; }\n")
    flat_sheet(tmp_path / "forming" / "2.5" / "sheet.vtk")
    return case


def test_flat_sheet(flat_case, foam_env, tmp_path):
    proc = run_map(foam_env, flat_case, [str(tmp_path / "forming")])
    log = proc.stdout
    assert "forming/2.5/sheet.vtk" in log
    assert "Tlayers(5)" in log
    ncells = int(np.prod(FLAT_N))
    c, d, frac, Tavg = flat_expected()

    alpha = read_internal(flat_case / "0" / "alpha.melt", ncells)
    T = read_internal(flat_case / "0" / "T", ncells)
    A = full33(read_internal(flat_case / "0" / "A", ncells))
    E = read_internal(flat_case / "0" / "Emolten", ncells)

    # A planar sheet parallel to the cell faces, its edges on cell faces:
    # the sub-cell coverage is exact, so only round-off (1e-9) is left.
    assert np.max(np.abs(alpha - frac)) < 1e-9
    vol, sheet_vol = mapped_volume(log)
    assert sheet_vol == pytest.approx(0.06**2*FLAT_H, rel=1e-12)
    assert abs(vol/sheet_vol - 1) < 1e-9

    melt = frac > 0
    # Linear T(zeta) through 5 Tlayers is reproduced exactly by the
    # layer interpolation, and the fields are carried at the middle of the
    # covered part of each sample's sub-box: exact cell averages; 1e-6 K
    # allows for the 12-digit round-off of the file values.
    assert np.max(np.abs(T[melt] - Tavg[melt])) < 1e-6
    # Air cells get the air state of mapFormingToFlowDict / the defaults
    assert np.allclose(T[~melt], 423.15, atol=1e-9)
    assert np.allclose(A[~melt], np.eye(3)/3, atol=1e-12)
    assert np.allclose(E[~melt], 0, atol=1e-15)
    # Uniform A and Emolten are reproduced (realise() only rescales the
    # trace: round-off)
    assert np.max(np.abs(A[melt] - FLAT_A)) < 1e-9
    assert np.max(np.abs(E[melt] - [0.1, 0, 0, -0.05, 0, -0.05])) < 1e-9
    assert_realisable(A)
    assert "outside the flow mesh" not in log


def assert_realisable(A):
    """Trace 1 within 1e-9, eigenvalues >= -1e-12 (the brief's bounds)."""
    assert np.max(np.abs(np.trace(A, axis1=1, axis2=2) - 1)) < 1e-9
    assert np.min(np.linalg.eigvalsh(A)) >= -1e-12


def test_flat_sheet_point_test_converges(flat_case, foam_env, tmp_path):
    """Plain point test (subCellCoverage off): the volume error is bounded
    by the lattice spacing, dz/(N h) per sheet face."""
    write_foam_dict(flat_case / "system" / "mapFormingToFlowDict",
                    "subCellCoverage off;\n")
    for N in (1, 3, 5):
        proc = run_map(foam_env, flat_case,
                       [str(tmp_path / "forming"), "-subdivision", str(N)])
        vol, sheet_vol = mapped_volume(proc.stdout)
        dz = FLAT_HI[2]/FLAT_N[2]
        print("point test, N = %d: relative volume error %.4g"
              % (N, vol/sheet_vol - 1))
        # at most one lattice layer of dz/N too many or too few
        assert abs(vol/sheet_vol - 1) <= dz/N/FLAT_H + 1e-9, (N, vol)


def test_flat_sheet_vtk51_and_latest_time(flat_case, foam_env, tmp_path):
    """The same sheet as legacy VTK 5.1 (OFFSETS/CONNECTIVITY), in the
    solver's place postProcessing/sheet/3/ beside the 2.5/sheet.vtk of an
    earlier version's case: -latestTime finds the new place, -sourceTime
    the old one; -sheet reads a file directly."""
    sheet = sheetio.sheet_path(tmp_path / "forming", 3, existing=False)
    sheet.parent.mkdir(parents=True)
    flat_sheet(sheet, version="5.1")
    proc = run_map(foam_env, flat_case,
                   [str(tmp_path / "forming"), "-latestTime"])
    assert "forming/postProcessing/sheet/3/sheet.vtk" in proc.stdout
    vol, sheet_vol = mapped_volume(proc.stdout)
    assert abs(vol/sheet_vol - 1) < 1e-9
    proc = run_map(foam_env, flat_case, ["-sheet", str(sheet)])
    vol, sheet_vol = mapped_volume(proc.stdout)
    assert abs(vol/sheet_vol - 1) < 1e-9
    proc = run_map(foam_env, flat_case,
                   [str(tmp_path / "forming"), "-sourceTime", "2.5"])
    assert "forming/2.5/sheet.vtk" in proc.stdout


def test_existing_boundary_conditions_kept(flat_case, foam_env, tmp_path):
    """An existing 0/T keeps its boundary conditions (even of a type this
    utility does not know); only the internal field is replaced."""
    (flat_case / "0").mkdir(exist_ok=True)
    (flat_case / "0" / "T").write_text("""FoamFile
{
    version 2.0; format ascii; class volScalarField; object T;
}
dimensions      [0 0 0 1 0 0 0];
internalField   uniform 300;
boundaryField
{
    walls
    {
        type        someUserCondition;
        Tinf        uniform 423.15;
        value       uniform 301;
    }
}
""")
    run_map(foam_env, flat_case, [str(tmp_path / "forming")])
    text = (flat_case / "0" / "T").read_text()
    assert "someUserCondition" in text and "Tinf" in text
    assert "nonuniform List<scalar>" in text


def test_outside_warning(tmp_path, foam_env):
    """A sheet half outside the mesh: a warning with coordinates and a
    count; the mapped volume is the part inside (allowed by
    outsideTolerance; the default 1e-3 stops: tests/badInput)."""
    case = box_case(tmp_path / "flow", foam_env, (0, 0, 0), (0.05, 0.1, 0.01),
                    (10, 20, 10))
    write_foam_dict(case / "system" / "mapFormingToFlowDict",
                    "outsideTolerance 0.6;\n")
    flat_sheet(tmp_path / "forming" / "0" / "sheet.vtk")
    proc = run_map(foam_env, case, [str(tmp_path / "forming")])
    log = proc.stdout
    assert "outside the flow mesh" in log
    # 12 x 12 faces, x from 0.02 to 0.08 in 6 columns of 5 mm: the 6
    # columns with x > 0.05 are outside: 72 faces
    assert re.search(r"72 of 144 sheet face centres are outside", log), log
    assert log.count("is outside the flow mesh") == 10
    vol, sheet_vol = mapped_volume(log)
    assert vol/sheet_vol == pytest.approx(0.5, abs=1e-9)


# ---------------------------------------------------------------------------
# (2) Curved sheet: a cylindrical arc in the x-z plane of a 2D case

ARC_LO, ARC_HI, ARC_N = (-0.06, 0, 0), (0.06, 0.002, 0.03), (120, 1, 30)
ARC_R, ARC_ZC = 0.08, -0.06              # radius [m], centre height [m]
ARC_PHI = 0.6                            # half angle [rad]
ARC_H = 0.004                            # thickness [m]


def arc_T(x):
    return 500.0 + 400.0*x               # T(x) [K], 400 K/m


def arc_sheet(path, nphi=120):
    """Arc of radius R about (0, y, ARC_ZC) spanning the case's depth,
    polygons ordered so that the normal points away from the centre."""
    phis = np.linspace(-ARC_PHI, ARC_PHI, nphi + 1)
    ys = [ARC_LO[1], ARC_HI[1]]
    pts = np.array([(ARC_R*math.sin(p), y, ARC_ZC + ARC_R*math.cos(p))
                    for y in ys for p in phis])
    n = len(phis)
    faces = [[i, i + n, i + n + 1, i + 1] for i in range(nphi)]
    fc = face_centres(pts, faces)
    phic = np.arctan2(fc[:, 0], fc[:, 2] - ARC_ZC)
    t = np.stack([np.cos(phic), 0*phic, -np.sin(phic)], 1)   # tangent
    # A rotating with the tangent: 0.8 t t + 0.15 e_y e_y + 0.05 n n
    nrm = np.stack([np.sin(phic), 0*phic, np.cos(phic)], 1)
    ey = np.array([0.0, 1.0, 0.0])
    A = (0.8*np.einsum("fi,fj->fij", t, t) + 0.15*np.outer(ey, ey)
         + 0.05*np.einsum("fi,fj->fij", nrm, nrm))
    data = {"h": np.full(len(faces), ARC_H), "T": arc_T(fc[:, 0]),
            "X": np.full(len(faces), 0.02), "A": sym6(A)}
    write_sheet(path, pts, faces, data)
    # exact volume of the thick arc (annular sector x depth)
    depth = ARC_HI[1] - ARC_LO[1]
    exact = 2*ARC_PHI*ARC_R*ARC_H*depth
    return exact


ARC_CARD = """crystallisation
{
    model   Nakamura;
    NakamuraCoeffs { n 2.5; dH 2.35e4; Kmax 0.5; Tmax 453.15; D 30; }
}
"""


@pytest.fixture(scope="module")
def arc_runs(tmp_path_factory, foam_env):
    tmp = tmp_path_factory.mktemp("arc")
    case = box_case(tmp / "flow", foam_env, ARC_LO, ARC_HI, ARC_N,
                    empty_y=True)
    write_foam_dict(case / "constant" / "materialProperties", ARC_CARD)
    exact = arc_sheet(tmp / "forming" / "1" / "sheet.vtk")
    runs = {}
    for N in (1, 3, 5):
        proc = run_map(foam_env, case,
                       [str(tmp / "forming"), "-subdivision", str(N)])
        ncells = int(np.prod(ARC_N))
        runs[N] = dict(
            log=proc.stdout,
            alpha=read_internal(case / "0" / "alpha.melt", ncells),
            T=read_internal(case / "0" / "T", ncells),
            theta=read_internal(case / "0" / "theta", ncells),
            A=full33(read_internal(case / "0" / "A", ncells)))
    return case, exact, runs


def test_curved_sheet_volume(arc_runs):
    case, exact, runs = arc_runs
    errors = {}
    for N, run in runs.items():
        vol, sheet_vol = mapped_volume(run["log"])
        # the faceted arc's sum(h area) is the exact annular sector to the
        # chord error (1 - sin(d/2)/(d/2)), d = 1.2/120 rad: 4e-6
        assert sheet_vol == pytest.approx(exact, rel=1e-5)
        errors[N] = abs(vol/sheet_vol - 1)
    print("curved sheet: relative volume error by N:", errors)
    assert errors[3] < 0.01              # the brief's 1% at the default N
    assert errors[5] <= errors[3] <= errors[1]
    assert "outside the flow mesh" not in runs[3]["log"]


def test_curved_sheet_fields(arc_runs):
    case, exact, runs = arc_runs
    run = runs[3]
    c, d = cell_grid(ARC_LO, ARC_HI, ARC_N)
    melt = run["alpha"] > 0.05
    assert melt.sum() > 100
    # T(x) linear in x along the arc, interpolated linearly from face
    # values; a sample takes T at its nearest mid-surface point, the radial
    # projection onto the arc.  Compared with T at the projection of the
    # cell centre, x_p = R sin(phi_c), the cell average differs by at most
    # |dT/dx| times half the cell diagonal in x-z (the samples' centroid
    # lies in the cell): 400 K/m x 0.71 mm = 0.28 K, plus the point-average
    # error at the sheet's ends (400 K/m x half a face, 0.4 mm = 0.16 K).
    bound = 400.0*(0.5*math.hypot(d[0], d[2]) + 0.5*ARC_R*2*ARC_PHI/120)
    phic = np.arctan2(c[melt, 0], c[melt, 2] - ARC_ZC)
    Terr = np.abs(run["T"][melt] - arc_T(ARC_R*np.sin(phic)))
    print("curved sheet: max |T - T(x)| = %.3g K, bound %.3g K"
          % (Terr.max(), bound))
    assert Terr.max() < bound
    # theta from X with the card's Avrami n = 2.5
    theta = (-math.log(1 - 0.02))**(1/2.5)
    assert np.max(np.abs(run["theta"][melt] - theta)) < 1e-9
    assert "Avrami index n = 2.5" in run["log"]
    # A rotates with the tangent at the cell's angle; the in-plane angle
    # varies by at most the cell's angular size + a face's (2.2 mm / 80 mm
    # = 0.028 rad), which moves the A components by 2*0.75*angle
    A = run["A"][melt]
    phic = np.arctan2(c[melt, 0], c[melt, 2] - ARC_ZC)
    t = np.stack([np.cos(phic), 0*phic, -np.sin(phic)], 1)
    nrm = np.stack([np.sin(phic), 0*phic, np.cos(phic)], 1)
    Aex = (0.8*np.einsum("fi,fj->fij", t, t)
           + 0.15*np.diag([0, 1.0, 0])[None]
           + 0.05*np.einsum("fi,fj->fij", nrm, nrm))
    dphi = (math.hypot(d[0], d[2]) + ARC_R*2*ARC_PHI/120)/ARC_R
    Aerr = np.max(np.abs(A - Aex))
    print("curved sheet: max |A - A(phi)| = %.3g, bound %.3g"
          % (Aerr, 1.5*dphi))
    assert Aerr < 1.5*dphi
    assert_realisable(run["A"])
    # air: default air state (no dictionary): 293.15 K, theta 0, I/3
    air = run["alpha"] == 0
    assert np.allclose(run["T"][air], 293.15)
    assert np.allclose(run["theta"][air], 0)
    assert np.allclose(run["A"][air], np.eye(3)/3, atol=1e-12)


# ---------------------------------------------------------------------------
# Bad input

def test_missing_sheet_file(flat_case, foam_env, tmp_path):
    proc = run_map(foam_env, flat_case, ["-sheet", str(tmp_path / "no.vtk")],
                   check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL ERROR" in proc.stdout
    assert "no.vtk" in proc.stdout


def test_missing_h(flat_case, foam_env, tmp_path):
    xs = np.linspace(0.02, 0.08, 4)
    pts, faces = quad_grid(xs, xs, lambda x, y: (x, y, 0.004))
    f = write_sheet(tmp_path / "noh.vtk", pts, faces,
                    {"T": np.full(len(faces), 500.0)})
    proc = run_map(foam_env, flat_case, ["-sheet", str(f)], check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL" in proc.stdout and "noh.vtk" in proc.stdout
    assert "thickness field h" in proc.stdout


def test_non_positive_h(flat_case, foam_env, tmp_path):
    xs = np.linspace(0.02, 0.08, 4)
    pts, faces = quad_grid(xs, xs, lambda x, y: (x, y, 0.004))
    h = np.full(len(faces), 0.003)
    h[4] = 0.0
    f = write_sheet(tmp_path / "badh.vtk", pts, faces, {"h": h})
    proc = run_map(foam_env, flat_case, ["-sheet", str(f)], check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL" in proc.stdout and "badh.vtk" in proc.stdout
    assert "thickness h = 0" in proc.stdout and "face 4" in proc.stdout


def test_no_faces(flat_case, foam_env, tmp_path):
    f = write_sheet(tmp_path / "empty.vtk", np.zeros((3, 3)), [], {})
    proc = run_map(foam_env, flat_case, ["-sheet", str(f)], check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL" in proc.stdout and "empty.vtk" in proc.stdout
    assert "no faces" in proc.stdout


def test_bad_dictionary_entry(flat_case, foam_env, tmp_path):
    write_foam_dict(flat_case / "system" / "mapFormingToFlowDict",
                    "air { T -5; }\n")
    proc = run_map(foam_env, flat_case, [str(tmp_path / "forming")],
                   check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in proc.stdout
    assert "mapFormingToFlowDict.air" in proc.stdout
    assert "Entry 'T'" in proc.stdout


# ---------------------------------------------------------------------------
# The C++ writer, sheetExport and sheetImport

from formflow import sheetio  # noqa: E402


def run_script(env, name, args, cwd, check=True):
    proc = subprocess.run([sys.executable, str(SCRIPTS / name),
                           *map(str, args)], cwd=cwd, env=env, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if check:
        assert proc.returncode == 0, proc.stdout
    return proc


def test_cxx_writer_round_trip(flat_case, foam_env, tmp_path):
    """formingSheet::write (the API the forming solver uses) writes what
    formingSheet::read read, theta converted from X with the card's n."""
    write_foam_dict(flat_case / "constant" / "materialProperties", ARC_CARD)
    src = flat_sheet(tmp_path / "src.vtk", version="5.1",
                     extra={"X": np.full(144, 0.1)})
    out = tmp_path / "copy.vtk"
    run_map(foam_env, flat_case, ["-sheet", str(src), "-writeSheet",
                                  str(out)])
    p0, f0, d0 = sheetio.read_sheet(src)
    p1, f1, d1 = sheetio.read_sheet(out)
    assert np.allclose(p0, p1, rtol=0, atol=1e-14)   # 12 digits of 0.08 m
    assert [list(f) for f in f0] == [list(f) for f in f1]
    for key in ("h", "T", "X", "A", "Emolten", "Tlayers"):
        assert np.allclose(d0[key], d1[key], rtol=1e-11, atol=0), key
    assert np.allclose(d1["theta"], (-math.log(0.9))**(1/2.5), rtol=1e-11)


def test_sheet_export(flat_case, foam_env, tmp_path):
    import meshio
    run_script(foam_env, "sheetExport",
               [tmp_path / "forming", "-o", tmp_path / "sheet.vtu"], tmp_path)
    mesh = meshio.read(str(tmp_path / "sheet.vtu"))
    assert mesh.cells[0].type == "quad" and len(mesh.cells[0].data) == 144
    assert np.allclose(mesh.cell_data["h"][0], FLAT_H)
    assert np.allclose(mesh.cell_data["h_mm"][0], 1e3*FLAT_H)
    A = mesh.cell_data["A"][0].reshape(-1, 3, 3)
    assert np.allclose(A, FLAT_A[None], atol=1e-12)
    assert np.allclose(mesh.cell_data["Tmax"][0] - mesh.cell_data["Tmin"][0],
                       FLAT_G*FLAT_H)
    # with the flow result (foamToVTK of the mapped case)
    run_map(foam_env, flat_case, [str(tmp_path / "forming")])
    run_script(foam_env, "sheetExport",
               [tmp_path / "forming", "-o", tmp_path / "both.vtu", "--flow",
                flat_case], tmp_path)
    flow = meshio.read(str(tmp_path / "both_flow.vtu"))
    alpha = np.concatenate(flow.cell_data["alpha.melt"])
    assert len(alpha) == int(np.prod(FLAT_N))
    assert alpha.sum() == pytest.approx(
        0.06**2*FLAT_H/(0.005*0.005*0.001), rel=1e-6)


def bump_surface():
    """A curved surface of quads and triangles with point data: z = f(x),
    in the flat case's box."""
    xs = np.linspace(0.03, 0.07, 9)
    ys = np.linspace(0.03, 0.07, 5)
    pts, quads = quad_grid(
        xs, ys, lambda x, y: (x, y, 0.004 + 0.1*(x - 0.05)**2))
    tris = []
    for q in quads[:8]:                  # first row split into triangles
        tris += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    quads = quads[8:]
    thick = 0.003 + 0.01*(pts[:, 0] - 0.03)          # [m]
    T = 480.0 + 1000.0*pts[:, 0]                      # [K]
    return pts, tris, quads, thick, T


def test_sheet_import_vtu(flat_case, foam_env, tmp_path):
    """A meshio VTU with point thickness and NT11 and cell A (9 comps) and
    crystallinity becomes a sheet that mapFormingToFlow maps."""
    import meshio
    pts, tris, quads, thick, T = bump_surface()
    A9 = np.tile(np.array([[0.5, 0.1, 0], [0.1, 0.4, 0], [0, 0, 0.1]])
                 .ravel(), (1, 1))
    cells = [("triangle", np.array(tris)), ("quad", np.array(quads))]
    nt, nq = len(tris), len(quads)
    mesh = meshio.Mesh(
        pts, cells, point_data={"thickness": thick, "NT11": T},
        cell_data={"A": [np.repeat(A9, nt, 0), np.repeat(A9, nq, 0)],
                   "crystallinity": [np.full(nt, 0.05), np.full(nq, 0.05)]})
    mesh.write(str(tmp_path / "other.vtu"))
    out = tmp_path / "imported.vtk"
    proc = run_script(foam_env, "sheetImport",
                      [tmp_path / "other.vtu", "-o", out], tmp_path)
    assert "fields h T X A" in proc.stdout
    p, f, d = sheetio.read_sheet(out)
    faces = tris + quads
    # point data averaged to faces: the mean of the face's nodes
    assert np.allclose(d["h"], [thick[fc].mean() for fc in faces],
                       rtol=1e-11)
    assert np.allclose(d["T"], [T[fc].mean() for fc in faces], rtol=1e-11)
    assert np.allclose(d["A"], [0.5, 0.1, 0, 0.4, 0, 0.1], atol=1e-12)
    assert np.allclose(d["X"], 0.05)
    # and mapFormingToFlow accepts it: volume to 1% (curved, 3^3 samples)
    write_foam_dict(flat_case / "constant" / "materialProperties", ARC_CARD)
    proc = run_map(foam_env, flat_case, ["-sheet", str(out)])
    vol, sheet_vol = mapped_volume(proc.stdout)
    assert abs(vol/sheet_vol - 1) < 0.01
    assert "outside the flow mesh" not in proc.stdout


def test_sheet_import_abaqus_inp(flat_case, foam_env, tmp_path):
    """An Abaqus .inp in mm: *NODAL THICKNESS, nodal initial temperature,
    element SDVs for X and A through --field-map, --scale 1e-3."""
    pts, tris, quads, thick, T = bump_surface()
    pts_mm, thick_mm = 1e3*pts, 1e3*thick
    ids = 101 + np.arange(len(pts))                  # non-contiguous ids
    lines = ["*HEADING", "formed sheet", "*NODE"]
    lines += ["%d, %.10g, %.10g, %.10g" % (i, *p) for i, p in zip(ids, pts_mm)]
    lines.append("*ELEMENT, TYPE=S3R, ELSET=SHEET")
    lines += ["%d, %s" % (1 + k, ", ".join(str(ids[n]) for n in t))
              for k, t in enumerate(tris)]
    lines.append("*ELEMENT, TYPE=S4R, ELSET=SHEET")
    lines += ["%d, %s" % (1001 + k, ", ".join(str(ids[n]) for n in q))
              for k, q in enumerate(quads)]
    lines.append("*NODAL THICKNESS")
    lines += ["%d, %.10g" % (i, t) for i, t in zip(ids, thick_mm)]
    lines.append("*SHELL SECTION, ELSET=SHEET, MATERIAL=PA6GF47,"
                 " NODAL THICKNESS")
    lines.append("4.0, 5")
    lines.append("*INITIAL CONDITIONS, TYPE=TEMPERATURE")
    lines += ["%d, %.10g" % (i, t) for i, t in zip(ids, T)]
    lines.append("*INITIAL CONDITIONS, TYPE=SOLUTION")
    elems = [1 + k for k in range(len(tris))] + \
        [1001 + k for k in range(len(quads))]
    for e in elems:
        # SDV1 = X, SDV2..7 = A (xx xy xz yy yz zz), SDV8 spare; the line
        # is continued after 8 values as Abaqus writes it
        lines.append("%d, 0.07, 0.6, 0.0, 0.05, 0.3, 0.0, 0.1," % e)
        lines.append("0.0")
    (tmp_path / "sheet.inp").write_text("\n".join(lines) + "\n")
    out = tmp_path / "imported.vtk"
    proc = run_script(foam_env, "sheetImport",
                      [tmp_path / "sheet.inp", "-o", out, "--scale", "1e-3",
                       "--field-map",
                       "T=TEMP,X=SDV1,A=SDV2+SDV3+SDV4+SDV5+SDV6+SDV7"],
                      tmp_path)
    p, f, d = sheetio.read_sheet(out)
    faces = tris + quads
    assert np.allclose(p, pts, rtol=1e-9)
    assert np.allclose(d["h"], [thick[fc].mean() for fc in faces],
                       rtol=1e-9)
    assert np.allclose(d["T"], [T[fc].mean() for fc in faces], rtol=1e-9)
    assert np.allclose(d["X"], 0.07)
    assert np.allclose(d["A"], [0.6, 0.0, 0.05, 0.3, 0.0, 0.1])
    write_foam_dict(flat_case / "constant" / "materialProperties", ARC_CARD)
    proc = run_map(foam_env, flat_case, ["-sheet", str(out)])
    vol, sheet_vol = mapped_volume(proc.stdout)
    assert abs(vol/sheet_vol - 1) < 0.01


def test_sheet_import_no_thickness(foam_env, tmp_path):
    import meshio
    pts, tris, quads, thick, T = bump_surface()
    meshio.Mesh(pts, [("quad", np.array(quads))],
                point_data={"NT11": T}).write(str(tmp_path / "x.vtu"))
    proc = run_script(foam_env, "sheetImport",
                      [tmp_path / "x.vtu", "-o", tmp_path / "s.vtk"],
                      tmp_path, check=False)
    assert proc.returncode != 0
    assert "no thickness" in proc.stdout and "NT11" in proc.stdout
    # a uniform thickness makes it usable
    run_script(foam_env, "sheetImport",
               [tmp_path / "x.vtu", "-o", tmp_path / "s.vtk",
                "--thickness", "0.004"], tmp_path)
    p, f, d = sheetio.read_sheet(tmp_path / "s.vtk")
    assert np.allclose(d["h"], 0.004)


def assert_same_sheet(a, b, rtol=1e-11):
    """Two sheets (read_sheet) equal: points, faces and every array."""
    (p0, f0, d0), (p1, f1, d1) = a, b
    assert np.allclose(p0, p1, rtol=rtol, atol=1e-14)
    assert [list(f) for f in f0] == [list(f) for f in f1]
    assert sorted(d0) == sorted(d1)
    for key in d0:
        assert np.allclose(d0[key], d1[key], rtol=rtol, atol=0), key


def test_sheet_import_own_sheet_vtk_vtp(flat_case, foam_env, tmp_path):
    """The solver's own sheet file (formingSheet::write, through
    mapFormingToFlow -writeSheet: legacy VTK POLYDATA with FIELD arrays,
    which meshio does not read) and its .vtp (written by vtk's XML writer)
    come out of sheetImport as they went in; so does a version 5.1
    file."""
    from vtkmodules.vtkIOLegacy import vtkGenericDataObjectReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    write_foam_dict(flat_case / "constant" / "materialProperties", ARC_CARD)
    src = flat_sheet(tmp_path / "src.vtk", version="5.1",
                     extra={"X": np.full(144, 0.1)})
    own = tmp_path / "own.vtk"
    run_map(foam_env, flat_case, ["-sheet", str(src), "-writeSheet",
                                  str(own)])
    reader = vtkGenericDataObjectReader()
    reader.SetFileName(str(own))
    reader.Update()
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(str(tmp_path / "own.vtp"))
    writer.SetInputData(reader.GetOutput())
    assert writer.Write() == 1
    ref = sheetio.read_sheet(own)
    assert sorted(ref[2]) == ["A", "Emolten", "T", "Tlayers", "X", "h",
                              "theta"]
    for name in ("own.vtk", "own.vtp", "src.vtk"):
        out = tmp_path / ("imported_" + name + ".vtk")
        proc = run_script(foam_env, "sheetImport",
                          [tmp_path / name, "-o", out], tmp_path)
        assert "144 faces" in proc.stdout, proc.stdout
        # 12 significant digits in the files: 1e-11 relative
        assert_same_sheet(sheetio.read_sheet(out),
                          ref if name != "src.vtk"
                          else sheetio.read_sheet(src))


def abaqus_inp(path, etypes, section="*SHELL SECTION, ELSET=SHEET,"
               " MATERIAL=PA6GF47\n2.5, 5"):
    """A 2 x 1 strip of unit squares in mm (nodes 11..16), the first
    square as the element type etypes[0] (split in two triangles when
    it has 3 corners), the second as etypes[1]; element numbers 7, 8,
    9."""
    pts = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0), (1, 1, 0), (2, 1, 0)]
    lines = ["*NODE"] + ["%d, %g, %g, %g" % (11 + i, *q)
                         for i, q in enumerate(pts)]
    lines.append("*ELEMENT, TYPE=%s, ELSET=SHEET" % etypes[0])
    if etypes[0].startswith("C3D"):
        lines.append("7, 11, 12, 15, 14, 11, 12, 15, 14")
    else:
        lines += ["7, 11, 12, 15", "8, 11, 15, 14"]
    lines += ["*ELEMENT, TYPE=%s, ELSET=SHEET" % etypes[1],
              "9, 12, 13, 16, 15", section]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_sheet_import_shell_inp(foam_env, tmp_path):
    """Abaqus S3 and S4 elements with a uniform *SHELL SECTION thickness:
    the faces are the elements (node numbers to point labels), h the
    section's."""
    inp = abaqus_inp(tmp_path / "shell.inp", ("S3", "S4"))
    out = tmp_path / "s.vtk"
    proc = run_script(foam_env, "sheetImport",
                      [inp, "-o", out, "--scale", "1e-3"], tmp_path)
    assert "6 points, 3 faces" in proc.stdout, proc.stdout
    p, f, d = sheetio.read_sheet(out)
    assert np.allclose(p[:, :2], 1e-3*np.array(
        [[0, 0], [1, 0], [2, 0], [0, 1], [1, 1], [2, 1]]), atol=1e-15)
    assert [list(x) for x in f] == [[0, 1, 4], [0, 4, 3], [1, 2, 5, 4]]
    assert np.allclose(d["h"], 2.5e-3, rtol=1e-12)


@pytest.mark.parametrize("etype", ["C3D8R", "C3D8"])
def test_sheet_import_solid_inp_refused(foam_env, tmp_path, etype):
    """A solid element (C3D8R: a continuum brick, not a shell) is refused
    with the file and the element type named; no sheet is written."""
    inp = abaqus_inp(tmp_path / "solid.inp", (etype, "S4"),
                     section="*SOLID SECTION, ELSET=SHEET, MATERIAL=PA6GF47")
    out = tmp_path / "s.vtk"
    proc = run_script(foam_env, "sheetImport", [inp, "-o", out], tmp_path,
                      check=False)
    assert proc.returncode != 0
    assert str(inp) in proc.stdout and "element type %s" % etype \
        in proc.stdout and "solid" in proc.stdout, proc.stdout
    assert not out.exists()


def test_sheet_import_volume_vtk_refused(foam_env, tmp_path):
    """A legacy .vtk of volume cells (hexahedra) is refused, naming the
    cell type."""
    import meshio
    pts = np.array([[x, y, z] for z in (0, 1) for y in (0, 1)
                    for x in (0, 1)], float)
    meshio.Mesh(pts, [("hexahedron", np.array([[0, 1, 3, 2, 4, 5, 7, 6]]))],
                cell_data={"h": [np.array([1.0])]}).write(
        str(tmp_path / "hex.vtk"), binary=False)
    proc = run_script(foam_env, "sheetImport",
                      [tmp_path / "hex.vtk", "-o", tmp_path / "s.vtk"],
                      tmp_path, check=False)
    assert proc.returncode != 0
    assert "vtkHexahedron cells" in proc.stdout, proc.stdout


def test_skewed_cells(tmp_path, foam_env):
    """Cells that are not their bounding box (a sheared block): samples of
    the bounding box are kept when pointInCell; the volume still agrees
    within 1% at N = 3."""
    case = tmp_path / "flow"
    write_foam_dict(case / "system" / "blockMeshDict", """
vertices
(
    (0 0 0) (0.1 0 0) (0.13 0.1 0) (0.03 0.1 0)
    (0.005 0 0.01) (0.105 0 0.01) (0.135 0.1 0.01) (0.035 0.1 0.01)
);
blocks ( hex (0 1 2 3 4 5 6 7) (20 20 10) simpleGrading (1 1 1) );
boundary ( walls { type wall; faces ( (0 4 7 3) (1 2 6 5) (0 1 5 4)
    (3 7 6 2) (0 3 2 1) (4 5 6 7) ); } );
""")
    write_foam_dict(case / "system" / "controlDict", CONTROL)
    write_foam_dict(case / "system" / "fvSchemes", FV_SCHEMES)
    write_foam_dict(case / "system" / "fvSolution", FV_SOLUTION)
    run_app(foam_env, ["blockMesh"], case)
    # an inclined flat sheet inside the sheared box
    xs = np.linspace(0.04, 0.09, 11)
    ys = np.linspace(0.02, 0.08, 13)
    pts, faces = quad_grid(xs, ys,
                           lambda x, y: (x, y, 0.004 + 0.02*(x - 0.04)))
    write_sheet(tmp_path / "s.vtk", pts, faces,
                {"h": np.full(len(faces), 0.003)})
    errors = {}
    for N in (1, 3, 5):
        proc = run_map(foam_env, case,
                       ["-sheet", str(tmp_path / "s.vtk"), "-subdivision",
                        str(N)])
        vol, sheet_vol = mapped_volume(proc.stdout)
        errors[N] = abs(vol/sheet_vol - 1)
    print("skewed cells: relative volume error by N:", errors)
    assert errors[3] < 0.01
    assert errors[5] < 0.01
