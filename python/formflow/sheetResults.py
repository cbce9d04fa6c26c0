"""Read and cut the sheet results of membraneFormingFoam (issue 6).

The solver moves the mesh to the deformed mid-surface at each write and
`foamToVTK -finiteAreaFields` writes one XML PolyData per time,
VTK/finite-area/finiteArea_<index>.vtp, listed with its time in
finiteArea.vtp.series.  Cell data: h (thickness [m]), lambda1, lambda2
(principal in-plane stretches [-]), direction1 (unit vector of lambda1),
sigma1, sigma2, contact, contactTime ([s], -1 never); points: the
deformed mid-surface [m].

This module reads those files with numpy only (ASCII or inline base64
binary, UInt32 or UInt64 headers: the layout foamToVTK writes), falls
back on the vtk Python module for anything else, and extracts profiles
along the symmetry planes.
"""

import base64
import json
import pathlib
import struct

import numpy as np

_TYPES = {"Float32": "<f4", "Float64": "<f8", "Int8": "<i1", "UInt8": "<u1",
          "Int32": "<i4", "UInt32": "<u4", "Int64": "<i8", "UInt64": "<u8"}


class Sheet:
    """One time of the sheet: points (N x 3), faces (list of index
    arrays), cell data dict name -> array (M or M x k)."""

    def __init__(self, points, faces, cellData, time=None):
        self.points = np.asarray(points, dtype=float)
        self.faces = [np.asarray(f, dtype=int) for f in faces]
        self.cellData = cellData
        self.time = time

    def __len__(self):
        return len(self.faces)

    def field(self, name):
        return self.cellData.get(name)

    def centroids(self):
        return np.array([self.points[f].mean(axis=0) for f in self.faces])

    def areaVectors(self):
        """Area vectors of the (possibly non-planar) polygons [m^2]."""
        out = np.zeros((len(self.faces), 3))
        for i, f in enumerate(self.faces):
            p = self.points[f]
            c = p.mean(axis=0)
            q = np.roll(p, -1, axis=0)
            out[i] = 0.5*np.cross(p - c, q - c).sum(axis=0)
        return out

    def areas(self):
        """Element areas [m^2] as membraneFormingFoam measures them: a
        triangle itself, a quad half the sum of the four triangles of its
        two diagonals, a polygon the fan from its first point (sums of
        magnitudes, so a face bent over a mould edge keeps its area)."""
        out = np.zeros(len(self.faces))
        for i, f in enumerate(self.faces):
            p = self.points[f]
            if len(f) == 4:
                tris = [(0, 1, 2), (1, 2, 3), (2, 3, 0), (3, 0, 1)]
                w = 0.5
            else:
                tris = [(0, k, k + 1) for k in range(1, len(f) - 1)]
                w = 1.0
            out[i] = w*sum(
                0.5*np.linalg.norm(np.cross(p[b] - p[a], p[c] - p[a]))
                for a, b, c in tris)
        return out

    def normals(self):
        a = self.areaVectors()
        return a/np.linalg.norm(a, axis=1)[:, None]

    def volume(self):
        """Sheet material volume sum h A [m^3]."""
        return float(np.sum(self.field("h")*self.areas()))


# ---------------------------------------------------------------------------
# Reading

def _readVtk(path):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkIdList
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    r = vtkXMLPolyDataReader()
    r.SetFileName(str(path))
    r.Update()
    pd = r.GetOutput()
    if pd is None or pd.GetPoints() is None:
        raise ValueError("%s: no PolyData points read" % path)
    points = vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
    polys = pd.GetPolys()
    faces = []
    ids = vtkIdList()
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        faces.append([ids.GetId(i) for i in range(ids.GetNumberOfIds())])
    cellData = {}
    cd = pd.GetCellData()
    for i in range(cd.GetNumberOfArrays()):
        cellData[cd.GetArrayName(i)] = vtk_to_numpy(
            cd.GetArray(i)).astype(float)
    return Sheet(points, faces, cellData)


def readSheet(path, time=None):
    """One .vtp file of the sheet (foamToVTK's finite-area output, any
    encoding), read with the vtk package."""
    sheet = _readVtk(path)
    sheet.time = time
    return sheet


def readSeries(case):
    """All times of the sheet of a case (or of a VTK/finite-area folder,
    or of a .vtp.series file): list of Sheet, in time order."""
    case = pathlib.Path(case)
    candidates = [case, case/"finiteArea.vtp.series",
                  case/"VTK"/"finite-area"/"finiteArea.vtp.series"]
    series = next((c for c in candidates
                   if c.is_file() and c.name.endswith(".series")), None)
    if series is not None:
        entries = json.loads(series.read_text())["files"]
        return [readSheet(series.parent/e["name"], float(e["time"]))
                for e in sorted(entries, key=lambda e: float(e["time"]))]
    folder = next((c for c in (case/"VTK"/"finite-area", case)
                   if c.is_dir() and list(c.glob("*.vtp"))), None)
    if folder is None:
        raise FileNotFoundError("no finite-area VTK in %s (run foamToVTK "
                                "-finiteAreaFields)" % case)
    files = sorted(folder.glob("*.vtp"),
                   key=lambda p: float(p.stem.rsplit("_", 1)[-1]))
    return [readSheet(f, float(f.stem.rsplit("_", 1)[-1])) for f in files]


# ---------------------------------------------------------------------------
# Writing (the synthetic sheets of the tests, in foamToVTK's layout)

def _encode(array, dtype):
    a = np.ascontiguousarray(array, dtype=dtype)
    raw = struct.pack("<Q", a.nbytes) + a.tobytes()
    return base64.b64encode(raw).decode()


def writeSheet(path, sheet, binary=True):
    """Write a Sheet as XML PolyData (inline base64, UInt64 headers, as
    foamToVTK does, or ASCII)."""
    conn = np.concatenate(sheet.faces)
    off = np.cumsum([len(f) for f in sheet.faces])

    def array(name, data, vtype, ncomp=1):
        np_t = _TYPES[vtype]
        head = ("<DataArray type='%s' Name='%s' NumberOfComponents='%d' "
                "format='%s'>\n" % (vtype, name, ncomp,
                                    "binary" if binary else "ascii"))
        body = (_encode(data, np_t) if binary else
                " ".join(repr(float(x)) if vtype.startswith("Float")
                         else str(int(x)) for x in np.ravel(data)))
        return head + body + "\n</DataArray>\n"

    out = ["<?xml version='1.0'?>\n",
           "<VTKFile type='PolyData' version='0.1' "
           "byte_order='LittleEndian' header_type='UInt64'>\n<PolyData>\n",
           "<Piece NumberOfPoints='%d' NumberOfPolys='%d'>\n"
           % (len(sheet.points), len(sheet.faces)),
           "<Points>\n", array("Points", sheet.points, "Float32", 3),
           "</Points>\n<Polys>\n",
           array("connectivity", conn, "Int32"),
           array("offsets", off, "Int32"), "</Polys>\n<CellData>\n"]
    for name, data in sheet.cellData.items():
        data = np.asarray(data)
        out.append(array(name, data, "Float32",
                         1 if data.ndim == 1 else data.shape[1]))
    out.append("</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n")
    pathlib.Path(path).write_text("".join(out))


def writeSeries(folder, sheets):
    """finiteArea_<i>.vtp files and finiteArea.vtp.series in folder."""
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    files = []
    for i, s in enumerate(sheets):
        name = "finiteArea_%d.vtp" % i
        writeSheet(folder/name, s)
        files.append({"name": name, "time": s.time})
    (folder/"finiteArea.vtp.series").write_text(json.dumps(
        {"file-series-version": "1.0", "files": files}, indent=1))


# ---------------------------------------------------------------------------
# Profiles along a plane

def cutPlane(sheet, axis, value=0.0, offset=1e-7, along=None):
    """Cut the sheet with the plane x_axis = value (+ offset times the
    sheet's size, so that a plane on a mesh line cuts the row of faces on
    its positive side).  The cut segments are chained through the mesh
    edges they share (so that a profile along a vertical mould wall keeps
    its order), each chain starting at its end of smaller coordinate
    `along` (default the other horizontal axis), chains in that order.
    Returns a dict with, per cut face in order along the polyline:
      'face'   face index,
      'mid'    midpoint of the cut segment (x, y, z),
      'S'      arc length of the midpoint along the cut polyline from its
               first end [m] (gaps between chains included),
      'length' total arc length of the polyline,
      'points' polyline of segment ends (in order),
    and each cell field sampled at the cut faces under its name."""
    pts = sheet.points
    size = np.ptp(pts, axis=0).max()
    c = value + offset*size
    along = (1 - axis) if along is None else along
    segs, keys, faces = [], [], []
    for i, f in enumerate(sheet.faces):
        d = pts[f, axis] - c
        if d.max() <= 0 or d.min() >= 0:
            continue
        cuts, ks = [], []
        for k in range(len(f)):
            a, b = f[k], f[(k + 1) % len(f)]
            da, db = d[k], d[(k + 1) % len(f)]
            if (da < 0) != (db < 0):
                t = da/(da - db)
                cuts.append(pts[a] + t*(pts[b] - pts[a]))
                ks.append((min(a, b), max(a, b)))
        if len(cuts) >= 2:
            segs.append([cuts[0], cuts[1]])
            keys.append([ks[0], ks[1]])
            faces.append(i)
    if not segs:
        raise ValueError("the plane misses the sheet")

    # Chain the segments through their shared edges
    byEdge = {}
    for j, ks in enumerate(keys):
        for e in ks:
            byEdge.setdefault(e, []).append(j)
    left = set(range(len(segs)))
    chains = []
    while left:
        # start at a free end (an edge of one segment only), else anywhere
        ends = [(segs[j][k][along], j, k) for j in left for k in (0, 1)
                if len(byEdge[keys[j][k]]) == 1]
        _, j, k = min(ends) if ends else min(
            (segs[j][k][along], j, k) for j in left for k in (0, 1))
        chain = []
        while j is not None:
            left.discard(j)
            if k == 1:                  # entered through end 1: flip
                segs[j].reverse()
                keys[j].reverse()
            chain.append(j)
            nxt = [m for m in byEdge[keys[j][1]] if m in left]
            if not nxt:
                j = None
            else:
                m = nxt[0]
                k = 0 if keys[m][0] == keys[j][1] else 1
                j = m
        chains.append(chain)
    chains.sort(key=lambda ch: segs[ch[0]][0][along])
    order = [j for ch in chains for j in ch]

    S = np.zeros(len(order))
    s = 0.0
    prev = segs[order[0]][0]
    poly = [prev]
    for n, j in enumerate(order):
        p0, p1 = segs[j]
        s += np.linalg.norm(p0 - prev)
        half = 0.5*np.linalg.norm(p1 - p0)
        S[n] = s + half
        s += 2*half
        prev = p1
        poly.extend([p0, p1])
    faces = np.array(faces)[order]
    mids = np.array([0.5*(segs[j][0] + segs[j][1]) for j in order])
    out = dict(face=faces, mid=mids, S=S, length=s, points=np.array(poly))
    for name, data in sheet.cellData.items():
        out[name] = np.asarray(data)[faces]
    return out


def cupProfile(cut, a, h0, axis=0):
    """Split a cut through the cup's axis into its two halves and measure
    S from the cavity rim (where the profile crosses the horizontal
    radius a at the flange) along the sheet, as Dong et al. Figs. 12-13.
    Returns a list of two dicts (S [m], t_t0 [-], face) for the halves
    from each rim to the axis."""
    mid = cut["mid"]
    rho = np.abs(mid[:, axis])
    halves = []
    for side in (mid[:, axis] < 0, mid[:, axis] >= 0):
        idx = np.nonzero(side)[0]
        if side[0]:                     # x < 0: from the edge inwards
            order = idx
        else:                           # x > 0: reverse, edge inwards
            order = idx[::-1]
        Sline = cut["S"][order]
        if not side[0]:
            Sline = cut["length"] - Sline
        r = rho[order]
        # rim: the last face (from the edge) still outside radius a
        outside = np.nonzero(r > a)[0]
        if len(outside) == 0:
            raise ValueError("the profile never reaches the rim radius")
        k = outside[-1]
        if k + 1 < len(r):
            # interpolate the arc length where rho crosses a
            t = (r[k] - a)/max(r[k] - r[k + 1], 1e-300)
            S0 = Sline[k] + t*(Sline[k + 1] - Sline[k])
        else:
            S0 = Sline[k]
        keep = np.arange(len(r)) > k
        halves.append(dict(S=Sline[keep] - S0,
                           t_t0=cut["h"][order][keep]/h0,
                           face=cut["face"][order][keep]))
    return halves


def agreementBand(S, sim, ref, tol=0.10):
    """Intervals of S where |sim - ref| <= tol |ref| (list of (S0, S1))."""
    ok = np.abs(sim - ref) <= tol*np.abs(ref)
    bands, start = [], None
    for k, good in enumerate(ok):
        if good and start is None:
            start = k
        if (not good or k == len(ok) - 1) and start is not None:
            end = k if good else k - 1
            bands.append((float(S[start]), float(S[end])))
            start = None
    return bands


def middleStrainRatio(sheet, fraction=0.2):
    """Mean ln(lambda1)/ln(lambda2) (largest over smallest principal
    strain) over the faces whose centroid lies within fraction of the
    sheet's horizontal half-size of the axis; with the mean of each."""
    c = sheet.centroids()
    half = 0.5*np.ptp(sheet.points[:, :2], axis=0).max()
    sel = np.hypot(c[:, 0], c[:, 1]) <= fraction*half
    e1 = np.log(sheet.field("lambda1")[sel])
    e2 = np.log(sheet.field("lambda2")[sel])
    big, small = np.maximum(e1, e2), np.minimum(e1, e2)
    return dict(ratio=float(np.mean(big)/np.mean(small))
                if np.mean(small) != 0 else float("inf"),
                eps1=float(np.mean(big)), eps2=float(np.mean(small)),
                nFaces=int(sel.sum()))


def poleFace(sheet):
    """Index of the face whose centroid is nearest to the axis (x, y)."""
    c = sheet.centroids()
    return int(np.argmin(np.hypot(c[:, 0], c[:, 1])))
